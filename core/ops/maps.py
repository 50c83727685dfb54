"""Knot operations as linear maps along one direction, shared by curves and surfaces.

Every operation of this package (knot insertion and removal, degree elevation and reduction,
splitting, reversal, reparametrisation) replaces one direction's degree, knots and mode and maps
that direction's user control points through a matrix built from the knots alone:
``new = A @ old``. As in splipy, the (sparse) matrix is applied along an axis -- a curve
is axis 0, a surface has u = 0 and v = 1 -- so one implementation serves both. For a rational
object the matrix acts on homogeneous points ``(w P, w)``, where The NURBS Book's algorithms work.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, TypeVar

import numpy as np
from numpy.typing import NDArray

from core.errors import AxisError, WeightError
from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.sampling import span_samples
from core.geometry.surface import BSplineSurface

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]
Geometry = TypeVar("Geometry", BSplineCurve, BSplineSurface)


@dataclass(frozen=True)
class DirectionMap:
    """New user points ``matrix @ old`` with a new degree, knots (None: generated) and mode.

    The matrix is sparse (CSR): every algorithm here changes only the points near a knot, so a
    1000-point curve costs what its few affected rows cost."""

    matrix: sp.csr_matrix
    degree: int
    knots: FloatArray | None
    mode: str


def direction_of(geometry: BSplineCurve | BSplineSurface, axis: int) -> Direction:
    """The direction a knot operation acts on (a curve has axis 0 only)."""
    if isinstance(geometry, BSplineCurve):
        if axis != 0:
            raise AxisError(f"axis: a curve has one direction, axis 0; got {axis!r}")
        return geometry.direction
    if axis not in (0, 1):
        raise AxisError(f"axis: a surface has the axes 0 (u) and 1 (v), got {axis!r}")
    return geometry.directions[axis]


def identity_map(direction: Direction) -> DirectionMap:
    return DirectionMap(sp.identity(direction.n_user, format="csr"), direction.degree, direction.knots,
                        direction.mode)


def wrap_matrix(direction: Direction) -> sp.csr_matrix:
    """(stored, user) 0/1 matrix of the closed wrap ``P_0..P_{n-1}, P_0..P_{p-1}`` (identity otherwise)."""
    n, stored = direction.n_user, direction.stored_count
    rows = np.arange(stored)
    return sp.csr_matrix((np.ones(stored), (rows, rows % n)), shape=(stored, n))


def open_view(direction: Direction) -> Direction:
    """The same basis functions as an open direction over the stored (wrapped) points."""
    if direction.mode != "closed":
        return direction
    return Direction(direction.stored_count, direction.degree, "open", direction.knots)


def unwrap_map(direction: Direction) -> DirectionMap:
    """A closed direction as an open one over its wrapped points (same shape on the domain)."""
    return DirectionMap(wrap_matrix(direction), direction.degree, direction.knots, "open")


def user_basis(direction: Direction, params: FloatArray) -> sp.csr_matrix:
    """Sparse (m, n_user) basis values acting on the user points: a closed direction's wrapped
    copies are folded back onto the points they repeat (parameters are wrapped by the period)."""
    u = direction.parameters(params)
    values = basis_functions(direction.knots, direction.degree, u)
    return (values @ wrap_matrix(direction)).tocsr() if direction.mode == "closed" else values


def domain_samples(direction: Direction, per_degree: int = 8) -> FloatArray:
    """Sorted parameters on every non-empty span, ``per_degree * (p + 1)`` intervals each."""
    return span_samples(direction, per_degree * (direction.degree + 1))


def apply_map(geometry: Geometry, axis: int, dmap: DirectionMap) -> Geometry:
    """``geometry`` with direction ``axis`` mapped by ``dmap`` (homogeneous when rational)."""
    direction_of(geometry, axis)
    points = geometry.control_points if isinstance(geometry, BSplineCurve) else geometry.control_net
    weights = geometry.weights

    def along(array: FloatArray) -> FloatArray:
        lines = np.moveaxis(array, axis, 0)
        mapped = np.asarray(dmap.matrix @ lines.reshape(lines.shape[0], -1))
        return np.moveaxis(mapped.reshape((mapped.shape[0],) + lines.shape[1:]), 0, axis)

    new_weights: FloatArray | None
    if geometry.is_rational:
        new_weights = along(weights)
        if np.any(new_weights <= 0):
            raise WeightError("weights: the operation would need a weight <= 0; not applied")
        new_points = along(points * weights[..., None]) / new_weights[..., None]
    else:
        new_points = along(points)
        new_weights = None if weights.flat[0] == 1 else np.full(new_points.shape[:-1], weights.flat[0])
    return _rebuilt(geometry, axis, new_points, new_weights, dmap)


def _rebuilt(geometry: Geometry, axis: int, points: FloatArray, weights: FloatArray | None,
             dmap: DirectionMap) -> Geometry:
    if isinstance(geometry, BSplineCurve):
        return BSplineCurve(points, dmap.degree, knots=dmap.knots, weights=weights, mode=dmap.mode)
    degree, mode = list(geometry.degree), list(geometry.mode)
    knots = [None if generated else k for generated, k in zip(geometry.knots_generated, geometry.knots)]
    degree[axis], knots[axis], mode[axis] = dmap.degree, dmap.knots, dmap.mode
    return BSplineSurface(points, (degree[0], degree[1]), knots=(knots[0], knots[1]), weights=weights,
                          mode=(mode[0], mode[1]))


def max_deviation(old: Geometry, new: Geometry, axis: int = 0,
                  within: tuple[float, float] | None = None) -> float:
    """Maximum distance between two geometries over ``old``'s domain (or the part ``within`` of
    direction ``axis`` where they can differ), sampled densely on every span of the changed
    direction (and of the other one for a surface). For curves the largest samples are then
    refined to the local maxima they sit on (golden-section search, all at once), so the
    number bounds any denser sampling. For clamped non-rational surfaces the other direction is
    bounded by the convex hull of the difference (:mod:`core.ops.deviation`), never sampled."""
    def samples(direction: Direction, per_degree: int, changed: bool) -> FloatArray:
        u = domain_samples(direction, per_degree)
        return u[(u >= within[0]) & (u <= within[1])] if changed and within is not None else u

    if isinstance(old, BSplineCurve):
        u = samples(old.direction, 16, True)
        distance = lambda s: np.linalg.norm(old.evaluate(s) - new.evaluate(s), axis=-1)  # noqa: E731
        values = distance(u)
        return max(float(values.max()), _refined_maximum(distance, u, values))
    counts = (16, 2) if axis == 0 else (2, 16)
    u, v = (samples(d, k, i == axis) for i, (d, k) in enumerate(zip(old.directions, counts)))
    sampled = float(np.linalg.norm(old.evaluate(u, v) - new.evaluate(u, v), axis=-1).max())
    from .deviation import surface_deviation_bound  # a bound where the surfaces allow one

    bound = surface_deviation_bound(old, new, axis, within)
    return sampled if bound is None else max(sampled, bound)


def _refined_maximum(distance: Callable[[FloatArray], FloatArray], u: FloatArray, values: FloatArray,
                     candidates: int = 8, steps: int = 60) -> float:
    """Golden-section search for the maxima of ``distance`` between the neighbours of its
    ``candidates`` largest samples."""
    if u.size < 3:
        return float(values.max())
    top = np.argsort(values)[-candidates:]
    a, b = u[np.maximum(top - 1, 0)], u[np.minimum(top + 1, u.size - 1)]
    ratio = (np.sqrt(5.0) - 1.0) / 2.0
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = distance(c), distance(d)
    for _ in range(steps):
        right = fc < fd                       # the maximum lies in [c, b]
        a, b = np.where(right, c, a), np.where(right, b, d)
        c, d = np.where(right, d, b - ratio * (b - a)), np.where(right, a + ratio * (b - a), c)
        fresh = distance(np.where(right, d, c))
        fc, fd = np.where(right, fd, fresh), np.where(right, fresh, fc)
    return float(max(fc.max(), fd.max()))
