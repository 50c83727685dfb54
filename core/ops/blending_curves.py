"""Curve to curve continuity: blend (a bridge curve between two ends, Rhino's BlendCrv), match
(an end moved onto another curve, MatchCrv) and the G0 / G1 / G2 deviation between two ends.

G^k at a joint is C^k after a reparameterisation ``t = phi(s)``. A bridge of degree ``2k + 1``
(a Bézier curve) has exactly the ``k + 1`` control points at each end that the bridge's first
``k`` derivatives fix (The NURBS Book eq. 1.10's derivatives of a Bézier curve at its ends), so
the conditions are met exactly: tangent direction, curvature (and its vector) and, for G3, the
third derivative. G1 takes the linear reparameterisation (legs a third of the gap times the
bulge); G2 and G3 choose the free values of ``phi`` (its second and third derivatives and the
legs) so that the bridge is fair, as Rhino's BlendCrv does (:mod:`.blend_fair`): the plain
choice folded G3 bridges into a Z with two cusps.
"""
from __future__ import annotations

from dataclasses import dataclass
from math import comb, factorial

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve

from .blend_fair import fair_points
from .errors import SelfBlendError, ZeroLengthCurveError
from .insertion import refine_knots
from .joining import _clamped, check_end
from .pieces import reverse

FloatArray = NDArray[np.float64]
LEVELS = {"G0": 0, "G1": 1, "G2": 2, "G3": 3}


def _level(continuity: object) -> int:
    if isinstance(continuity, str) and continuity.upper() in LEVELS:
        return LEVELS[continuity.upper()]
    if isinstance(continuity, int) and not isinstance(continuity, bool) and 0 <= continuity <= 3:
        return continuity
    raise SplineError(f"continuity: must be 'G0', 'G1', 'G2' or 'G3' (or 0..3), got {continuity!r}")


def end_derivatives(curve: BSplineCurve, end: str, order: int, leaving: bool) -> FloatArray:
    """Point and derivatives (order+1, d) at ``end``, for the curve traversed towards the end
    (``leaving=False``: arriving at the joint) or away from it (``leaving=True``)."""
    c = curve if end == "end" else reverse(curve)
    if leaving:
        c = reverse(c)
        return c.derivatives([c.domain[0]], order)[:, 0]
    return c.derivatives([c.domain[1]], order)[:, 0]


def _bezier_end_points(derivs: FloatArray, n: int, at_start: bool) -> list[FloatArray]:
    """The first (or last) ``k + 1`` Bézier points of degree ``n`` with the given derivatives:
    ``B^(j)(0) = n!/(n-j)! sum_i (-1)^(j-i) C(j, i) P_i`` solved for ``P_j`` in turn (at the end
    with the sign of odd derivatives flipped, the points counted from the last)."""
    points: list[FloatArray] = [derivs[0]]
    for j in range(1, derivs.shape[0]):
        value = derivs[j] * (1 if at_start else (-1) ** j) * factorial(n - j) / factorial(n)
        value = value - sum((-1) ** (j - i) * comb(j, i) * points[i] for i in range(j))
        points.append(value)
    return points


def blend(curve_a: BSplineCurve, end_a: str, curve_b: BSplineCurve, end_b: str, continuity: object = "G2",
          bulge: float = 1.0) -> BSplineCurve:
    """A Bézier bridge from ``end_a`` of ``curve_a`` to ``end_b`` of ``curve_b`` with G0..G3 at
    both ends (see the module docstring). G1: each leg is ``bulge`` times a third of the
    distance between the ends; G2, G3: the fair bridge (:func:`.blend_fair.fair_points`), its
    legs scaled by ``bulge``. The bridge runs from curve_a's end (continuing curve_a) to
    curve_b's end (then into curve_b)."""
    k = _level(continuity)
    end_a, end_b = check_end(end_a, "end_a"), check_end(end_b, "end_b")
    if curve_a is curve_b and end_a == end_b:
        raise SelfBlendError(f"curve_b: blending the {end_a} of a curve with itself; pick another end or curve")
    if not (np.isfinite(bulge) and bulge > 0):
        raise SplineError(f"bulge: must be a finite number > 0, got {bulge!r}")
    if curve_a.dimension != curve_b.dimension:
        raise SplineError(f"curve_b: both curves must have the same dimension "
                          f"({curve_a.dimension} vs {curve_b.dimension})")
    da = end_derivatives(curve_a, end_a, k, leaving=False)
    db = end_derivatives(curve_b, end_b, k, leaving=True)
    gap = float(np.linalg.norm(db[0] - da[0]))
    if not gap > 1e-12 * max(1.0, float(np.abs(da[0]).max())):
        raise ZeroLengthCurveError("curve_b: the two ends already meet; a bridge between them would have zero length "
                                   "(use match or join)")
    n = 2 * k + 1
    if k == 0:
        return BSplineCurve(np.array([da[0], db[0]]), 1)
    for name, d in (("curve_a", da), ("curve_b", db)):
        if not np.linalg.norm(d[1]) > 0:
            raise ZeroLengthCurveError(f"{name}: the tangent vanishes at the chosen end")
    if k >= 2:
        return BSplineCurve(fair_points(da, db, k, float(bulge)), n)
    leg = bulge * gap / 3.0
    alpha_a = n * leg / float(np.linalg.norm(da[1]))
    alpha_b = n * leg / float(np.linalg.norm(db[1]))
    scale_a = da * alpha_a ** np.arange(k + 1)[:, None]
    scale_b = db * alpha_b ** np.arange(k + 1)[:, None]
    start = _bezier_end_points(scale_a, n, True)
    finish = _bezier_end_points(scale_b, n, False)
    return BSplineCurve(np.array(start + finish[::-1]), n)


