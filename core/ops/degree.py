"""Degree elevation (the result of The NURBS Book Algorithm A5.9) and reduction, along one direction.

Elevation raises one degree at a time by the Prautzsch--Piper algorithm (:func:`prautzsch_piper`):
a sum of ``p + 1`` splines of degree ``p + 1`` whose coefficients are the old control points,
each refined onto the raised knots by the Oslo algorithm (:mod:`.oslo`). Every step is a convex
combination, so the shape is kept to rounding for any knot spacing -- A5.9's knot removal step
is not needed -- and every breakpoint keeps its continuity (multiplicity ``s`` becomes
``s + t``). An open direction is clamped at its domain first; a closed one is raised over its
periodic knot sequence and stays closed.

Reduction (a least-squares equivalent of A5.11) projects onto degree ``p - 1`` with every
interior knot's multiplicity lowered by one (kept at least one), which is exactly the space an
elevation came from: reducing an elevated curve gives the original back.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from core.errors import DegreeError, SplineError
from core.geometry.direction import Direction
from core.geometry.knots import MAX_DEGREE

from .errors import DegreeReductionError
from .insertion import periodic_knot_vector, refinement_map
from .maps import DirectionMap, FloatArray, Geometry, apply_map, direction_of, max_deviation
from .oslo import refinement_matrix
from .projection import projection_map

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)


def _periodic_target(direction: Direction, degree: int, change: int) -> Direction:
    """Closed direction of ``degree`` on the same breakpoints, each multiplicity + ``change``
    (kept between 1 and the new degree)."""
    p, n = direction.degree, direction.n_user
    low, high = direction.domain
    values, counts = np.unique(direction.knots[p:p + n], return_counts=True)
    counts = np.clip(counts + change, 1, degree)
    period = np.repeat(values, counts)
    return Direction(period.size, degree, "closed", periodic_knot_vector(period, high - low, degree))


def _raised_knots(knots: FloatArray) -> FloatArray:
    """The knot vector with every distinct value once more."""
    values, counts = np.unique(knots, return_counts=True)
    return np.repeat(values, counts + 1)


def prautzsch_piper(knots: FloatArray, degree: int) -> tuple[sp.csr_matrix, FloatArray]:
    """Map raising a spline of ``degree`` on ``knots`` (any knot vector, ``N`` coefficients) by
    one degree, and the raised knots (every value once more).

    Prautzsch & Piper, "A fast algorithm to raise the degree of spline curves" (CAGD 8, 1991):
    ``(p + 1) s = sum_r s_r`` for ``r = 0..p``, where ``s_r`` has degree ``p + 1`` on the knots
    ``t`` with every ``t_m``, ``m = r mod (p + 1)``, doubled, and its coefficients are the old
    ones with every ``P_i``, ``i = r mod (p + 1)``, written twice. Each ``s_r`` is refined onto
    the raised knots by the Oslo algorithm; every step is a convex combination, so the result
    is exact to rounding for any knot spacing (the same curve A5.9 computes, without its knot
    removal step, which is unstable next to close knots)."""
    p, t = degree, np.asarray(knots, float)
    n = t.size - p - 1
    raised = _raised_knots(t)
    total = sp.csr_matrix((raised.size - p - 2, n))
    for r in range(p + 1):
        doubled = np.arange(r, t.size, p + 1)
        coarse = np.sort(np.concatenate([t, t[doubled]]))
        source = np.sort(np.concatenate([np.arange(n), np.arange(r, n, p + 1)]))
        repeat = sp.csr_matrix((np.ones(source.size), (np.arange(source.size), source)), shape=(source.size, n))
        total = total + refinement_matrix(coarse, raised, p + 1) @ repeat
    return (total / (p + 1)).tocsr(), raised


def _clamped(direction: Direction) -> tuple[sp.csr_matrix, FloatArray]:
    """An open direction as a clamped one over its domain (the ends inserted to multiplicity
    ``p`` by A5.1 and the outer points dropped): the same shape on the domain."""
    p = direction.degree
    low, high = direction.domain
    t = direction.knots
    if direction.mode == "clamped":
        return sp.identity(direction.n_user, format="csr"), t
    need = [low] * (p - int(np.count_nonzero(t == low))) + [high] * (p - int(np.count_nonzero(t == high)))
    dmap = refinement_map(direction, need) if need else DirectionMap(
        sp.identity(direction.n_user, format="csr"), p, t, "open")
    assert dmap.knots is not None
    k = dmap.knots
    first, last = int(np.flatnonzero(k == low)[0]), int(np.flatnonzero(k == high)[0])
    knots = np.concatenate([[low], k[first:last + p], [high]])
    return dmap.matrix[first - 1:last], knots


def _closed_elevation(direction: Direction) -> DirectionMap:
    """A closed direction raised by one degree and kept closed: its wrapped points are repeated
    over enough periods on each side that every raised periodic basis function has its whole
    knot window inside, raised as an open spline (:func:`prautzsch_piper`), and each new user
    point read off the raised function whose window is that point's."""
    p, n = direction.degree, direction.n_user
    low, high = direction.domain
    period, t = high - low, direction.knots
    target = _periodic_target(direction, p + 1, 1)
    extra = -(-(2 * p + 4) // n)                              # periods of padding on each side
    i = np.arange((2 * extra + 1) * n + 2 * p + 1)
    shift = i - p - extra * n
    knots = t[p + shift % n] + (shift // n) * period          # the middle period is t_p .. t_{p+n}
    stored = knots.size - p - 1
    wrap = sp.csr_matrix((np.ones(stored), (np.arange(stored), (np.arange(stored) - extra * n) % n)),
                         shape=(stored, n))
    matrix, raised = prautzsch_piper(knots, p)
    offset = int(np.searchsorted(raised, low, side="left")) - (p + 1)   # raised index of user 0
    rows = offset + np.arange(target.n_user)
    return DirectionMap((matrix[rows] @ wrap).tocsr(), p + 1, target.knots, "closed")


def elevation_map(direction: Direction, times: int = 1) -> DirectionMap:
    """Map raising the degree by ``times`` without changing the shape (the result of A5.9, by
    the Prautzsch--Piper algorithm once per degree)."""
    p = direction.degree
    if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
        raise SplineError(f"times: must be an integer >= 1, got {times!r}")
    if p + times > MAX_DEGREE:
        raise DegreeError(f"times: degree {p} + {times} = {p + times} exceeds the maximum degree {MAX_DEGREE}")
    if direction.mode == "closed":
        dmap = _closed_elevation(direction)
        for _ in range(times - 1):
            assert dmap.knots is not None
            step = _closed_elevation(Direction(dmap.matrix.shape[0], dmap.degree, "closed", dmap.knots))
            dmap = DirectionMap((step.matrix @ dmap.matrix).tocsr(), step.degree, step.knots, "closed")
        return dmap
    matrix, knots = _clamped(direction)
    for q in range(p, p + times):
        step, knots = prautzsch_piper(knots, q)
        matrix = (step @ matrix).tocsr()
    return DirectionMap(matrix, p + times, knots, "clamped")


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
