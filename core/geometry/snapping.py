"""Snapping: the target a dragged or new point snaps to, as ``Snap(point, kind, ...)`` values.

Kinds: ``end`` and ``mid`` of curves (the midpoint by arc length), ``control`` points, ``knot``
points (the curve at its distinct interior knots), ``points`` given by the caller, the ``origin``,
``nearest`` (the nearest point on a curve) and ``grid``. Discrete targets win over ``nearest``,
which wins over ``grid`` (as object snaps do in CAD tools); among discrete targets the closest
within ``tolerance`` wins. ``distance`` measures how close a target is to the query: world
distance by default, or the caller's (e.g. pixels on screen) for a screen tolerance.

The nearest point on a curve is point inversion (The NURBS Book §6.1, Eq. 6.3): dense samples
for a start, then Newton on ``f(t) = C'(t) . (C(t) - P) = 0``, clamped to the domain (wrapped on
a closed curve).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.analysis.arclength import length_to, parameter_at_length
from core.errors import SplineError

from .curve import BSplineCurve
from .points import pad3
from .sampling import breakpoint_parameters, span_samples

FloatArray = NDArray[np.float64]
KINDS = ("end", "mid", "control", "knot", "points", "origin", "nearest", "grid")
Distance = Callable[[FloatArray, FloatArray], FloatArray]


class SnapError(SplineError):
    """A snap setting breaks its rule (grid step, tolerance, kind)."""


@dataclass(frozen=True, eq=False)
class Snap:
    """A snap target: its 3-D ``point``, ``kind``, the curve index (``source``) and parameter
    when it lies on a curve, else None."""

    point: FloatArray
    kind: str
    source: int | None = None
    parameter: float | None = None


def grid_snap(point: ArrayLike, step: float, origin: ArrayLike = (0.0, 0.0, 0.0)) -> FloatArray:
    """``point`` rounded to the nearest node of the grid of spacing ``step`` through ``origin``."""
    if not (np.isfinite(step) and step > 0):
        raise SnapError(f"step: a grid step must be finite and > 0, got {step!r}")
    o = pad3(origin)
    return o + np.round((pad3(point) - o) / step) * step


def nearest_on_curve(curve: BSplineCurve, point: ArrayLike, per_span: int = 16) -> tuple[float, FloatArray, float]:
    """``(t, C(t), distance)`` of the curve point nearest to ``point`` (P&T §6.1)."""
    p = pad3(point)[: curve.dimension]
    t = span_samples(curve.direction, per_span)
    d = np.linalg.norm(curve.evaluate(t) - p, axis=1)
    u = float(t[int(np.argmin(d))])
    low, high = curve.domain
    closed = curve.mode == "closed"
    for _ in range(30):
        c0, c1, c2 = curve.derivatives([u], 2)[:, 0]
        f, df = float(c1 @ (c0 - p)), float(c2 @ (c0 - p) + c1 @ c1)
        if df <= 0 or f == 0:
            break
        step = u - f / df
        step = float(curve.parameters([step])[0]) if closed else min(max(step, low), high)
        if abs(step - u) <= 4 * np.finfo(float).eps * max(1.0, abs(u)):
            u = step
            break
        u = step
    c = curve.evaluate([u])[0]
    best = float(np.linalg.norm(c - p))
    i = int(np.argmin(d))
    if d[i] < best:                                   # Newton wandered off: keep the sample
        u, c, best = float(t[i]), curve.evaluate([t[i]])[0], float(d[i])
    return u, pad3(c), best


def curve_targets(curve: BSplineCurve, kinds: Iterable[str], source: int | None = None) -> list[Snap]:
    """The discrete snap targets of one curve: ends, midpoint (by arc length), control points,
    knot points, for the kinds asked."""
    kinds = set(kinds)
    out: list[Snap] = []
    low, high = curve.domain
    if "end" in kinds and curve.mode != "closed":
        out += [Snap(pad3(p), "end", source, t) for t, p in zip((low, high), curve.evaluate([low, high]))]
    if "mid" in kinds:
        total = float(length_to(curve, [high])[0])
        t = float(parameter_at_length(curve, [0.5 * total])[0]) if total > 0 else low
        out.append(Snap(pad3(curve.evaluate([t])[0]), "mid", source, t))
    if "control" in kinds:
        out += [Snap(pad3(p), "control", source) for p in curve.control_points]
    if "knot" in kinds:
        inner = breakpoint_parameters(curve.direction)
        inner = inner[(inner > low) & (inner < high)] if curve.mode != "closed" else inner[inner < high]
        out += [Snap(pad3(p), "knot", source, float(t)) for t, p in zip(inner, curve.evaluate(inner))]
    return out


def _euclidean(query: FloatArray, candidates: FloatArray) -> FloatArray:
    return np.linalg.norm(candidates - query, axis=-1)


def snap(query: ArrayLike, tolerance: float, kinds: Iterable[str] = KINDS, curves: Sequence[BSplineCurve] = (),
         points: ArrayLike | None = None, grid_step: float | None = None,
         distance: Distance | None = None) -> Snap | None:
    """The snap target for ``query`` (a world point), or None when nothing is within
    ``tolerance`` and the grid is off (``grid_step`` None or "grid" not in ``kinds``)."""
    kinds = set(kinds)
    unknown = kinds - set(KINDS)
    if unknown:
        raise SnapError(f"kinds: unknown snap kinds {sorted(unknown)}; known: {', '.join(KINDS)}")
    if not (np.isfinite(tolerance) and tolerance >= 0):
        raise SnapError(f"tolerance: must be finite and >= 0, got {tolerance!r}")
    q = pad3(query)
    measure = distance or _euclidean
    candidates: list[Snap] = []
    for index, curve in enumerate(curves):
        candidates += curve_targets(curve, kinds, index)
    if "points" in kinds and points is not None:
        candidates += [Snap(p, "points") for p in pad3(np.asarray(points, float)).reshape(-1, 3)]
    if "origin" in kinds:
        candidates.append(Snap(np.zeros(3), "origin"))
    if candidates:
        d = measure(q, np.array([c.point for c in candidates]))
        i = int(np.argmin(d))
        if d[i] <= tolerance:
            return candidates[i]
    if "nearest" in kinds and curves:
        found = [(nearest_on_curve(c, q), k) for k, c in enumerate(curves)]
        near = [Snap(pt, "nearest", k, t) for (t, pt, _), k in found]
        d = measure(q, np.array([s.point for s in near]))
        i = int(np.argmin(d))
        if d[i] <= tolerance:
            return near[i]
    if "grid" in kinds and grid_step is not None:
        return Snap(grid_snap(q, grid_step), "grid")
    return None
