"""Edits an editor makes to a curve, as functions returning new curves (never mutating).

Each refuses an impossible edit with a :class:`SplineError` whose message says why, so the
editor can show it and leave the document as it was.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .basis import basis_functions
from .curve import BSplineCurve
from .direction import Direction
from .errors import KnotOrderError, PointCountError, SplineError, WeightError


def _rebuilt(curve: BSplineCurve, points: np.ndarray, weights: np.ndarray) -> BSplineCurve:
    """Same degree and mode with a new point count; knots are generated for the mode."""
    return BSplineCurve(points, curve.degree, weights=weights, mode=curve.mode)


def insert_point(curve: BSplineCurve, index: int, point: ArrayLike, weight: float = 1.0) -> BSplineCurve:
    """Insert a control point before ``index`` (``index = n`` appends)."""
    n = curve.control_points.shape[0]
    if not 0 <= index <= n:
        raise SplineError(f"index: must be 0..{n}, got {index}")
    pts = np.insert(curve.control_points, index, np.asarray(point, float)[: curve.dimension], axis=0)
    return _rebuilt(curve, pts, np.insert(curve.weights, index, weight))


def remove_point(curve: BSplineCurve, index: int) -> BSplineCurve:
    """Remove control point ``index``; refused when the degree needs more points."""
    n = curve.control_points.shape[0]
    if not 0 <= index < n:
        raise SplineError(f"index: must be 0..{n - 1}, got {index}")
    if n - 1 < curve.degree + 1:
        raise PointCountError(
            f"control_points: a degree-{curve.degree} curve needs at least {curve.degree + 1} points; "
            f"lower the degree before deleting")
    return _rebuilt(curve, np.delete(curve.control_points, index, axis=0), np.delete(curve.weights, index))


def set_weight(curve: BSplineCurve, index: int, weight: float) -> BSplineCurve:
    if not (np.isfinite(weight) and weight > 0):
        raise WeightError(f"weights[{index}]: must be finite and > 0, got {weight}")
    w = np.array(curve.weights)
    w[index] = weight
    return curve.with_weights(w)


def nearest_segment(points: np.ndarray, target: np.ndarray, closed: bool) -> tuple[int, float, float]:
    """Segment ``(i, i+1)`` of a polyline nearest to ``target``: (i, distance, t along it)."""
    a = points
    b = np.roll(points, -1, axis=0) if closed else points[1:]
    a = a if closed else points[:-1]
    ab = b - a
    denom = np.einsum("ij,ij->i", ab, ab)
    t = np.clip(np.einsum("ij,ij->i", target - a, ab) / np.where(denom > 0, denom, 1.0), 0, 1)
    dist = np.linalg.norm(a + t[:, None] * ab - target, axis=1)
    i = int(np.argmin(dist))
    return i, float(dist[i]), float(t[i])


def moved_knots(direction: Direction, index: int, value: float) -> np.ndarray:
    """The knot vector of a direction with knot ``index`` moved to ``value``; it must stay
    between its neighbours. A closed direction keeps its spacing periodic (copies move too)."""
    t = np.array(direction.knots)
    lo, hi = (float(t[index]), float(t[index])) if index <= 0 or index >= t.size - 1 else \
        (float(t[index - 1]), float(t[index + 1]))
    if not lo <= value <= hi:
        raise KnotOrderError(f"knots[{index}]: must stay between its neighbours {lo} and {hi}, got {value}")
    if direction.mode == "closed":
        return periodic_knots(t, direction.n_user, direction.degree, index, value)
    t[index] = value
    return t


def move_knot(curve: BSplineCurve, index: int, value: float) -> BSplineCurve:
    """The curve with knot ``index`` moved to ``value`` (see :func:`moved_knots`)."""
    return curve.with_knots(moved_knots(curve.direction, index, value))


def periodic_knots(knots: np.ndarray, n_user: int, degree: int, index: int, value: float) -> np.ndarray:
    """A closed knot vector with knot ``index`` moved and its periodic copies moved with it."""
    p = degree
    t = np.array(knots, float)
    period = t[p + n_user] - t[p]
    t[index] = value
    k = (index - p) % n_user + p                   # the copy inside [t_p, t_{p+n})
    base = value - (index - k) // n_user * period
    for j in range(t.size):
        if (j - k) % n_user == 0:
            t[j] = base + (j - k) // n_user * period
    return t


def insert_knot_at(curve: BSplineCurve, value: float) -> BSplineCurve:
    """Shape-preserving knot insertion (A5.1). A closed curve cannot stay periodic after one
    insertion, so it becomes an open curve over its wrapped points (same shape)."""
    from .ops import insert_knot

    return insert_knot(curve, value)


def remove_knot(curve: BSplineCurve, index: int) -> BSplineCurve:
    """Remove knot ``index`` (inside the domain) and one control point.

    The new control points are the least-squares best fit of the old curve (in homogeneous
    coordinates for NURBS) on the reduced knot vector, sampled densely on every span; clamped
    ends stay exactly where they were. When the knot is removable (for instance one that was just
    inserted) this recovers the curve exactly, which is what The NURBS Book's A5.8 decides with a
    tolerance; otherwise it is the smallest change of shape in the least-squares sense.
    """
    p = curve.degree
    t = curve.knots
    low, high = curve.domain
    if curve.mode == "closed":
        raise SplineError("knots: knots of a closed curve cannot be removed one by one; "
                          "change the point count instead")
    if not low < t[index] < high:
        raise SplineError(f"knots[{index}]: only knots inside the domain ({low}, {high}) can be removed")
    n = curve.control_points.shape[0]
    if n - 1 < p + 1:
        raise PointCountError(f"control_points: removing a knot would leave {n - 1} points, "
                              f"degree {p} needs {p + 1}")
    new_knots = np.delete(t, index)
    breaks = np.unique(t[(t >= low) & (t <= high)])
    steps = np.linspace(0, 1, 2 * p + 4)[:-1]
    u = np.append((breaks[:-1, None] + steps[None, :] * np.diff(breaks)[:, None]).ravel(), high)
    rational = curve.is_rational
    source = curve.homogeneous_points() if rational else curve.wrapped_control_points
    target = basis_functions(t, p, u) @ source                      # (m, D) samples of the old curve
    basis = basis_functions(new_knots, p, u).toarray()               # (m, n - 1)
    fixed = {0: source[0], n - 2: source[-1]} if curve.mode == "clamped" else {}
    free = [j for j in range(n - 1) if j not in fixed]
    rhs = target - sum((np.outer(basis[:, j], value) for j, value in fixed.items()), np.zeros_like(target))
    solution, *_ = np.linalg.lstsq(basis[:, free], rhs, rcond=None)
    coeffs = np.empty((n - 1, source.shape[1]))
    coeffs[free] = solution
    for j, value in fixed.items():
        coeffs[j] = value
    if not rational:
        return BSplineCurve(coeffs, p, knots=new_knots, mode=curve.mode)
    weights = coeffs[:, -1]
    if np.any(weights <= 0):
        raise WeightError(f"knots[{index}]: removing this knot would need a weight <= 0; not removed")
    return BSplineCurve(coeffs[:, :-1] / weights[:, None], p, knots=new_knots, weights=weights, mode=curve.mode)


__all__ = ["insert_point", "remove_point", "set_weight", "nearest_segment", "moved_knots", "move_knot",
           "periodic_knots", "insert_knot_at", "remove_knot"]
