"""Knot insertion (The NURBS Book Algorithm A5.1, Boehm), refinement (A5.4's result) and Bézier
decomposition (A5.6's result), as linear maps along one direction (see :mod:`core.ops.maps`).

Insertion adds a knot and one control point without changing the shape. A closed direction stays
closed: the knot is inserted together with all its periodic images, which keeps the knot spacing
periodic and the points periodic (one more user point).
"""
from __future__ import annotations

from collections.abc import Iterable
from math import comb
from typing import TYPE_CHECKING

import numpy as np

from core.errors import KnotMultiplicityError, ParameterError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.knots import find_spans
from core.geometry.piecewise import SpanBasis

from .maps import (
    DirectionMap,
    FloatArray,
    Geometry,
    apply_map,
    direction_of,
    open_view,
    wrap_matrix,
)

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)


def checked_value(direction: Direction, value: float, name: str = "value") -> float:
    low, high = direction.domain
    try:
        u = float(value)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: must be a number in the domain [{low}, {high}], got {value!r}") from None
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


def boehm_matrix(knots: FloatArray, degree: int, n: int, span: int, u: float) -> sp.csr_matrix:
    """(n+1, n) matrix of one insertion of ``u`` in span ``span`` (A5.1): ``Q_i = a_i P_i +
    (1 - a_i) P_{i-1}`` for ``i = k-p+1..k``, the other points kept or shifted."""
    p, k = degree, span
    i = np.arange(k - p + 1, k + 1)
    alpha = (u - knots[i]) / (knots[i + p] - knots[i])
    keep, shifted = np.arange(k - p + 1), np.arange(k + 1, n + 1)
    rows = np.concatenate([keep, shifted, i, i])
    cols = np.concatenate([keep, shifted - 1, i, i - 1])
    values = np.concatenate([np.ones(keep.size + shifted.size), alpha, 1.0 - alpha])
    return sp.csr_matrix((values, (rows, cols)), shape=(n + 1, n))


def _open_step(t: FloatArray, p: int, n: int, u: float) -> tuple[sp.csr_matrix, FloatArray]:
    k = int(find_spans(t, p, n, np.array([u]))[0])
    return boehm_matrix(t, p, n, k, u), np.insert(t, k + 1, u)


