"""Affine maps of curves and surfaces, exact: move, rotate, scale, mirror, or any 4 x 4 matrix.

A B-spline or NURBS object is affinely invariant (The NURBS Book §3.2 property P3.6 and §4.2
P4.6): because the (rational) basis functions sum to one, ``A C(t) + b = sum R_i(t) (A P_i + b)``.
So mapping the Cartesian control points and keeping weights and knots maps every point of the
curve or surface exactly (to rounding). A perspective map would not be exact this way, so a
matrix whose last row is not ``(0, 0, 0, 1)`` is refused.

Matrices act on column vectors ``(x, y, z, 1)``. Angles are in radians. A 2-D curve stays 2-D
when the map keeps the plane z = 0 (and its points' z = 0); otherwise it becomes 3-D.

Tube radii are display data of a design object, not geometry, so :func:`transform` leaves them
alone; :func:`radius_scale` gives the factor an editor should apply to them: exact for a motion,
a mirror or a uniform scale (``|s|``); a non-uniform scale would turn a round tube elliptical,
which a radius cannot represent, so the factor is then the mean scale ``|det A|^(1/3)`` (the
tube keeps its cross-section area scaled like the volume), a documented approximation.
"""
from __future__ import annotations

from typing import Any, Iterable, TypeVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import PointIndexError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

FloatArray = NDArray[np.float64]
Geometry = TypeVar("Geometry", BSplineCurve, BSplineSurface)


class TransformError(SplineError):
    """A transform that cannot be applied: zero scale, zero mirror normal or rotation axis,
    a matrix that is not a finite 4 x 4 affine one."""


def _vector(value: ArrayLike, name: str, size: int = 3) -> FloatArray:
    try:
        array = np.asarray(value, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise TransformError(f"{name}: must be {size} numbers, got {value!r}") from None
    if array.size == 2 and size == 3:
        array = np.append(array, 0.0)
    if array.size != size:
        raise TransformError(f"{name}: must be {size} numbers, got {array.size}")
    if not np.all(np.isfinite(array)):
        raise TransformError(f"{name}: must be finite, got {array.tolist()}")
    return array


def check_matrix(matrix: ArrayLike) -> FloatArray:
    """A finite 4 x 4 affine matrix (last row ``0 0 0 1``), as floats."""
    try:
        m = np.asarray(matrix, dtype=float)
    except (TypeError, ValueError):
        raise TransformError(f"matrix: must be a 4 x 4 array of numbers, got {matrix!r}") from None
    if m.shape != (4, 4):
        raise TransformError(f"matrix: must be 4 x 4, got shape {m.shape}")
    if not np.all(np.isfinite(m)):
        raise TransformError("matrix: every entry must be finite")
    if not np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]):
        raise TransformError(f"matrix: the last row must be 0 0 0 1 (an affine map), got {m[3].tolist()}")
    return m


# ----------------------------------------------------------------------- matrix builders
def _about(linear: FloatArray, pivot: ArrayLike) -> FloatArray:
    """The affine map ``x -> linear (x - pivot) + pivot``."""
    c = _vector(pivot, "pivot")
    m = np.eye(4)
    m[:3, :3] = linear
    m[:3, 3] = c - linear @ c
    return m


def translation_matrix(offset: ArrayLike) -> FloatArray:
    m = np.eye(4)
    m[:3, 3] = _vector(offset, "offset")
    return m


def rotation_matrix(axis: ArrayLike, angle: float, pivot: ArrayLike = (0.0, 0.0, 0.0)) -> FloatArray:
    """Right-handed rotation by ``angle`` radians about the line through ``pivot`` along
    ``axis`` (Rodrigues' formula)."""
    a = _vector(axis, "axis")
    length = float(np.linalg.norm(a))
    if length == 0.0:
        raise TransformError("axis: a rotation axis must have non-zero length")
    if not np.isfinite(angle):
        raise TransformError(f"angle: must be finite, got {angle!r}")
    k = a / length
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    linear = np.cos(angle) * np.eye(3) + np.sin(angle) * cross + (1 - np.cos(angle)) * np.outer(k, k)
    return _about(linear, pivot)


def scale_matrix(factors: float | ArrayLike, pivot: ArrayLike = (0.0, 0.0, 0.0)) -> FloatArray:
    """Scale by one factor or by ``(sx, sy, sz)`` about ``pivot``; a zero factor is refused
    (it would flatten the object, and nothing could undo it)."""
    f = np.asarray(factors, dtype=float)
    f = np.full(3, float(f)) if f.ndim == 0 else _vector(f, "factors")
    if not np.all(np.isfinite(f)):
        raise TransformError(f"factors: must be finite, got {f.tolist()}")
    if np.any(f == 0.0):
        axis = "xyz"[int(np.flatnonzero(f == 0.0)[0])]
        raise TransformError(f"factors: a scale factor must not be zero (the {axis} factor is 0)")
    return _about(np.diag(f), pivot)


