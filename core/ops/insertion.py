"""Knot insertion (The NURBS Book Algorithm A5.1, Boehm), refinement and Bézier extraction.

Insertion adds a knot and one control point without changing the curve's shape; it is the
operation behind "insert a knot" in the editor and a classic invariant for tests.
"""
from __future__ import annotations

import numpy as np

from ..curve import BSplineCurve
from ..errors import KnotMultiplicityError, ParameterError


def insert_knot(curve: BSplineCurve, value: float, times: int = 1) -> BSplineCurve:
    """Insert ``value`` ``times`` times into the knots (A5.1 in homogeneous coordinates).

    The result has explicit knots and, for a closed curve, becomes an open curve over the
    same wrapped points (insertion breaks the periodic structure) with the same shape.
    """
    p = curve.degree
    low, high = curve.domain
    u = float(value)
    if not np.isfinite(u) or not low <= u <= high:
        raise ParameterError(f"value: knot to insert must lie in the domain [{low}, {high}], got {value}")
    knots = curve.knots
    s = int(np.count_nonzero(knots == u))
    limit = p + 1 if u in (low, high) else p
    if s + times > limit:
        raise KnotMultiplicityError(
            f"value: knot {u} already has multiplicity {s}; inserting {times} more would exceed "
            f"{limit}")
    pw = curve.homogeneous_points()
    n = curve.stored_count
    k = int(curve.direction.spans(np.array([u]))[0])
    if u == high:
        k = n - 1
    for _ in range(times):
        new = np.empty((pw.shape[0] + 1, pw.shape[1]))
        new[: k - p + 1] = pw[: k - p + 1]
        new[k + 1:] = pw[k:]
        for i in range(k - p + 1, k + 1):
            alpha = (u - knots[i]) / (knots[i + p] - knots[i])
            new[i] = alpha * pw[i] + (1.0 - alpha) * pw[i - 1]
        knots = np.insert(knots, k + 1, u)
        pw = new
        k += 1
    weights = pw[:, -1]
    points = pw[:, :-1] / weights[:, None]
    return BSplineCurve(points, p, knots=knots,
                        weights=weights if curve.is_rational else None,
                        mode="open" if curve.mode == "closed" else curve.mode)


def refine_knots(curve: BSplineCurve, values: list[float]) -> BSplineCurve:
    """Insert several knots one after the other (A5.4's result, by repeated A5.1)."""
    for value in sorted(values):
        curve = insert_knot(curve, value)
    return curve


def to_bezier_segments(curve: BSplineCurve) -> list[tuple[np.ndarray, np.ndarray]]:
    """Bézier control points and weights of every span (A5.6's result via insertion)."""
    p = curve.degree
    low, high = curve.domain
    refined = curve
    for value in np.unique(curve.knots[(curve.knots > low) & (curve.knots < high)]):
        need = p - int(np.count_nonzero(refined.knots == value))
        if need > 0:
            refined = insert_knot(refined, float(value), need)
    for end in (low, high):
        need = p + 1 - int(np.count_nonzero(refined.knots == end))
        if need > 0:
            refined = insert_knot(refined, end, need)
    t = refined.knots
    first = int(np.searchsorted(t, low, side="right")) - p - 1
    pts, w = refined.wrapped_control_points, refined.wrapped_weights
    segments = []
    start = first
    for _ in range(int(np.unique(t[(t >= low) & (t <= high)]).size) - 1):
        segments.append((pts[start:start + p + 1].copy(), w[start:start + p + 1].copy()))
        start += p
    return segments
