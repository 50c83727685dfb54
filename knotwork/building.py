"""Verbs that add objects: a curve, surface or point from its data, fits through points, each
one undo step; they return the new object's name (the editor's way of naming: "Curve",
"Curve 2", …). Surfaces from curves are in :mod:`.from_curves`."""
from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from core import BSplineCurve, BSplineSurface
from core import approximate as _approximate
from core import interpolate as _interpolate
from core.design.io import object_from_dict
from core.design.model import (
                    PALETTE,
                    CurveDisplay,
                    CurveObject,
                    DesignObject,
                    PointDisplay,
                    PointObject,
                    SurfaceDisplay,
                    SurfaceObject,
)
from core.errors import SplineError

from .lines import call
from .objects import checked_name, unique_name
from .session import current


def _add(obj: DesignObject, text: str, line: str, index: int | None = None) -> str:
    current().insert(obj, index, text, line)
    return obj.name


def _name(name: str | None, base: str) -> str:
    design = current().design()
    return unique_name(design, base) if name is None else checked_name(design, name)


def _colour() -> str:
    return PALETTE[len(current().design().objects) % len(PALETTE)]


def add_curve(points: ArrayLike, degree: int = 3, *, name: str | None = None, mode: str = "clamped",
              knots: ArrayLike | None = None, weights: ArrayLike | None = None, color: str | None = None) -> str:
    """A B-spline (NURBS with ``weights``) curve on ``points`` (n × 2 or n × 3); knots are
    generated for ``mode`` unless given (full NURBS Book vectors). Returns its name.

    >>> knotwork.add_curve([(0, 0), (1, 2), (3, 2), (4, 0)], degree=3, name="arch")
    """
    curve = BSplineCurve(points, degree, knots=knots, weights=weights, mode=mode)
    obj = CurveObject(_name(name, "Curve"), curve, CurveDisplay(color=color or _colour()))
    line = call("add_curve", np.asarray(points, float).tolist(), int(degree), name=obj.name,
                mode=None if mode == "clamped" else mode, knots=None if knots is None else np.asarray(knots, float),
                weights=None if weights is None else np.asarray(weights, float), color=obj.display.color)
    return _add(obj, f"Add {obj.name}", line)


def add_point(location: ArrayLike, *, name: str | None = None, color: str | None = None) -> str:
    """A point object at ``location`` (x, y, z), as Intersect, Make Points adds them. Returns its name.

    >>> knotwork.add_point((1.5, 0.25, 0), name="corner")
    """
    obj = PointObject(_name(name, "point"), tuple(np.asarray(location, float).reshape(-1).tolist()),
                      PointDisplay(color=color or _colour()))
    return _add(obj, f"Add {obj.name}", call("add_point", list(obj.location), name=obj.name, color=obj.display.color))


def add_surface(net: ArrayLike, degree: int | tuple[int, int] = 3, *, name: str | None = None,
                mode: str | tuple[str, str] = "clamped", knots: Any = None, weights: ArrayLike | None = None,
                color: str | None = None) -> str:
    """A B-spline (NURBS with ``weights``) surface on the control net (nu × nv × 3); knots are
    generated for ``mode`` (one, or one per direction) unless given (a full vector, or None,
    per direction). Returns its name.

    >>> knotwork.add_surface([[(0, 0, 0), (0, 1, 0)], [(1, 0, 0), (1, 1, 1)]], degree=1, name="patch")
    """
    surface = BSplineSurface(net, degree, knots=knots, weights=weights, mode=mode)
    obj = SurfaceObject(_name(name, "Surface"), surface,
                        SurfaceDisplay() if color is None else SurfaceDisplay(color=color))
    shown_knots = None if knots is None else [None if k is None else np.asarray(k, float) for k in knots]
    line = call("add_surface", np.asarray(net, float), _pair_text(degree), name=obj.name,
                mode=None if mode == "clamped" else _pair_text(mode), knots=shown_knots,
                weights=None if weights is None else np.asarray(weights, float), color=color)
    return _add(obj, f"Add {obj.name}", line)


def _pair_text(value: Any) -> Any:
    """A degree or mode as a line writes it: one value, or a (u, v) pair."""
    if isinstance(value, (str, int, np.integer)):
        return value if isinstance(value, str) else int(value)
    pair = tuple(value)
    return pair[0] if pair[0] == pair[1] else pair


def add_object(data: dict[str, Any], index: int | None = None) -> str:
    """Add an object given in its design-file form (``knotwork.data(name)`` gives it), at
    ``index`` in the design (default: last). Returns its name."""
    try:
        obj = object_from_dict(data)
    except (KeyError, TypeError) as exc:
        raise SplineError(f"data: not an object of a design file ({exc})") from None
    checked_name(current().design(), obj.name)
    count = len(current().design().objects)
    if index is not None and (isinstance(index, bool) or not isinstance(index, int) or not 0 <= index <= count):
        raise SplineError(f"index: must be 0..{count}, got {index!r}")
    return _add(obj, f"Add {obj.name}", call("add_object", data, index=index), index)


def interpolate(points: ArrayLike, degree: int = 3, *, name: str | None = None,
                parameterization: str = "chord_length", closed: bool = False) -> str:
    """A curve through ``points`` (global interpolation, A9.1). Returns its name."""
    curve = _interpolate(points, degree, parameterization, closed)
    obj = CurveObject(_name(name, "Interpolation"), curve, CurveDisplay(color=_colour()))
    line = call("interpolate", np.asarray(points, float), int(degree), name=obj.name,
                parameterization=None if parameterization == "chord_length" else parameterization,
                closed=closed or None)
    return _add(obj, f"Add {obj.name}", line)


def approximate(points: ArrayLike, n_control: int, degree: int = 3, *, name: str | None = None,
                parameterization: str = "chord_length") -> tuple[str, float]:
    """A least-squares curve of ``n_control`` points near ``points`` (A9.6, ends fixed). Returns
    its name and the largest distance from a data point to the curve at its parameter."""
    curve, error = _approximate(points, n_control, degree, parameterization)
    obj = CurveObject(_name(name, "Approximation"), curve, CurveDisplay(color=_colour()))
    line = call("approximate", np.asarray(points, float), int(n_control), int(degree), name=obj.name,
                parameterization=None if parameterization == "chord_length" else parameterization)
    return _add(obj, f"Add {obj.name}", line), float(error)