def _periodic_step(t: FloatArray, p: int, n: int, u: float) -> tuple[sp.csr_matrix, FloatArray]:
    """Insert ``u`` and its images ``u + k T``: Boehm's formula on the bi-infinite periodic
    sequences, read over one period of the new points (indices ``k-p+1 .. k-p+1+n``)."""
    low, period = t[p], t[p + n] - t[p]
    k = int(np.searchsorted(t, u, side="right")) - 1            # p <= k < p + n
    tau = lambda i: t[p + (i - p) % n] + ((i - p) // n) * period  # noqa: E731
    i = np.arange(k - p + 1, k - p + 2 + n)
    moved, kept = i[i <= k], i[i > k]
    alpha = (u - tau(moved)) / (tau(moved + p) - tau(moved))
    rows = np.concatenate([moved, moved, kept]) % (n + 1)
    cols = np.concatenate([moved, moved - 1, kept - 1]) % n
    values = np.concatenate([alpha, 1.0 - alpha, np.ones(kept.size)])
    matrix = sp.csr_matrix((values, (rows, cols)), shape=(n + 1, n))    # duplicates add up
    one_period = np.sort(np.append(t[p:p + n], u))
    assert one_period[0] == low
    return matrix, periodic_knot_vector(one_period, period, p)


def _checked_insertion(direction: Direction, value: float, times: int) -> float:
    """The value to insert (snapped, wrapped to the period's start when closed), refusing a
    multiplicity above ``p`` inside the domain (``p + 1`` at the ends of a non-closed one)."""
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
    return u


def _insertions(direction: Direction, values: list[float]) -> DirectionMap:
    """A5.1 once per (checked, sorted) value, composed; raw arrays inside the loop."""
    step = _periodic_step if direction.mode == "closed" else _open_step
    t, p, n = direction.knots, direction.degree, direction.n_user
    matrix = sp.identity(n, format="csr")
    for u in values:
        one, t = step(t, p, n, u)
        matrix, n = (one @ matrix).tocsr(), n + 1
    return DirectionMap(matrix, p, t, direction.mode)


def insertion_map(direction: Direction, value: float, times: int = 1) -> DirectionMap:
    """Map inserting ``value`` ``times`` times (A5.1 repeated)."""
    return _insertions(direction, [_checked_insertion(direction, value, times)] * times)


def refinement_map(direction: Direction, values: Iterable[float]) -> DirectionMap:
    """Map inserting every value of ``values`` (repeats allowed) -- A5.4's result."""
    wanted = np.sort(np.asarray([float(v) for v in values], dtype=float))
    distinct, counts = np.unique(wanted, return_counts=True)
    checked = [_checked_insertion(direction, float(v), int(k)) for v, k in zip(distinct, counts)]
    return _insertions(direction, sorted(np.repeat(checked, counts).tolist()))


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


def power_to_bernstein(degree: int) -> FloatArray:
    """(p+1, p+1) matrix taking the coefficients of ``x^l``, ``x = s - 1/2``, to the Bernstein
    coefficients in ``s`` on [0, 1]: ``s^i = sum_j C(j, i) / C(p, i) B_j(s)``."""
    p = degree
    out = np.zeros((p + 1, p + 1))
    for l in range(p + 1):
        for i in range(l + 1):
            shift = comb(l, i) * (-0.5) ** (l - i)
            j = np.arange(i, p + 1)
            out[j, l] += shift * np.array([comb(int(jj), i) for jj in j]) / comb(p, i)
    return out


def bezier_map(direction: Direction) -> tuple[DirectionMap, FloatArray]:
    """Map to the Bézier points of every span of the domain (``m p + 1`` points, joints shared)
    and the ``m + 1`` breakpoints: what A5.6 computes by insertion, here read off each span's
    power form (seed 000's Taylor expansion, :class:`core.geometry.piecewise.SpanBasis`) by the
    power-to-Bernstein change of basis, for all spans at once. A closed direction is decomposed
    over its wrapped points."""
    view = open_view(direction)
    p = view.degree
    basis = SpanBasis(view.knots, p, view.n_user)
    local = np.einsum("jl,skl->sjk", power_to_bernstein(p), basis.matrix)     # (S, p+1 Bézier, p+1)
    spans = basis.spans.size
    first_row = np.where(np.arange(spans) == 0, 0, 1)                         # joints: once
    rows, cols, values = [], [], []
    for j in range(p + 1):
        take = np.flatnonzero(j >= first_row)
        for k in range(p + 1):
            rows.append(take * p + j)
            cols.append(basis.spans[take] - p + k)
            values.append(local[take, j, k])
    matrix = sp.csr_matrix((np.concatenate(values), (np.concatenate(rows), np.concatenate(cols))),
                           shape=(spans * p + 1, view.n_user))
    if direction.mode == "closed":
        matrix = (matrix @ wrap_matrix(direction)).tocsr()
    breaks = np.append(basis.low, basis.low[-1] + basis.width[-1])
    breaks[-1] = view.domain[1]
    knots = np.concatenate([[breaks[0]], np.repeat(breaks, p), [breaks[-1]]])
    return DirectionMap(matrix, p, knots, "clamped"), breaks


def bezier_form(geometry: Geometry, axis: int = 0) -> Geometry:
    """The same shape with every breakpoint of direction ``axis`` at multiplicity ``p`` (the
    ends clamped): its control points are the Bézier points of all spans, joints shared."""
    return apply_map(geometry, axis, bezier_map(direction_of(geometry, axis))[0])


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
