"""Where curves end and meet: the ends of two curves nearest each other (the default ends of a
blend or match), and four curves that bound a patch put in the order and direction a Coons patch
takes them (P&T 10.5). The editor's commands and the ``knotwork`` verbs share these, so a verb
and its menu command pick the same ends and give the same result."""
from __future__ import annotations

from typing import Sequence

import numpy as np

from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3
from core.ops import reverse


def box_size(curves: Sequence[BSplineCurve]) -> float:
    """The diagonal of the curves' control points' box (1 when they are all one point)."""
    points = np.vstack([pad3(c.control_points) for c in curves])
    return float(np.linalg.norm(points.max(axis=0) - points.min(axis=0))) or 1.0


ENDS = ("start", "end")


def end_point(curve: BSplineCurve, end: str) -> np.ndarray:
    """The point at the curve's ``end`` ("start" or "end"), as x, y, z."""
    return pad3(curve.evaluate(np.array([curve.domain[0 if end == "start" else 1]], float)))[0]


def nearest_ends(a: BSplineCurve, b: BSplineCurve) -> tuple[str, str]:
    """The ends of ``a`` and ``b`` that lie nearest each other (first such pair on a tie)."""
    pairs = [(float(np.linalg.norm(end_point(a, ea) - end_point(b, eb))), ea, eb) for ea in ENDS for eb in ENDS]
    _, ea, eb = min(pairs, key=lambda p: p[0])
    return ea, eb


def curve_ends(curve: BSplineCurve) -> tuple[np.ndarray, np.ndarray]:
    points = pad3(curve.evaluate(np.array(curve.domain, float)))
    return points[0], points[1]


def arrange_boundary(curves: Sequence[BSplineCurve]) -> tuple[BSplineCurve, BSplineCurve, BSplineCurve, BSplineCurve]:
    """Four curves that bound a patch, in any order and direction, as ``coons``' c0, c1, d0, d1:
    c0 is the first; d0 and d1 the curves that meet its start and its end, turned to leave c0;
    c1 the last, turned to run from d0's end to d1's end. Curves that do not close a loop are
    returned as given (the core then names the corner that misses)."""
    c0, rest = curves[0], list(curves[1:])
    ends = [curve_ends(c) for c in curves]
    scale = box_size(curves)

    def touching(point: np.ndarray, pool: list[BSplineCurve]) -> tuple[BSplineCurve, bool] | None:
        best = min(((min(np.linalg.norm(curve_ends(c)[k] - point) for k in (0, 1)), i) for i, c in enumerate(pool)))
        if best[0] > 1e-6 * scale:
            return None
        c = pool.pop(best[1])
        start, end = curve_ends(c)
        return (c, False) if np.linalg.norm(start - point) <= np.linalg.norm(end - point) else (c, True)

    a, b = ends[0]
    d0, d1 = touching(a, rest), touching(b, rest)
    if d0 is None or d1 is None:
        return curves[0], curves[1], curves[2], curves[3]
    e0, e1 = (reverse(d0[0]) if d0[1] else d0[0]), (reverse(d1[0]) if d1[1] else d1[0])
    c1 = rest[0]
    start = curve_ends(c1)[0]
    if np.linalg.norm(start - curve_ends(e0)[1]) > np.linalg.norm(start - curve_ends(e1)[1]):
        c1 = reverse(c1)
    return c0, c1, e0, e1
