"""Making curves compatible for the surface constructions (The NURBS Book section 10.3): the
same degree, the same knot vector and the same mode, with the shapes unchanged (exact).

Every curve is first brought to a clamped form on [0, 1] (an open end is clamped by inserting
its end knot up to multiplicity ``p``, A5.1, and dropping the points outside; the knots are then
mapped affinely), raised to the highest degree (A5.9), and refined with every interior knot the
others have and it lacks (A5.4): the union of the knot vectors, each value at its highest
multiplicity. Knots within ``KNOT_MERGE`` of one another are taken as the same knot.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve
from core.ops.degree import elevate_degree
from core.ops.errors import IncompatibleCurvesError, ZeroLengthCurveError
from core.ops.insertion import refine_knots
from core.ops.maps import apply_map, unwrap_map
from core.ops.pieces import reparametrize

FloatArray = NDArray[np.float64]
KNOT_MERGE = 1e-12


def as_3d(curve: BSplineCurve) -> BSplineCurve:
    """The curve in 3-D (a 2-D curve in the plane z = 0)."""
    if curve.dimension == 3:
        return curve
    return curve.with_control_points(np.pad(curve.control_points, ((0, 0), (0, 1))))


def check_curve(curve: object, name: str) -> BSplineCurve:
    """``curve`` if it is a curve of non-zero extent, else a clear error naming it."""
    if not isinstance(curve, BSplineCurve):
        raise IncompatibleCurvesError(f"{name}: must be a BSplineCurve, got {type(curve).__name__}")
    points = curve.evaluate(np.linspace(*curve.domain, 4 * curve.stored_count + 1))
    size = float(np.ptp(points, axis=0).max())
    if not size > 1e-12 * max(1.0, float(np.abs(points).max())):
        raise ZeroLengthCurveError(f"{name}: the curve has zero length (all of it is the point "
                                   f"{points[0].tolist()}); it cannot bound or shape a surface")
    return curve


def clamped_form(curve: BSplineCurve) -> BSplineCurve:
    """The same shape as a clamped curve on [0, 1] (a closed curve is opened at its seam)."""
    if curve.mode == "closed":
        curve = apply_map(curve, 0, unwrap_map(curve.direction))
    p = curve.degree
    low, high = curve.domain
    t = curve.knots
    missing = ([low] * max(0, p - int(np.count_nonzero(t == low)))
               + [high] * max(0, p - int(np.count_nonzero(t == high))))
    if missing or curve.mode == "open":
        if missing:
            curve = refine_knots(curve, missing)
        t = curve.knots
        start = int(np.flatnonzero(t == low)[-1]) - p             # the point at the start: P_start
        stop = int(np.flatnonzero(t == high)[0])                  # ... at the end: P_{stop-1}
        knots = np.concatenate([[low], t[start + 1:stop + p], [high]])
        points = curve.control_points[start:stop]
        weights = curve.weights[start:stop] if curve.is_rational else None
        curve = BSplineCurve(points, p, knots=knots, weights=weights, mode="clamped")
    if curve.domain != (0.0, 1.0):
        curve = reparametrize(curve, (0.0, 1.0))
    return curve


def _interior(knots: FloatArray) -> tuple[list[float], list[int]]:
    inner = knots[(knots > 0.0) & (knots < 1.0)]
    values, counts = np.unique(inner, return_counts=True)
    return values.tolist(), counts.tolist()


def merged_knots(curves: Sequence[BSplineCurve]) -> tuple[list[float], list[int]]:
    """Interior knot values of all ``curves`` (clamped on [0, 1]) and their highest multiplicity,
    values closer than ``KNOT_MERGE`` taken as one."""
    values: list[float] = []
    counts: list[int] = []
    for curve in curves:
        for value, count in zip(*_interior(curve.knots)):
            near = [i for i, v in enumerate(values) if abs(v - value) <= KNOT_MERGE]
            if near:
                counts[near[0]] = max(counts[near[0]], count)
            else:
                values.append(value)
                counts.append(count)
    return values, counts


def _snap(curve: BSplineCurve, values: list[float]) -> BSplineCurve:
    """``curve`` with knots within ``KNOT_MERGE`` of a merged value moved onto it (a change of the
    shape below 1e-12 of the parameter range, the merge's tolerance)."""
    t = curve.knots.copy()
    for value in values:
        t[np.abs(t - value) <= KNOT_MERGE] = value
    return curve if np.array_equal(t, curve.knots) else curve.with_knots(t)


def make_compatible(curves: Sequence[BSplineCurve], name: str = "curves") -> list[BSplineCurve]:
    """The curves with one degree (the highest), one clamped knot vector on [0, 1] and the same
    shapes (exact: A5.9, A5.4). Closed curves that already share degree and knots are kept
    closed; a closed curve among open ones, or closed ones that differ, cannot be made
    compatible here and raise :class:`IncompatibleCurvesError`."""
    curves = [check_curve(c, f"{name}[{i}]") for i, c in enumerate(curves)]
    closed = [c.mode == "closed" for c in curves]
    first = curves[0]
    if all(closed):
        for i, c in enumerate(curves[1:], start=1):
            if c.degree != first.degree or not np.array_equal(c.knots, first.knots) or \
                    c.control_points.shape[0] != first.control_points.shape[0]:
                raise IncompatibleCurvesError(
                    f"{name}[{i}]: closed sections must share degree, point count and knots with {name}[0] "
                    f"(degree {c.degree} vs {first.degree}, {c.control_points.shape[0]} vs "
                    f"{first.control_points.shape[0]} points); give them the same structure")
        return curves
    if any(closed):
        i = closed.index(True) if not closed[0] else closed.index(False)
        raise IncompatibleCurvesError(
            f"{name}[{i}]: a closed curve cannot be made compatible with an open one; "
            f"{name}[0] is {first.mode!r}, {name}[{i}] is {curves[i].mode!r}")
    same = all(c.degree == first.degree and c.mode == first.mode and np.array_equal(c.knots, first.knots)
               for c in curves[1:])
    if same:
        return list(curves)
    clamped = [clamped_form(c) for c in curves]
    p = max(c.degree for c in clamped)
    raised = [elevate_degree(c, p - c.degree) if c.degree < p else c for c in clamped]
    values, counts = merged_knots(raised)
    raised = [_snap(c, values) for c in raised]
    out = []
    for c in raised:
        have = dict(zip(*_interior(c.knots)))
        missing = [v for v, k in zip(values, counts) for _ in range(k - have.get(v, 0))]
        out.append(refine_knots(c, missing) if missing else c)
    return out
