"""Edits of one parametric direction, written once for curves and surfaces.

A curve has one direction (axis 0); a surface has u (axis 0) and v (axis 1). The editor's
degree, mode and knot fields call these with the axis they show, so the panels hold no
mathematics and a third object kind only has to answer ``directions`` and ``with_geometry``.
Knot insertion is The NURBS Book's A5.1 / A5.3 and removal A5.8 (:mod:`core.ops`, written once
along an axis for curves and surfaces).
"""
from __future__ import annotations

from typing import Any

from numpy.typing import ArrayLike

from core.design.model import DesignObject
from core.errors import AxisError as AxisError  # re-exported: the error of direction_of
from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.ops import insert_knot, remove_knot
from core.ops.maps import direction_of as geometry_direction

from .curve_edits import moved_knots


def direction_of(obj: DesignObject, axis: int) -> Direction:
    """The object's direction ``axis`` (:func:`core.ops.maps.direction_of` of its geometry)."""
    return geometry_direction(obj.geometry, axis)


def _pair(values: Any, axis: int, value: Any) -> tuple[Any, Any]:
    out = list(values)
    out[axis] = value
    return out[0], out[1]


def _with_field_along(obj: DesignObject, axis: int, field: str, value: Any) -> DesignObject:
    """``with_<field>`` of the geometry for one direction: a curve takes the value, a surface a
    pair with the other direction's value kept."""
    direction_of(obj, axis)
    geometry: Any = obj.geometry
    if not isinstance(geometry, BSplineCurve):
        value = _pair(getattr(geometry, field), axis, value)
    return obj.with_geometry(getattr(geometry, f"with_{field}")(value))


def with_degree_along(obj: DesignObject, axis: int, degree: int) -> DesignObject:
    """The object with the degree of ``axis`` changed (knots regenerated for that direction)."""
    return _with_field_along(obj, axis, "degree", degree)


def with_mode_along(obj: DesignObject, axis: int, mode: str) -> DesignObject:
    return _with_field_along(obj, axis, "mode", mode)


def with_knots_along(obj: DesignObject, axis: int, knots: ArrayLike | None) -> DesignObject:
    """The object with the full knot vector of ``axis`` replaced (None: generated for the mode);
    a surface keeps the other direction's given knots."""
    direction_of(obj, axis)
    geometry = obj.geometry
    if isinstance(geometry, BSplineCurve):
        return obj.with_geometry(geometry.with_knots(knots))                # type: ignore[arg-type]
    kept = tuple(d.given_knots for d in geometry.directions)
    return obj.with_geometry(geometry.with_knots(_pair(kept, axis, knots)))  # type: ignore[arg-type]


def with_knot_moved(obj: DesignObject, axis: int, index: int, value: float) -> DesignObject:
    """Knot ``index`` of ``axis`` moved to ``value`` between its neighbours (periodic copies follow)."""
    return with_knots_along(obj, axis, moved_knots(direction_of(obj, axis), index, value))


def insert_knot_along(obj: DesignObject, axis: int, value: float) -> DesignObject:
    """Shape-preserving insertion of ``value`` into the knots of ``axis`` (a closed direction
    stays closed: the knot goes in with its periodic images)."""
    direction_of(obj, axis)
    geometry: Any = obj.geometry          # a curve or a surface: insert_knot keeps the kind
    return obj.with_geometry(insert_knot(geometry, value, axis=axis))


def remove_knot_along(obj: DesignObject, axis: int, index: int) -> tuple[DesignObject, float]:
    """Knot ``index`` of ``axis`` removed once, and the largest distance the shape moved (zero
    up to rounding when the knot was removable; otherwise the least-squares best fit)."""
    knots = direction_of(obj, axis).knots
    if not 0 <= index < knots.size:
        raise SplineError(f"knots: index must be 0..{knots.size - 1}, got {index}")
    geometry: Any = obj.geometry
    new, deviation = remove_knot(geometry, float(knots[index]), tolerance=None, axis=axis)
    return obj.with_geometry(new), float(deviation)
