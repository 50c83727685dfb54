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
    lo, hi = curve.domain
    knots = np.unique(curve.knots[(curve.knots >= lo) & (curve.knots <= hi)])
    knots = np.unique(np.concatenate([[lo, hi], knots]))
    counts = _start_counts(curve, knots, tolerance)
    t = np.unique(np.concatenate([np.linspace(a, b, n + 1) for a, b, n in zip(knots[:-1], knots[1:], counts)]))
    points = curve.evaluate(t)
    for _ in range(MAX_ROUNDS):
        mid = 0.5 * (t[:-1] + t[1:])
        at_mid = curve.evaluate(mid)
        chord_mid = 0.5 * (points[:-1] + points[1:])
        far = np.linalg.norm(at_mid - chord_mid, axis=1) > tolerance
        if not far.any() or t.size > MAX_SAMPLES:
            break
        t = np.insert(t, np.flatnonzero(far) + 1, mid[far])
        points = np.insert(points, np.flatnonzero(far) + 1, at_mid[far], axis=0)
    return t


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
        t = curve_parameters(curve, tolerance)[:-1]          # the next pcurve starts where this one ends
        rings.append(curve.evaluate(t)[:, :2])
        which.append(np.full(t.size, k, np.intp))
        params.append(t)
    return np.vstack(rings), np.concatenate(which), np.concatenate(params)


def signed_area(ring: FloatArray) -> float:
    """Shoelace area of a closed ring: > 0 counter-clockwise."""
    x, y = ring[:, 0], ring[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))
