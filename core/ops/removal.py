"""Knot removal (The NURBS Book Algorithm A5.8) with the deviation it causes, measured.

``remove_knot`` computes the new points with A5.8's two recurrences from both ends of the
affected range (a linear map, see :mod:`core.ops.maps`) and, as a second candidate, the same
points refitted by least squares to the old curve on the spans they influence (all other points
stay); it measures the maximum distance between the old geometry and each and keeps the closer
one (A5.8 whenever it is exact). When even that is
further than the tolerance it refuses with :class:`KnotRemovalError`, carrying the deviation.
``tolerance=None`` removes whatever the deviation and reports it (a rational removal whose
weights would not stay positive is still refused, with WeightError). A closed direction removes the knot
with its periodic images by the least-squares fit and stays closed.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from core.errors import PointCountError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.surface import BSplineSurface

from .errors import KnotRemovalError, NotAKnotError
from .insertion import periodic_knot_vector, snapped_to_knot
from .maps import (
    DirectionMap,
    FloatArray,
    Geometry,
    apply_map,
    direction_of,
    max_deviation,
)
from .projection import local_fit, projection_map

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)


def a58_matrix(knots: FloatArray, degree: int, n: int, u: float) -> sp.csr_matrix:
    """(n-1, n) matrix of one removal of the interior knot ``u`` (A5.8 with t = 0): new points
    ``first..last`` from the left and the right recurrence, the middle one (index
    ``(2r - s - p) // 2``) dropped, every other point kept. The recurrences run on the window of
    old points ``first-1 .. last+1`` they read (as unit vectors), so the cost is O(p^2 + n)."""
    p = degree
    r = int(np.flatnonzero(knots == u)[-1])
    s = int(np.count_nonzero(knots == u))
    first, last = r - p, r - s
    off = first - 1
    window = np.eye(last + 2 - off)                  # old points off .. last+1 as unit rows
    temp = np.zeros_like(window)
    temp[0], temp[-1] = window[0], window[-1]
    i, j, ii, jj = first, last, 1, last - off
    while j - i > 0:
        alpha_i = (u - knots[i]) / (knots[i + p + 1] - knots[i])
        alpha_j = (u - knots[j]) / (knots[j + p + 1] - knots[j])
        temp[ii] = (window[i - off] - (1.0 - alpha_i) * temp[ii - 1]) / alpha_i
        temp[jj] = (window[j - off] - alpha_j * temp[jj + 1]) / (1.0 - alpha_j)
        i, j, ii, jj = i + 1, j - 1, ii + 1, jj - 1
    block = window.copy()                             # new points off .. last+1 before the drop
    i, j = first, last
    while j - i > 0:
        block[i - off], block[j - off] = temp[i - off], temp[j - off]
        i, j = i + 1, j - 1
    dropped = (2 * r - s - p) // 2
    outside = np.concatenate([np.arange(off), np.arange(last + 2, n)])
    local_rows, local_cols = np.nonzero(block)
    rows = np.concatenate([outside, local_rows + off])
    cols = np.concatenate([outside, local_cols + off])
    values = np.concatenate([np.ones(outside.size), block[local_rows, local_cols]])
    keep = rows != dropped
    new_rows = rows[keep] - (rows[keep] > dropped)
    return sp.csr_matrix((values[keep], (new_rows, cols[keep])), shape=(n - 1, n))


def _check_removable(direction: Direction, value: float, times: int) -> float:
    if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
        raise SplineError(f"times: must be an integer >= 1, got {times!r}")
    p, n = direction.degree, direction.n_user
    low, high = direction.domain
    u = snapped_to_knot(direction.knots, float(value))
    closed = direction.mode == "closed"
    if closed and u == high:
        u = low
    knots = direction.knots[p:p + n] if closed else direction.knots
    s = int(np.count_nonzero(knots == u))
    if not (closed or low < u < high) or s == 0:
        raise NotAKnotError(f"value: {value} is not a knot inside the domain ({low}, {high}); "
                            f"only interior knots can be removed")
    if s < times:
        raise NotAKnotError(f"value: knot {u} has multiplicity {s}; cannot remove it {times} times")
    if n - times < p + 1:
        raise PointCountError(f"value: removing knot {u} {times} times would leave {n - times} points; "
                              f"degree {p} needs at least {p + 1}")
    return u


def a58_map(direction: Direction, u: float, times: int) -> DirectionMap:
    """``times`` removals of ``u`` by A5.8 (open or clamped direction)."""
    t, p, n = direction.knots, direction.degree, direction.n_user
    matrix = sp.identity(n, format="csr")
    for _ in range(times):
        matrix = (a58_matrix(t, p, n, u) @ matrix).tocsr()
        t, n = np.delete(t, int(np.flatnonzero(t == u)[-1])), n - 1
    return DirectionMap(matrix, p, t, direction.mode)


def reduced_direction(direction: Direction, u: float, times: int) -> Direction:
    """The direction with ``u`` removed ``times`` times (with its periodic images when closed)."""
    p, n = direction.degree, direction.n_user
    if direction.mode != "closed":
        keep = np.ones(direction.knots.size, bool)
        keep[np.flatnonzero(direction.knots == u)[-times:]] = False
        return Direction(n - times, p, direction.mode, direction.knots[keep])
    low, high = direction.domain
    period = direction.knots[p:p + n]
    keep = np.ones(n, bool)
    keep[np.flatnonzero(period == u)[-times:]] = False
    remaining = period[keep]
    return Direction(n - times, p, "closed", periodic_knot_vector(remaining, high - low, p))


def least_squares_removal_map(direction: Direction, u: float, times: int) -> DirectionMap:
    """The removal as a least-squares fit: for a closed direction over the whole period; for an
    open or clamped one locally -- the points A5.8 computes are refitted to the old curve on the
    spans they influence, every other point is kept (so the ends stay where they are)."""
    target = reduced_direction(direction, u, times)
    if direction.mode == "closed":
        return projection_map(direction, target, fix_ends=False)
    exact = a58_map(direction, u, times)
    return local_fit(direction, target, exact)


def _influence(direction: Direction, u: float) -> tuple[float, float]:
    """The parameters where the basis functions with ``u`` among their knots live: the only
    place an open or clamped removal (A5.8 or its local refit) can change the curve."""
    t, p = direction.knots, direction.degree
    where = np.flatnonzero(t == u)
    return float(t[max(where[0] - p - 1, 0)]), float(t[min(where[-1] + p + 1, t.size - 1)])


def _size(geometry: BSplineCurve | BSplineSurface) -> float:
    """The object's size: its largest control point coordinate (scale-free tolerances use it)."""
    points = geometry.control_points if isinstance(geometry, BSplineCurve) else geometry.control_net
    return float(np.abs(points).max())


class RelativeTolerance(float):
    """A tolerance given as a fraction of the object's size (:func:`_size`), not a distance."""


#: The default of :func:`remove_knot`: 1e-9 of the object's size, so an exact insert-then-remove
#: succeeds at any scale (an absolute 1e-9 refused it at coordinates of 1e150 and accepted a
#: visible change at 1e-12).
RELATIVE = RelativeTolerance(1e-9)


def remove_knot(geometry: Geometry, value: float, times: int = 1, tolerance: float | None = RELATIVE,
                axis: int = 0) -> tuple[Geometry, float]:
    """``geometry`` with the knot ``value`` removed ``times`` times from direction ``axis`` and the
    measured maximum distance between the two (A5.8; see the module docstring).

    ``tolerance`` is a distance; the default :data:`RELATIVE` is 1e-9 of the object's size
    (a :class:`RelativeTolerance` is always a fraction of it). Raises :class:`KnotRemovalError`
    (with ``.deviation``) when the distance would exceed it, and the input is never changed.
    ``tolerance=None`` removes whatever the deviation, but the removal can still be refused: a
    rational object whose new weights would not all be positive raises
    :class:`~core.errors.WeightError`, and a value that is not a removable knot raises
    :class:`NotAKnotError` or :class:`~core.errors.PointCountError`.
    """
    direction = direction_of(geometry, axis)
    u = _check_removable(direction, value, times)
    if tolerance is not None and not (np.isfinite(tolerance) and tolerance >= 0):
        raise SplineError(f"tolerance: must be a finite number >= 0 or None, got {tolerance!r}")
    if isinstance(tolerance, RelativeTolerance):
        tolerance = float(tolerance) * _size(geometry)
    maps = [least_squares_removal_map(direction, u, times)]
    if direction.mode != "closed":
        maps.insert(0, a58_map(direction, u, times))
    within = None if direction.mode == "closed" else _influence(direction, u)
    scored = [(r, max_deviation(geometry, r, axis, within)) for r in (apply_map(geometry, axis, m) for m in maps)]
    # a removable knot: A5.8 is exact and its points well determined, where the fit's points
    # may be ill-conditioned (tiny end basis functions of an open curve); keep A5.8 then
    exact = 64 * np.finfo(float).eps * _size(geometry)
    best = scored[0] if scored[0][1] <= exact else min(scored, key=lambda pair: pair[1])
    if tolerance is None or best[1] <= tolerance:
        return best
    raise KnotRemovalError(
        f"value: removing knot {u} would move the shape by {best[1]:.3g}, more than the tolerance "
        f"{tolerance:.3g}; not removed", best[1], tolerance)
