"""Measuring for the editor: distance, the angle at a vertex, and the length of a curve piece."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3

from .arclength import length_between


class MeasureError(SplineError):
    """A measurement that is not defined (an angle with a zero-length leg, a non-finite point)."""


def _point(value: ArrayLike, name: str) -> np.ndarray:
    p = pad3(np.asarray(value, dtype=float))
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise MeasureError(f"{name}: must be a finite 2-D or 3-D point, got {np.asarray(value).tolist()}")
    return p


def distance(a: ArrayLike, b: ArrayLike) -> float:
    """Euclidean distance between two points."""
    return float(np.linalg.norm(_point(b, "b") - _point(a, "a")))


def angle(a: ArrayLike, vertex: ArrayLike, b: ArrayLike, degrees: bool = False) -> float:
    """The angle a-vertex-b in [0, pi] (radians, or degrees), by ``atan2(|x|, x . y)``, which
    stays accurate near 0 and pi where ``acos`` loses digits."""
    v = _point(vertex, "vertex")
    x, y = _point(a, "a") - v, _point(b, "b") - v
    if not np.any(x) or not np.any(y):
        raise MeasureError("angle: a leg has zero length (a point coincides with the vertex)")
    value = float(np.arctan2(np.linalg.norm(np.cross(x, y)), x @ y))
    return float(np.degrees(value)) if degrees else value


def curve_piece_length(curve: BSplineCurve, a: float, b: float) -> float:
    """Length of the piece of ``curve`` between parameters ``a`` and ``b`` (closed curves: a > b
    runs across the seam); see :func:`core.analysis.arclength.length_between`."""
    return length_between(curve, a, b)
