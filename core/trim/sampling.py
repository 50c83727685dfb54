"""Trim loops as polygons in (u, v): each pcurve sampled adaptively to a chordal tolerance.

A span of a pcurve starts with ``2 (p + 1)`` samples; every interval whose midpoint lies
farther than the tolerance from its chord is halved, until none does (the chordal criterion of
adaptive curve sampling; Piegl & Tiller, ch. 10 bounds it for Bézier pieces). The result keeps
each pcurve's parameters, so a sample can be refined on the true curve (:mod:`.closest`).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve

FloatArray = NDArray[np.float64]
MAX_ROUNDS = 30
MAX_SAMPLES = 200_000


def curve_parameters(curve: BSplineCurve, tolerance: float) -> FloatArray:
    """Increasing parameters over the curve's domain whose polyline is within ``tolerance`` of it."""
    return sampled_curve(curve, tolerance, straight=False)[0]


def sampled_curve(curve: BSplineCurve, tolerance: float, straight: bool = True) -> tuple[FloatArray, FloatArray]:
    """:func:`curve_parameters` and the curve's points there (evaluated once: the midpoints of
    each round are the points the next one inserts). With ``straight``, a degree-1 curve is
    sampled at its breakpoints only: it is straight between them (rational or not), so in (u, v)
    that polyline is exact (its image on the surface is not straight: edges drawn in 3-D keep
    the ``2 (p + 1)`` samples a span)."""
    lo, hi = curve.domain
    knots = np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)])
    if knots.size < 2 or knots[0] != lo or knots[-1] != hi:        # the domain's ends are knots: kept as a guard
        knots = np.unique(np.concatenate([[lo, hi], knots]))
    if straight and curve.degree == 1:
        t, points = curve.knots, curve.wrapped_control_points
        if not curve.is_rational and t.size == points.shape[0] + 2 and np.all(np.diff(t[1:-1]) > 0) \
                and t[0] == t[1] == lo and t[-1] == t[-2] == hi:
            return t[1:-1].copy(), points.copy()           # clamped, simple knots: C(t_(i+1)) = P_i
        return knots, curve.evaluate(knots)
    counts = _start_counts(curve, knots, tolerance)
    # each span's even samples, its end left to the next span (increasing, no repeats: no sort)
    t = np.concatenate([np.linspace(a, b, n + 1)[:-1] for a, b, n in zip(knots[:-1], knots[1:], counts)] + [[hi]])
    mid = 0.5 * (t[:-1] + t[1:])
    both = curve.evaluate(np.concatenate([t, mid]))             # one pass for the samples and their midpoints
    points, at_mid = both[:t.size], both[t.size:]
    for _ in range(MAX_ROUNDS):
        chord_mid = 0.5 * (points[:-1] + points[1:])
        far = np.linalg.norm(at_mid - chord_mid, axis=1) > tolerance
        if not far.any() or t.size > MAX_SAMPLES:
            break
        where = np.flatnonzero(far) + 1
        t = np.insert(t, where, mid[far])
        points = np.insert(points, where, at_mid[far], axis=0)
        mid = 0.5 * (t[:-1] + t[1:])
        at_mid = curve.evaluate(mid)
    return t, points


def _start_counts(curve: BSplineCurve, knots: FloatArray, tolerance: float) -> list[int]:
    """Samples per span to start from: the Bézier bound ``p (p - 1) max |second difference| /
    (8 n^2)`` on the chordal error, met (for the span's control points; a rational span is then
    refined as any other), at least ``2 (p + 1)``."""
    p = curve.degree
    points = curve.wrapped_control_points
    spans = np.searchsorted(curve.knots, knots[:-1], side="right") - 1
    out = []
    for span in spans.tolist():
        local = points[max(span - p, 0): span + 1]
        second = np.diff(local, 2, axis=0) if local.shape[0] > 2 else np.zeros((1, points.shape[1]))
        bound = p * (p - 1) * float(np.max(np.linalg.norm(second, axis=1), initial=0.0)) / (8 * tolerance)
        out.append(int(min(max(np.ceil(np.sqrt(bound)), 2 * (p + 1)), 4096)))
    return out


def loop_samples(curves: Sequence[BSplineCurve], tolerance: float) -> tuple[FloatArray, NDArray[np.intp], FloatArray]:
    """The loop as a ring (m, 2) without its closing repeat, the pcurve index of each sample and
    its parameter on that pcurve."""
    rings, which, params = [], [], []
    for k, curve in enumerate(curves):
        t, points = sampled_curve(curve, tolerance)
        t = t[:-1]                                          # the next pcurve starts where this one ends
        rings.append(points[:-1, :2])
        which.append(np.full(t.size, k, np.intp))
        params.append(t)
    return np.vstack(rings), np.concatenate(which), np.concatenate(params)


def segment_ends(curves: Sequence[BSplineCurve], which: NDArray[np.intp], params: FloatArray) -> FloatArray:
    """The parameter, on the pcurve ``which[k]``, at which the ring's segment from sample ``k``
    to the next ends: the next sample's, or the pcurve's end where the next pcurve begins."""
    last = np.array([c.domain[1] for c in curves])
    return np.where(np.roll(which, -1) == which, np.roll(params, -1), last[which])


def signed_area(ring: FloatArray) -> float:
    """Shoelace area of a closed ring: > 0 counter-clockwise."""
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
