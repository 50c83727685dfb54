"""Joining curves end to end and extending a curve past an end.

``join`` brings every piece to a clamped form (A5.1 at open ends), the highest degree (A5.9) and
consecutive parameter ranges proportional to the pieces' control polygon lengths, then
concatenates the control points with a knot of multiplicity ``p`` (C0) at every joint; a
rational piece's weights are scaled (which leaves its shape alone) so the joint weights agree.
``extend`` adds a line, a tangent circular arc of the end's curvature (exact, rational), or the
end span's own polynomial continued ("smooth", by de Casteljau subdivision beyond the span,
A5.6's idea) and joins it on, removing the joint knot again as far as that is exact (A5.8).
"""
from __future__ import annotations

from collections.abc import Sequence
from typing import Literal, overload

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve

from .degree import elevate_degree
from .errors import NoIntersectionError
from .insertion import to_bezier
from .pieces import reverse

FloatArray = NDArray[np.float64]
ENDS = ("start", "end")


def _clamped(curve: BSplineCurve) -> BSplineCurve:
    from core.construct.compatible import clamped_form  # construct builds on ops; imported late

    return clamped_form(curve)


def _end_point(curve: BSplineCurve, end: str) -> FloatArray:
    return curve.evaluate([curve.domain[0 if end == "start" else 1]])[0]


def check_end(end: object, name: str = "end") -> str:
    if end not in ENDS:
        raise SplineError(f"{name}: must be 'start' or 'end', got {end!r}")
    return str(end)


def _oriented(curves: list[BSplineCurve], tolerance: float) -> list[BSplineCurve]:
    """The pieces turned so each one's end meets the next one's start (first and then each next
    piece reversed where that is what makes them meet)."""
    out = list(curves)
    if len(out) > 1:
        a, b = out[0], out[1]
        gaps = {(ea, eb): float(np.linalg.norm(_end_point(a, ea) - _end_point(b, eb))) for ea in ENDS for eb in ENDS}
        ea, _ = min(gaps, key=gaps.get)      # type: ignore[arg-type]
        if ea == "start":
            out[0] = reverse(a)
    for k in range(1, len(out)):
        end = _end_point(out[k - 1], "end")
        to_start = float(np.linalg.norm(_end_point(out[k], "start") - end))
        to_end = float(np.linalg.norm(_end_point(out[k], "end") - end))
        if to_end < to_start:
            out[k] = reverse(out[k])
        gap = min(to_start, to_end)
        if gap > tolerance:
            raise NoIntersectionError(f"curves[{k}]: does not meet curves[{k - 1}] (the nearest ends are {gap:.3g} "
                                      f"apart, more than the tolerance {tolerance:.3g})")
    return out


@overload
def join(curves: Sequence[BSplineCurve], tolerance: float = ...,
         with_parameters: Literal[False] = ...) -> BSplineCurve: ...
@overload
def join(curves: Sequence[BSplineCurve], tolerance: float = ..., *,
         with_parameters: Literal[True]) -> tuple[BSplineCurve, FloatArray]: ...
@overload
def join(curves: Sequence[BSplineCurve], tolerance: float = ...,
         with_parameters: bool = ...) -> BSplineCurve | tuple[BSplineCurve, FloatArray]: ...


