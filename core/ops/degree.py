"""Degree elevation (The NURBS Book Algorithm A5.9) and reduction, along one direction.

Elevation follows A5.9's three steps as linear maps: decompose into Bézier pieces (A5.6's
result), raise each piece by eq. 5.62 (``Q_i = sum_j C(p, j) C(t, i - j) / C(p + t, i) P_j``),
then remove the surplus knots again with A5.8 -- exact, so every breakpoint keeps its continuity
(multiplicity ``s`` becomes ``s + t``). A closed direction is elevated by projection onto the
periodic space of degree ``p + t`` with the same breakpoints (which contains the curve, so the
result is exact too) and stays closed.

Reduction (a least-squares equivalent of A5.11) projects onto degree ``p - 1`` with every
interior knot's multiplicity lowered by one (kept at least one), which is exactly the space an
elevation came from: reducing an elevated curve gives the original back.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from math import comb

import numpy as np

from core.geometry.direction import Direction
from core.errors import DegreeError, SplineError
from core.geometry.knots import MAX_DEGREE
from .errors import DegreeReductionError
from .insertion import bezier_map, periodic_knot_vector
from .maps import DirectionMap, FloatArray, Geometry, apply_map, direction_of, max_deviation
from .projection import projection_map
from .removal import a58_matrix

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp      # loaded on first use (start-up)


def bezier_elevation(degree: int, times: int) -> FloatArray:
    """(p + t + 1, p + 1) coefficients of eq. 5.62 (A5.9's ``bezalfs``)."""
    p, t = degree, times
    i, j = np.arange(p + t + 1)[:, None], np.arange(p + 1)[None, :]
    valid = (i - j >= 0) & (i - j <= t)
    table = np.vectorize(lambda a, b: comb(p, b) * comb(t, a - b) / comb(p + t, a) if 0 <= a - b <= t else 0.0)
    return np.where(valid, table(i, j), 0.0)


def _multiplicities(direction: Direction, breaks: FloatArray) -> list[int]:
    return [int(np.count_nonzero(direction.knots == b)) for b in breaks]


def _periodic_target(direction: Direction, degree: int, change: int) -> Direction:
    """Closed direction of ``degree`` on the same breakpoints, each multiplicity + ``change``
    (kept between 1 and the new degree)."""
    p, n = direction.degree, direction.n_user
    low, high = direction.domain
    values, counts = np.unique(direction.knots[p:p + n], return_counts=True)
    counts = np.clip(counts + change, 1, degree)
    period = np.repeat(values, counts)
    return Direction(period.size, degree, "closed", periodic_knot_vector(period, high - low, degree))


def elevation_map(direction: Direction, times: int = 1) -> DirectionMap:
    """Map raising the degree by ``times`` without changing the shape (A5.9)."""
    p = direction.degree
    if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
        raise SplineError(f"times: must be an integer >= 1, got {times!r}")
    if p + times > MAX_DEGREE:
        raise DegreeError(f"times: degree {p} + {times} = {p + times} exceeds the maximum degree {MAX_DEGREE}")
    if direction.mode == "closed":
        return projection_map(direction, _periodic_target(direction, p + times, times), fix_ends=False)
    decompose, breaks = bezier_map(direction)
    q, m = p + times, breaks.size - 1
    block = bezier_elevation(p, times)
    rows, cols = np.nonzero(block)
    k = np.arange(m)[:, None]
    shared = (rows == 0)[None, :] & (k > 0)                   # a joint belongs to the piece before
    raise_each = sp.csr_matrix(
        (np.broadcast_to(block[rows, cols], shared.shape)[~shared],
         ((k * q + rows)[~shared], (k * p + cols)[~shared])), shape=(m * q + 1, m * p + 1))
    knots = np.concatenate([[breaks[0]], np.repeat(breaks, q), [breaks[-1]]])
    matrix = (raise_each @ decompose.matrix).tocsr()
    n = matrix.shape[0]
    for value, s in zip(breaks[1:-1], _multiplicities(direction, breaks[1:-1])):
        for _ in range(p - s):
            matrix = (a58_matrix(knots, q, n, float(value)) @ matrix).tocsr()
            knots, n = np.delete(knots, int(np.flatnonzero(knots == value)[-1])), n - 1
    return DirectionMap(matrix, q, knots, "clamped")


def reduction_target(direction: Direction) -> Direction:
    """The space of degree ``p - 1`` a reduction projects onto (see the module docstring)."""
    p = direction.degree
    if p == 1:
        raise DegreeError("degree: a degree-1 curve cannot be reduced further")
    if direction.mode == "closed":
        return _periodic_target(direction, p - 1, -1)
    low, high = direction.domain
    t = direction.knots
    values, counts = np.unique(t[(t > low) & (t < high)], return_counts=True)
    interior = np.repeat(values, np.clip(counts - 1, 1, p - 1))
    knots = np.concatenate([np.full(p, low), interior, np.full(p, high)])
    return Direction(knots.size - p, p - 1, "clamped", knots)


def elevate_degree(geometry: Geometry, times: int = 1, axis: int = 0) -> Geometry:
    """``geometry`` with the degree of direction ``axis`` raised by ``times``, shape unchanged
    (A5.9). An open direction comes back clamped at its domain ends (the same shape there)."""
    return apply_map(geometry, axis, elevation_map(direction_of(geometry, axis), times))


def reduce_degree(geometry: Geometry, tolerance: float | None = None, axis: int = 0) -> tuple[Geometry, float]:
    """``geometry`` one degree lower in direction ``axis`` and the measured maximum distance
    between the two. Raises :class:`DegreeReductionError` (with ``.deviation``) when the distance
    exceeds ``tolerance``; ``None`` accepts any. Clamped ends are kept exactly."""
    direction = direction_of(geometry, axis)
    if tolerance is not None and not (np.isfinite(tolerance) and tolerance >= 0):
        raise SplineError(f"tolerance: must be a finite number >= 0 or None, got {tolerance!r}")
    target = reduction_target(direction)
    dmap = projection_map(direction, target, fix_ends=direction.mode != "closed")
    result = apply_map(geometry, axis, dmap)
    deviation = max_deviation(geometry, result, axis)
    if tolerance is not None and deviation > tolerance:
        raise DegreeReductionError(
            f"tolerance: lowering the degree to {target.degree} would move the shape by {deviation:.3g}, "
            f"more than {tolerance:.3g}; not reduced", deviation, tolerance)
    return result, deviation
