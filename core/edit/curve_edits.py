"""Edits an editor makes to a curve, as functions returning new curves (never mutating).

Each refuses an impossible edit with a :class:`SplineError` whose message says why, so the
editor can show it and leave the document as it was.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from core.errors import KnotOrderError, PointCountError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction


def _rebuilt(curve: BSplineCurve, points: np.ndarray, weights: np.ndarray,
             knots: np.ndarray | None = None) -> BSplineCurve:
    """Same degree and mode with a new point count: ``knots`` when given, else generated."""
    return BSplineCurve(points, curve.degree, knots=knots, weights=weights, mode=curve.mode)


def kept_knots(curve: BSplineCurve, index: int, inserted: bool) -> np.ndarray | None:
    """A curve's own (not generated) knot vector after a point is inserted before, or removed at,
    ``index``: one knot more or fewer, the others — a double knot and its kink — kept. The knot
    added goes between the Greville abscissae of the new point's neighbours; the knot taken is
    the simple interior knot nearest the removed point's abscissa (a multiple one only when no
    simple one is left). None when the knots are generated, or for a closed curve, whose knots
    follow its period (they are generated again)."""
    direction = curve.direction
    if direction.generated or curve.mode == "closed":
        return None
    p, t = curve.degree, np.array(curve.knots, float)
    n = curve.control_points.shape[0]
    low, high = float(t[p]), float(t[n])
    greville = direction.greville()
    if inserted:
        left = greville[index - 1] if index > 0 else low
        right = greville[index] if index < n else high
        value = min(max(0.5 * (left + right), low), high)
        if not low < value < high:
            value = 0.5 * (low + high)
        if np.count_nonzero(t == value) >= p:        # no knot may exceed multiplicity p inside
            return None
        return np.insert(t, int(np.searchsorted(t, value, side="right")), value)
    inside = np.arange(p + 1, n)                    # t[p] < t[i] <= ... < t[n]: the interior knots
    inside = inside[(t[inside] > low) & (t[inside] < high)]
    if inside.size == 0:
        return None
    target = greville[index]
    counts = np.array([np.count_nonzero(t == t[i]) for i in inside])
    order = np.lexsort((np.abs(t[inside] - target), counts > 1))
    return np.delete(t, inside[order[0]])


def insert_point(curve: BSplineCurve, index: int, point: ArrayLike, weight: float = 1.0) -> BSplineCurve:
    """Insert a control point before ``index`` (``index = n`` appends)."""
    n = curve.control_points.shape[0]
    if not 0 <= index <= n:
        raise SplineError(f"index: must be 0..{n}, got {index}")
    pts = np.insert(curve.control_points, index, np.asarray(point, float)[: curve.dimension], axis=0)
    return _rebuilt(curve, pts, np.insert(curve.weights, index, weight), kept_knots(curve, index, inserted=True))


def remove_point(curve: BSplineCurve, index: int) -> BSplineCurve:
    """Remove control point ``index``; refused when the degree needs more points."""
    n = curve.control_points.shape[0]
    if not 0 <= index < n:
        raise SplineError(f"index: must be 0..{n - 1}, got {index}")
    if n - 1 < curve.degree + 1:
        raise PointCountError(
            f"control_points: a degree-{curve.degree} curve needs at least {curve.degree + 1} points; "
            f"lower the degree before deleting")
    return _rebuilt(curve, np.delete(curve.control_points, index, axis=0), np.delete(curve.weights, index),
                    kept_knots(curve, index, inserted=False))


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


def remove_knot(curve: BSplineCurve, index: int) -> BSplineCurve:
    """The knot ruler's removal by index: knot ``index`` (inside the domain; for a closed curve
    any knot, with its periodic images) removed by :func:`core.ops.remove_knot` without a
    tolerance -- exact when the knot is removable, otherwise the closer of A5.8 and a local
    least-squares refit, clamped ends kept. Callers that must bound the change use
    ``core.ops.remove_knot`` with a tolerance, which also reports the deviation."""
    from core.ops import remove_knot as remove_knot_value

    t = curve.knots
    if not 0 <= index < t.size:
        raise SplineError(f"knots[{index}]: no such knot; the curve has {t.size}")
    value = float(t[index])
    low, high = curve.domain
    if curve.mode == "closed":
        value = low + (value - low) % (high - low)
    elif not low < value < high:
        raise SplineError(f"knots[{index}]: only knots inside the domain ({low}, {high}) can be removed")
    return remove_knot_value(curve, value, tolerance=None)[0]


__all__ = ["insert_point", "remove_point", "nearest_segment", "moved_knots",
           "periodic_knots", "remove_knot"]