def match(curve: BSplineCurve, end: str, target: BSplineCurve, continuity: object = "G2",
          target_end: str | None = None) -> BSplineCurve:
    """``curve`` with only its ``end`` changed so that it meets ``target_end`` of ``target`` (the
    nearer end by default) with G0..G3 there, continuing into the target; the curve keeps its
    end speed. The last ``k + 1`` control points are solved from the end derivatives (linear in
    them, with the basis derivatives at the end); knots are inserted first where the curve has
    too few points for the other end to stay put. Non-rational curves."""
    from .degree import elevate_degree

    k = _level(continuity)
    end = check_end(end)
    if curve is target:
        raise SelfBlendError("target: matching a curve to itself; pick another curve")
    if curve.is_rational:
        raise SplineError("curve: match changes control points of a non-rational curve; this one is rational")
    c = _clamped(curve if end == "end" else reverse(curve))
    if target_end is None:
        here = c.evaluate([1.0])[0]
        gaps = [float(np.linalg.norm(target.evaluate([target.domain[i]])[0] - here)) for i in (0, 1)]
        target_end = ENDS_BY_INDEX[int(np.argmin(gaps))]
    target_end = check_end(target_end, "target_end")
    if c.degree < max(k, 1):
        c = elevate_degree(c, max(k, 1) - c.degree)
    while c.control_points.shape[0] < 2 * (k + 1):
        t = np.unique(c.knots)
        c = refine_knots(c, 0.5 * (t[:-1] + t[1:]))
    dt = end_derivatives(target, target_end, k, leaving=True)
    own = c.derivatives([1.0], max(k, 1))[:, 0]
    speed_t = float(np.linalg.norm(dt[1])) if k else 1.0
    alpha = float(np.linalg.norm(own[1])) / speed_t if k and speed_t > 0 else 1.0
    wanted = dt * alpha ** np.arange(k + 1)[:, None]
    n, p = c.control_points.shape[0], c.degree
    rows = np.vstack([basis_functions(c.knots, p, [1.0], derivative=j).toarray() for j in range(k + 1)])
    free = np.arange(n - k - 1, n)
    fixed = rows[:, : n - k - 1] @ c.control_points[: n - k - 1]
    solved = np.linalg.solve(rows[:, free], wanted - fixed)
    points = c.control_points.copy()
    points[free] = solved
    result = c.with_control_points(points)
    return result if end == "end" else reverse(result)


ENDS_BY_INDEX = ("start", "end")


@dataclass(frozen=True)
class Continuity:
    """Deviations at a joint: ``g0`` the distance between the ends, ``g1`` the angle (radians)
    between the tangents, ``g2`` the distance between the curvature vectors (1 / length)."""

    g0: float
    g1: float
    g2: float

    def level(self, distance: float = 1e-9, angle: float = 1e-9, curvature: float = 1e-9) -> str:
        """The highest of "G0", "G1", "G2" met within the tolerances ("none" if not even G0)."""
        if self.g0 > distance:
            return "none"
        if self.g1 > angle:
            return "G0"
        return "G1" if self.g2 > curvature else "G2"


def _curvature_vector(d: FloatArray) -> FloatArray:
    d1, d2 = d[1], d[2]
    s2 = d1 @ d1
    return (d2 - (d2 @ d1) / s2 * d1) / s2


def continuity(curve_a: BSplineCurve, end_a: str, curve_b: BSplineCurve, end_b: str) -> Continuity:
    """G0 / G1 / G2 deviations between ``end_a`` of ``curve_a`` and ``end_b`` of ``curve_b``,
    the joint taken as curve_a arriving there and curve_b leaving it."""
    end_a, end_b = check_end(end_a, "end_a"), check_end(end_b, "end_b")
    da = end_derivatives(curve_a, end_a, 2, leaving=False)
    db = end_derivatives(curve_b, end_b, 2, leaving=True)
    g0 = float(np.linalg.norm(da[0] - db[0]))
    ta, tb = da[1] / np.linalg.norm(da[1]), db[1] / np.linalg.norm(db[1])
    g1 = float(np.arctan2(np.linalg.norm(_cross(ta, tb)), ta @ tb))
    g2 = float(np.linalg.norm(_curvature_vector(da) - _curvature_vector(db)))
    return Continuity(g0, g1, g2)


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    if a.size == 2:
        return np.array([a[0] * b[1] - a[1] * b[0]])
    return np.cross(a, b)
