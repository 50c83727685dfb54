"""Knot insertion (The NURBS Book Algorithm A5.1, Boehm), refinement (A5.4's result) and Bézier
decomposition (A5.6's result), as linear maps along one direction (see :mod:`core.ops.maps`).

Insertion adds a knot and one control point without changing the shape. A closed direction stays
closed: the knot is inserted together with all its periodic images, which keeps the knot spacing
periodic and the points periodic (one more user point).
"""
from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from ..curve import BSplineCurve
from ..direction import Direction
from ..errors import KnotMultiplicityError, ParameterError, SplineError
from .maps import (
    DirectionMap,
    FloatArray,
    Geometry,
    apply_map,
    compose,
    direction_after,
    direction_of,
    open_view,
    wrap_matrix,
)


def checked_value(direction: Direction, value: float, name: str = "value") -> float:
    low, high = direction.domain
    u = float(value)
    if not np.isfinite(u) or not low <= u <= high:
        raise ParameterError(f"{name}: must lie in the domain [{low}, {high}], got {value}")
    return u


def snapped_to_knot(knots: FloatArray, u: float) -> float:
    """``u``, or the knot it is within a few rounding errors of: a span of width 1e-17 would
    be a double knot in all but name, and its power basis would overflow."""
    nearest = knots[int(np.argmin(np.abs(knots - u)))]
    return float(nearest) if abs(nearest - u) <= 1e-13 * max(1.0, float(np.abs(knots).max())) else u