def mirror_matrix(plane_point: ArrayLike, normal: ArrayLike) -> FloatArray:
    """Reflection in the plane through ``plane_point`` with normal ``normal`` (Householder)."""
    n = _vector(normal, "normal")
    length = float(np.linalg.norm(n))
    if length == 0.0:
        raise TransformError("normal: a mirror plane's normal must have non-zero length")
    n = n / length
    return _about(np.eye(3) - 2.0 * np.outer(n, n), plane_point)


def radius_scale(matrix: ArrayLike) -> float:
    """Factor for tube radii under ``matrix``: ``|det A|^(1/3)`` (exact for similarities)."""
    m = check_matrix(matrix)
    return float(abs(np.linalg.det(m[:3, :3])) ** (1.0 / 3.0))


# ----------------------------------------------------------------------- applying a map
def map_points(points: ArrayLike, matrix: ArrayLike) -> FloatArray:
    """Points (..., 2 or 3) mapped by ``matrix``; 2-D points as z = 0 (the result is 3-D)."""
    m = check_matrix(matrix)
    p = np.asarray(points, dtype=float)
    if p.shape[-1] == 2:
        p = np.concatenate([p, np.zeros(p.shape[:-1] + (1,))], axis=-1)
    return p @ m[:3, :3].T + m[:3, 3]


def _keeps_plane(m: FloatArray) -> bool:
    """True when the map sends the plane z = 0 into itself."""
    return bool(m[2, 0] == 0.0 and m[2, 1] == 0.0 and m[2, 3] == 0.0)


def _points_of(geometry: BSplineCurve | BSplineSurface) -> FloatArray:
    if isinstance(geometry, BSplineCurve):
        return geometry.control_points
    if isinstance(geometry, BSplineSurface):
        return geometry.control_net
    raise TransformError(f"geometry: must be a BSplineCurve or BSplineSurface, got {type(geometry).__name__}")


def _with_points(geometry: Geometry, points: FloatArray) -> Geometry:
    """Same weights, knots, degree and mode with new points (a new dimension allowed)."""
    if isinstance(geometry, BSplineCurve):
        return BSplineCurve(points, geometry.degree, knots=geometry.direction.given_knots,
                            weights=geometry.weights if geometry.is_rational else None, mode=geometry.mode)
    du, dv = geometry.directions
    return BSplineSurface(points, geometry.degree, knots=(du.given_knots, dv.given_knots),
                          weights=geometry.weights if geometry.is_rational else None, mode=geometry.mode)


def _mapped(geometry: Geometry, points: FloatArray, m: FloatArray, mask: NDArray[np.bool_] | None) -> Geometry:
    new = map_points(points, m)
    if mask is not None:
        new = np.where(mask[..., None], new, map_points(points, np.eye(4)))
    if points.shape[-1] == 2 and _keeps_plane(m):
        new = new[..., :2]
    return _with_points(geometry, new)


def transform(geometry: Geometry, matrix: ArrayLike) -> Geometry:
    """``geometry`` mapped by the affine ``matrix`` (4 x 4): control points mapped, weights,
    knots, degree and mode kept, so every evaluated point is the mapped point of the original."""
    m = check_matrix(matrix)
    return _mapped(geometry, _points_of(geometry), m, None)


def _point_mask(geometry: BSplineCurve | BSplineSurface, indices: Iterable[object]) -> NDArray[np.bool_]:
    points = _points_of(geometry)
    mask: NDArray[np.bool_] = np.zeros(points.shape[:-1], dtype=bool)
    for index in indices:
        given: Any = index if isinstance(geometry, BSplineSurface) else (index,)   # iterable or not: tried below
        try:
            key = tuple(int(k) for k in given)
        except (TypeError, ValueError):
            raise PointIndexError(f"indices: {index!r} is not a control point index") from None
        if len(key) != mask.ndim or not all(0 <= k < s for k, s in zip(key, mask.shape)):
            raise PointIndexError(f"indices: {index!r} is outside the control points (shape {mask.shape})")
        mask[key] = True
    return mask


def transform_points(geometry: Geometry, indices: Iterable[object], matrix: ArrayLike) -> Geometry:
    """``geometry`` with only the control points ``indices`` mapped (ints for a curve,
    ``(i, j)`` pairs for a surface); weights and knots kept."""
    m = check_matrix(matrix)
    return _mapped(geometry, _points_of(geometry), m, _point_mask(geometry, indices))


def translate(geometry: Geometry, offset: ArrayLike) -> Geometry:
    return transform(geometry, translation_matrix(offset))


def rotate(geometry: Geometry, axis: ArrayLike, angle: float, pivot: ArrayLike = (0.0, 0.0, 0.0)) -> Geometry:
    """Rotate by ``angle`` radians about the axis through ``pivot``."""
    return transform(geometry, rotation_matrix(axis, angle, pivot))


def scale(geometry: Geometry, factors: float | ArrayLike, pivot: ArrayLike = (0.0, 0.0, 0.0)) -> Geometry:
    return transform(geometry, scale_matrix(factors, pivot))


def mirror(geometry: Geometry, plane_point: ArrayLike, normal: ArrayLike) -> Geometry:
    return transform(geometry, mirror_matrix(plane_point, normal))