def join(curves: Sequence[BSplineCurve], tolerance: float = 1e-9,
         with_parameters: bool = False) -> BSplineCurve | tuple[BSplineCurve, FloatArray]:
    """One clamped curve on [0, 1] made of ``curves`` that meet end to end (in the given order,
    each turned as needed) within ``tolerance``; at the highest degree, with a C0 knot at every
    joint; each piece is the joined curve on its sub-interval (the joint point is the midpoint of
    the two ends, so a joint is moved by at most ``tolerance / 2``). ``with_parameters=True``
    returns ``(curve, breaks)``: piece ``k`` (clamped, turned) is the curve on
    ``[breaks[k], breaks[k + 1]]``."""
    if len(curves) < 1:
        raise SplineError("curves: give at least one curve to join")
    for i, c in enumerate(curves):
        if not isinstance(c, BSplineCurve):
            raise SplineError(f"curves[{i}]: must be a BSplineCurve, got {type(c).__name__}")
    dim = max(c.dimension for c in curves)
    pieces = [c if c.dimension == dim else c.with_control_points(np.pad(c.control_points, ((0, 0), (0, 1))))
              for c in curves]
    pieces = _oriented([_clamped(c) for c in pieces], tolerance)
    p = max(c.degree for c in pieces)
    pieces = [elevate_degree(c, p - c.degree) if c.degree < p else c for c in pieces]
    lengths = np.array([np.linalg.norm(np.diff(c.control_points, axis=0), axis=1).sum() for c in pieces])
    lengths = np.where(lengths > 0, lengths, 1.0)
    breaks = np.concatenate([[0.0], np.cumsum(lengths) / lengths.sum()])
    breaks[-1] = 1.0
    points: list[FloatArray] = []
    weights: list[FloatArray] = []
    knots = [np.zeros(p + 1)]
    for k, c in enumerate(pieces):
        w = c.weights
        pts = c.control_points
        if k:
            joint = 0.5 * (points[-1][-1] + pts[0])
            points[-1] = np.vstack([points[-1][:-1], joint])
            w_prev = weights[-1][-1]
            w = c.weights * (w_prev / c.weights[0])
            pts, w = pts[1:], w[1:]
        points.append(pts)
        weights.append(w)
        a, b = breaks[k], breaks[k + 1]
        t = c.knots[p + 1:-(p + 1)]
        knots.append(a + t * (b - a))
        knots.append(np.full(p if k < len(pieces) - 1 else p + 1, b))
    all_weights = np.concatenate(weights)
    rational = bool(np.any(all_weights != all_weights[0]))
    joined = BSplineCurve(np.vstack(points), p, knots=np.concatenate(knots),
                          weights=all_weights if rational else None)
    return (joined, breaks) if with_parameters else joined


def _smooth_piece(curve: BSplineCurve, length: float) -> BSplineCurve:
    """The last span's polynomial continued past the end by ``length`` of arc (homogeneous de
    Casteljau subdivision at ``s > 1`` of the span's Bézier form; the part [1, s])."""
    from core.analysis.arclength import arc_length

    last = to_bezier(curve)[-1]
    low, high = last.domain
    hom = np.hstack([last.control_points * last.weights[:, None], last.weights[:, None]])

    def piece(s: float) -> BSplineCurve:
        pts = hom.copy()                       # right part of the subdivision at 1 of [0, s]
        left = [pts[0]]
        for _ in range(1, pts.shape[0]):       # left part [0, s] by de Casteljau at s
            pts = (1 - s) * pts[:-1] + s * pts[1:]
            left.append(pts[0])
        ext = np.array(left)
        right = ext.copy()
        tau = 1.0 / s
        out = [right[-1]]
        for _ in range(1, right.shape[0]):     # the part [1/s, 1] of the [0, s] curve = [1, s]
            right = (1 - tau) * right[:-1] + tau * right[1:]
            out.append(right[-1])
        seg = np.array(out[::-1])
        w = seg[:, -1]
        if np.any(w <= 0):
            raise SplineError("length: the end span cannot be continued that far (its weights would vanish)")
        p = last.degree
        return BSplineCurve(seg[:, :-1] / w[:, None], p, knots=[0.0] * (p + 1) + [1.0] * (p + 1),
                            weights=w if last.is_rational else None)

    span_length = arc_length(last)
    lo, hi = 1.0, 1.0 + 2.0 * length / max(span_length, 1e-300) + 1.0
    while arc_length(piece(hi)) < length:
        hi = 1.0 + 2.0 * (hi - 1.0)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if arc_length(piece(mid)) < length else (lo, mid)
    return piece(0.5 * (lo + hi))