def periodic_knot_vector(period: FloatArray, span: float, degree: int) -> FloatArray:
    """Full closed knot vector ``t_0..t_{n+2p}`` from the ``n`` sorted knots of one period
    ``[t_p, t_p + span)``, extended by ``p + 1`` periodic copies on each side."""
    n = period.size
    j = np.arange(-degree, n + degree + 1)
    return period[j % n] + (j // n) * span


def boehm_matrix(knots: FloatArray, degree: int, n: int, span: int, u: float) -> FloatArray:
    """(n+1, n) matrix of one insertion of ``u`` in span ``span`` (A5.1): ``Q_i = a_i P_i +
    (1 - a_i) P_{i-1}`` for ``i = k-p+1..k``, the other points shifted or kept."""
    p, k = degree, span
    matrix = np.zeros((n + 1, n))
    keep = np.arange(k - p + 1)
    matrix[keep, keep] = 1.0
    shifted = np.arange(k + 1, n + 1)
    matrix[shifted, shifted - 1] = 1.0
    i = np.arange(k - p + 1, k + 1)
    alpha = (u - knots[i]) / (knots[i + p] - knots[i])
    matrix[i, i] = alpha
    matrix[i, i - 1] = 1.0 - alpha
    return matrix


def _open_insertion(direction: Direction, u: float) -> DirectionMap:
    t, p, n = direction.knots, direction.degree, direction.n_user
    k = int(direction.spans(np.array([u]))[0])
    knots = np.insert(t, k + 1, u)
    return DirectionMap(boehm_matrix(t, p, n, k, u), p, knots, direction.mode)


def _periodic_insertion(direction: Direction, u: float) -> DirectionMap:
    """Insert ``u`` and its images ``u + k T``: Boehm's formula on the bi-infinite periodic
    sequences, read over one period of the new points (indices ``k-p+1 .. k-p+1+n``)."""
    t, p, n = direction.knots, direction.degree, direction.n_user
    low, high = direction.domain
    period = high - low
    u = low if u == high else u
    k = int(np.searchsorted(t, u, side="right")) - 1            # p <= k < p + n
    tau = lambda i: t[p + (i - p) % n] + ((i - p) // n) * period  # noqa: E731
    i = np.arange(k - p + 1, k - p + 2 + n)
    rows = i % (n + 1)
    matrix = np.zeros((n + 1, n))
    moved = i <= k
    im = i[moved]
    alpha = (u - tau(im)) / (tau(im + p) - tau(im))
    np.add.at(matrix, (rows[moved], im % n), alpha)
    np.add.at(matrix, (rows[moved], (im - 1) % n), 1.0 - alpha)
    matrix[rows[~moved], (i[~moved] - 1) % n] = 1.0
    one_period = np.sort(np.append(t[p:p + n], u))
    return DirectionMap(matrix, p, periodic_knot_vector(one_period, period, p), "closed")


def insertion_map(direction: Direction, value: float, times: int = 1) -> DirectionMap:
    """Map inserting ``value`` ``times`` times (A5.1 repeated), refusing a multiplicity above
    ``p`` inside the domain (``p + 1`` at the ends of a non-closed direction)."""
    u = checked_value(direction, value)
    if isinstance(times, bool) or not isinstance(times, (int, np.integer)) or times < 1:
        raise SplineError(f"times: must be an integer >= 1, got {times!r}")
    p = direction.degree
    low, high = direction.domain
    closed = direction.mode == "closed"
    u = snapped_to_knot(direction.knots, u)
    if closed and u == high:
        u = low
    period = direction.knots[p:p + direction.n_user] if closed else direction.knots
    s = int(np.count_nonzero(period == u))
    limit = p + 1 if u in (low, high) and not closed else p
    if s + times > limit:
        raise KnotMultiplicityError(
            f"value: knot {u} already has multiplicity {s}; inserting {times} more would exceed {limit}")
    step = _periodic_insertion if closed else _open_insertion
    dmap = step(direction, u)
    for _ in range(times - 1):
        dmap = compose(step(direction_after(dmap), u), dmap)
    return dmap


def refinement_map(direction: Direction, values: Iterable[float]) -> DirectionMap:
    """Map inserting every value of ``values`` (repeats allowed) -- A5.4's result."""
    dmap = DirectionMap(np.eye(direction.n_user), direction.degree, direction.knots, direction.mode)
    current = direction
    for value in sorted(float(v) for v in values):
        dmap = compose(insertion_map(current, value), dmap)
        current = direction_after(dmap)
    return dmap


def insert_knot(geometry: Geometry, value: float, times: int = 1, axis: int = 0) -> Geometry:
    """``geometry`` with ``value`` inserted ``times`` times into direction ``axis`` (A5.1; a
    surface direction is A5.3). The shape is unchanged; a closed direction stays closed.

    >>> c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], degree=3)
    >>> insert_knot(c, 0.5).control_points.shape
    (5, 2)
    """
    return apply_map(geometry, axis, insertion_map(direction_of(geometry, axis), value, times))


def refine_knots(geometry: Geometry, values: Iterable[float], axis: int = 0) -> Geometry:
    """``geometry`` with all ``values`` inserted into direction ``axis`` (shape unchanged)."""
    return apply_map(geometry, axis, refinement_map(direction_of(geometry, axis), values))


def bezier_map(direction: Direction) -> tuple[DirectionMap, FloatArray]:
    """Map to the Bézier points of every span of the domain (``m p + 1`` points, joints shared)
    and the ``m + 1`` breakpoints: every breakpoint refined to multiplicity ``p`` (the ends to
    ``p + 1``), the result of A5.6. A closed direction is decomposed over its wrapped points."""
    view = open_view(direction)
    p = view.degree
    low, high = view.domain
    t = view.knots
    breaks = np.unique(t[(t >= low) & (t <= high)])
    counts = np.array([np.count_nonzero(t == b) for b in breaks])
    need = np.where((breaks == low) | (breaks == high), p + 1, p) - counts
    refined = refinement_map(view, np.repeat(breaks, np.maximum(need, 0)))
    assert refined.knots is not None
    first = int(np.searchsorted(refined.knots, low, side="right")) - p - 1
    rows = refined.matrix[first:first + (breaks.size - 1) * p + 1]
    if direction.mode == "closed":
        rows = rows @ wrap_matrix(direction)
    knots = np.concatenate([[low], np.repeat(breaks, p), [high]])
    return DirectionMap(rows, p, knots, "clamped"), breaks


def to_bezier(curve: BSplineCurve) -> list[BSplineCurve]:
    """The Bézier segments of a curve (A5.6's result), one clamped curve of ``p + 1`` points
    per non-empty span; each keeps its parameter interval as its domain."""
    dmap, breaks = bezier_map(curve.direction)
    whole = apply_map(curve, 0, dmap)
    p = curve.degree
    points, weights = whole.control_points, whole.weights
    return [BSplineCurve(points[k * p:(k + 1) * p + 1], p, knots=[a] * (p + 1) + [b] * (p + 1),
                         weights=weights[k * p:(k + 1) * p + 1] if curve.is_rational else None)
            for k, (a, b) in enumerate(zip(breaks[:-1], breaks[1:]))]


def to_bezier_segments(curve: BSplineCurve) -> list[tuple[FloatArray, FloatArray]]:
    """Bézier control points and weights of every span (see :func:`to_bezier`)."""
    return [(segment.control_points.copy(), segment.weights.copy()) for segment in to_bezier(curve)]
