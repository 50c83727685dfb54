"""The global closest point of a curve or surface to a point (The NURBS Book section 6.1's point
inversion, made global by branch and bound over the Bézier pieces): curves in
:mod:`.closest_curve` (chord cylinders, Descartes' rule of signs on the critical-point
polynomial), surfaces in :mod:`.closest_surface` (corner boxes, the signs of the gradient's
Bernstein coefficients, the domain edges searched as curves). The best sample is the first
candidate, so the answer is never worse than any sample.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ControlPointError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .closest_curve import search_curve
from .closest_surface import search_surface

FloatArray = NDArray[np.float64]


def _checked_point(point: ArrayLike, dimension: int) -> FloatArray:
    try:
        q = np.asarray(point, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ControlPointError(f"point: must be a finite {dimension}-D point, got {point!r}") from None
    if q.size != dimension or not np.all(np.isfinite(q)):
        raise ControlPointError(f"point: must be a finite {dimension}-D point, got {point!r}")
    return q


def closest_point_curve(curve: BSplineCurve, point: ArrayLike) -> tuple[float, FloatArray, float]:
    """Parameter, point and distance of the point of ``curve`` nearest ``point`` (global; all
    Bézier pieces searched at once, :mod:`.closest_curve`)."""
    return search_curve(curve, _checked_point(point, curve.dimension))


def closest_point_surface(surface: BSplineSurface, point: ArrayLike) -> tuple[tuple[float, float], FloatArray, float]:
    """Parameters ``(u, v)``, point and distance of the point of ``surface`` nearest ``point``
    (global; all Bézier patches searched at once, :mod:`.closest_surface`)."""
    return search_surface(surface, _checked_point(point, 3))


def closest_point(geometry: BSplineCurve | BSplineSurface, point: ArrayLike) -> tuple[object, FloatArray, float]:
    """``(parameter, point, distance)`` of the nearest point of a curve (parameter a float) or of
    a surface (parameter ``(u, v)``): the global minimum of the distance."""
    if isinstance(geometry, BSplineSurface):
        return closest_point_surface(geometry, point)
    if isinstance(geometry, BSplineCurve):
        return closest_point_curve(geometry, point)
    from core.errors import SplineError

    raise SplineError(f"geometry: must be a BSplineCurve or BSplineSurface, got {type(geometry).__name__}")