#: control points at most for :func:`extend` (about 2 s at 10^5 on a loaded 2-core machine, linear)
MAX_EXTEND_POINTS = 200_000


def extend(curve: BSplineCurve, length: float, end: str = "end", kind: str = "smooth") -> BSplineCurve:
    """``curve`` lengthened by ``length`` (arc length of the added part) at ``end``; ``kind`` is
    "line" (along the end tangent), "arc" (tangent circular arc of the end's curvature, a line
    where it is zero) or "smooth" (the end span's polynomial continued). The result is the
    original and the extension joined (:func:`join`)."""
    from core.construct.compatible import check_curve

    end = check_end(end)
    if kind not in ("smooth", "line", "arc"):
        raise SplineError(f"kind: must be 'smooth', 'line' or 'arc', got {kind!r}")
    if not (isinstance(length, (int, float)) and np.isfinite(length) and length > 0):
        raise SplineError(f"length: must be a finite number > 0, got {length!r}")
    c = check_curve(curve, "curve")
    if c.control_points.shape[0] > MAX_EXTEND_POINTS:
        raise SplineError(f"curve: extend joins and re-checks the whole curve, so it takes curves of at most "
                          f"{MAX_EXTEND_POINTS} control points; this one has {c.control_points.shape[0]}")
    c = _clamped(c if end == "end" else reverse(c))
    d = c.derivatives([1.0], 2)[:, 0]
    tangent = d[1] / np.linalg.norm(d[1])
    if kind == "smooth":
        piece = _smooth_piece(c, float(length))
    else:
        piece = _tangent_piece(d, tangent, float(length), kind)
    joined = join([c, piece], tolerance=1e-9 * max(1.0, float(np.abs(c.control_points).max())))
    assert isinstance(joined, BSplineCurve)
    joined = _smoothed(joined, c.degree)
    return joined if end == "end" else reverse(joined)


def _tangent_piece(d: FloatArray, tangent: FloatArray, length: float, kind: str) -> BSplineCurve:
    from core.construct.conics import circular_arc

    point = d[0]
    d3 = np.pad(d, ((0, 0), (0, 3 - d.shape[1])))
    cross = np.cross(d3[1], d3[2])
    kappa = float(np.linalg.norm(cross) / np.linalg.norm(d3[1]) ** 3)
    if kind == "line" or kappa * length < 1e-12:
        return BSplineCurve([point, point + length * tangent], 1)
    radius = 1.0 / kappa
    t3 = d3[1] / np.linalg.norm(d3[1])
    b = cross / np.linalg.norm(cross)
    n = np.cross(b, t3)
    if length > 2 * np.pi * radius:
        raise SplineError(f"length: an arc extension follows the end's circle of curvature (radius {radius:.6g}), "
                          f"at most once around, {2 * np.pi * radius:.6g}; got {length:.6g}; extend with "
                          f"kind='line' or 'smooth', or by less")
    arc = circular_arc(radius, -np.pi / 2, -np.pi / 2 + length / radius)
    local = arc.control_points
    centre = d3[0] + radius * n
    pts = centre + local[:, :1] * t3 + local[:, 1:2] * n
    return BSplineCurve(pts[:, :d.shape[1]], 2, knots=arc.knots, weights=arc.weights)


def _smoothed(curve: BSplineCurve, degree: int) -> BSplineCurve:
    """The joint knot removed as often as that is exact (A5.8 within 1e-12 of the size)."""
    from .removal import remove_knot

    t = curve.knots
    values, counts = np.unique(t[(t > 0) & (t < 1)], return_counts=True)
    joint = [v for v, k in zip(values, counts) if k >= curve.degree]
    size = max(1.0, float(np.abs(curve.control_points).max()))
    for v in joint:
        for _ in range(curve.degree):
            try:
                curve, _ = remove_knot(curve, float(v), 1, tolerance=1e-12 * size)
            except SplineError:
                break
    return curve
