"""Surfaces from curve networks as Boolean sums (The NURBS Book section 10.5):

* the bilinearly blended Coons patch ``S = R_c + R_d - T`` from four boundary curves -- the
  ruled surfaces between opposite boundaries less the bilinear patch of the corners -- so
  ``S(u, 0) = c0(u)``, ``S(u, 1) = c1(u)``, ``S(0, v) = d0(v)``, ``S(1, v) = d1(v)``;
* the Gordon surface ``S = L_u + L_v - T`` from a network of u curves and v curves -- the two
  skins (lofts) less the tensor-product interpolant of the intersection points; every network
  curve lies on it when the u curves meet the v curves at common parameters (eq. 10.31).

The three surfaces are made compatible (degree elevation, knot merging; exact) and their control
nets summed -- homogeneous nets ``(w P, w)`` when a curve is rational, after each curve's weights
are scaled by one factor so the curves' homogeneous points agree where they meet (the rule and
its refusal: :mod:`.network_weights`). Rational boundaries, such as four circular arcs, are then
reproduced exactly.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.ops.degree import elevate_degree
from core.ops.errors import CurveNetworkError
from core.ops.insertion import refine_knots
from core.ops.intersection import intersect_curves

from .compatible import KNOT_MERGE, as_3d, check_curve, make_compatible
from .network_weights import coons_factors, from_homogeneous, gordon_factors, homogeneous, scaled, weight_at
from .surface_fitting import interpolate_along, loft

FloatArray = NDArray[np.float64]


def _checked(curves: Sequence[BSplineCurve], name: str) -> bool:
    """Check every curve; whether any is rational."""
    return any(check_curve(c, f"{name}[{i}]").is_rational for i, c in enumerate(curves))


def _merge_axis(surfaces: list[BSplineSurface], axis: int) -> list[BSplineSurface]:
    p = max(s.degree[axis] for s in surfaces)
    surfaces = [elevate_degree(s, p - s.degree[axis], axis) if s.degree[axis] < p else s for s in surfaces]
    wanted: dict[float, int] = {}
    for s in surfaces:
        t = s.knots[axis]
        for value, count in zip(*np.unique(t[(t > 0) & (t < 1)], return_counts=True)):
            key = next((k for k in wanted if abs(k - value) <= KNOT_MERGE), float(value))
            wanted[key] = max(wanted.get(key, 0), int(count))
    out = []
    for s in surfaces:
        t = s.knots[axis]
        missing = [v for v, k in wanted.items() for _ in range(k - int(np.count_nonzero(np.abs(t - v) <= KNOT_MERGE)))]
        out.append(refine_knots(s, missing, axis) if missing else s)
    return out


def boolean_sum(plus_a: BSplineSurface, plus_b: BSplineSurface, minus: BSplineSurface) -> BSplineSurface:
    """``plus_a + plus_b - minus`` of three clamped surfaces on [0, 1]^2 (their homogeneous
    nets when one is rational: weights that are all equal count too)."""
    surfaces = _merge_axis(_merge_axis([plus_a, plus_b, minus], 0), 1)
    a, b, c = surfaces
    for s in (b, c):
        for axis in (0, 1):
            if not np.allclose(s.knots[axis], a.knots[axis], rtol=0, atol=10 * KNOT_MERGE):
                raise CurveNetworkError("curves: the surfaces of the Boolean sum could not be given common knots")
    if all(np.all(s.weights == 1.0) for s in surfaces):
        return BSplineSurface(a.control_net + b.control_net - c.control_net, a.degree, knots=a.knots)
    return from_homogeneous(homogeneous(a) + homogeneous(b) - homogeneous(c), a)


def transposed(surface: BSplineSurface) -> BSplineSurface:
    """The same surface with u and v exchanged."""
    return BSplineSurface(surface.control_net.transpose(1, 0, 2), surface.degree[::-1],
                          knots=surface.knots[::-1], mode=surface.mode[::-1],
                          weights=surface.weights.T if surface.is_rational else None)


def _corner_check(pairs: list[tuple[str, FloatArray, str, FloatArray]], scale: float, tolerance: float) -> None:
    for name_a, a, name_b, b in pairs:
        gap = float(np.linalg.norm(a - b))
        if gap > tolerance * scale:
            raise CurveNetworkError(f"{name_a} and {name_b}: the curves must meet at a corner, but are {gap:.3g} apart")


def coons(c0: BSplineCurve, c1: BSplineCurve, d0: BSplineCurve, d1: BSplineCurve,
          tolerance: float = 1e-9) -> BSplineSurface:
    """The bilinearly blended Coons patch (section 10.5, eq. 10.29) with ``S(u, 0) = c0(u)``,
    ``S(u, 1) = c1(u)``, ``S(0, v) = d0(v)``, ``S(1, v) = d1(v)`` (each curve on [0, 1] after
    clamping and mapping its domain). c0 and c1 run in the same direction, as do d0 and d1; the
    corners must agree within ``tolerance`` (relative to the curves' size). Rational curves are
    blended in homogeneous space, exactly, when their corner weights agree up to one factor per
    curve (:func:`.network_weights.coons_factors`; otherwise :class:`CurveNetworkError`)."""
    names = ["c0", "c1", "d0", "d1"]
    rational = _checked([c0, c1, d0, d1], "curves")
    a0, a1 = (as_3d(c) for c in make_compatible([c0, c1], "c0/c1"))
    b0, b1 = (as_3d(c) for c in make_compatible([d0, d1], "d0/d1"))
    if rational:
        a0, a1, b0, b1 = (scaled(c, f) for c, f in zip((a0, a1, b0, b1), coons_factors(a0, a1, b0, b1)))
    ends = {n: c.control_points[[0, -1]] for n, c in zip(names, (a0, a1, b0, b1))}
    scale = max(1.0, max(float(np.abs(c.control_points).max()) for c in (a0, a1, b0, b1)))
    _corner_check([("c0", ends["c0"][0], "d0", ends["d0"][0]), ("c0", ends["c0"][1], "d1", ends["d1"][0]),
                   ("c1", ends["c1"][0], "d0", ends["d0"][1]), ("c1", ends["c1"][1], "d1", ends["d1"][1])],
                  scale, tolerance)
    ruled_c = BSplineSurface(np.stack([a0.control_points, a1.control_points], axis=1), (a0.degree, 1),
                             knots=(a0.knots, None), weights=np.stack([a0.weights, a1.weights], axis=1))
    ruled_d = BSplineSurface(np.stack([b0.control_points, b1.control_points], axis=0), (1, b0.degree),
                             knots=(None, b0.knots), weights=np.stack([b0.weights, b1.weights], axis=0))
    corners = np.array([[ends["c0"][0], ends["c1"][0]], [ends["c0"][1], ends["c1"][1]]])
    corner_weights = np.array([[a0.weights[0], a1.weights[0]], [a0.weights[-1], a1.weights[-1]]])
    bilinear = BSplineSurface(corners, (1, 1), weights=corner_weights)
    return boolean_sum(ruled_c, ruled_d, bilinear)


def _meeting_parameter(along: BSplineCurve, crossing: BSplineCurve, name: str, tolerance: float) -> tuple[float, float]:
    hits = intersect_curves(along, crossing, tolerance)
    if len(hits) != 1:
        raise CurveNetworkError(f"{name}: must meet the crossing curve exactly once, found {len(hits)} "
                                f"intersections")
    return hits[0][0], hits[0][1]


def _skin(curves: list[BSplineCurve], degree: int, at: FloatArray) -> BSplineSurface:
    """The loft (section 10.3) of compatible curves through their homogeneous points ``(w P, w)``
    at ``at``, using every curve's weights even when they are all equal (a curve scaled to fit a
    crossing is interpolated as scaled; :func:`loft` would drop an equal weight)."""
    net = np.stack([np.concatenate([c.control_points * c.weights[:, None], c.weights[:, None]], axis=1)
                    for c in curves], axis=1)
    net, knots_v = interpolate_along(net, 1, degree, at)
    first = curves[0]
    return from_homogeneous(net, BSplineSurface(net[..., :3], (first.degree, degree), knots=(first.knots, knots_v)))


def gordon(u_curves: Sequence[BSplineCurve], v_curves: Sequence[BSplineCurve],
           tolerance: float = 1e-9) -> BSplineSurface:
    """The Gordon surface through a curve network (section 10.5): ``u_curves`` (at least 2, in
    order of increasing v) each meet every one of ``v_curves`` (at least 2, in order of
    increasing u) once. The u curves must meet v curve ``i`` at one common parameter ``u_i``
    and the v curves meet u curve ``j`` at a common ``v_j`` (within ``tolerance``); then
    ``S(u, v_j)`` is u curve ``j`` and ``S(u_i, v)`` is v curve ``i``. Otherwise it raises
    :class:`CurveNetworkError` (reparametrize the curves so their crossings line up). Rational
    curves are summed in homogeneous space when their weights agree at the crossings up to one
    factor per curve (:func:`.network_weights.gordon_factors`; otherwise refused)."""
    if len(u_curves) < 2 or len(v_curves) < 2:
        raise CurveNetworkError(f"curves: a Gordon surface needs at least 2 u and 2 v curves, got "
                                f"{len(u_curves)} and {len(v_curves)}")
    rational = _checked(u_curves, "u_curves") | _checked(v_curves, "v_curves")
    us = [as_3d(c) for c in make_compatible(list(u_curves), "u_curves")]
    vs = [as_3d(c) for c in make_compatible(list(v_curves), "v_curves")]
    ui = np.empty(len(vs))
    vj = np.empty(len(us))
    for i, c in enumerate(vs):
        ui[i], _ = _meeting_parameter(us[0], c, f"v_curves[{i}]", tolerance)
    for j, c in enumerate(us):
        vj[j], _ = _meeting_parameter(vs[0], c, f"u_curves[{j}]", tolerance)
    for name, values in (("v_curves", ui), ("u_curves", vj)):
        if np.any(np.diff(values) <= 0):
            raise CurveNetworkError(f"{name}: must be given in the order in which they cross the other curves")
        if abs(values[0]) > 1e-9 or abs(values[-1] - 1) > 1e-9:
            raise CurveNetworkError(f"{name}: the first and last must be the boundaries of the network (meet the "
                                    f"other curves at their ends), got parameters {values[0]:.6g} and {values[-1]:.6g}")
        values[0], values[-1] = 0.0, 1.0
    if rational:
        lam, mu = gordon_factors(us, vs, ui, vj)
        us, vs = [scaled(c, f) for c, f in zip(us, lam)], [scaled(c, f) for c, f in zip(vs, mu)]
    grid = np.stack([np.stack([c.evaluate([u])[0] for u in ui]) for c in us], axis=1)     # Q[i, j] = u_curve_j(u_i)
    other = np.stack([np.stack([c.evaluate([v])[0] for v in vj]) for c in vs], axis=0)    # v_curve_i(v_j)
    scale = max(1.0, float(np.abs(grid).max()))
    gap = float(np.linalg.norm(grid - other, axis=2).max())
    if gap > tolerance * scale:
        raise CurveNetworkError(f"curves: the u and v curves do not cross at common parameters (off by {gap:.3g}); "
                                f"reparametrize them so every u curve meets v curve i at the same u")
    p_u, p_v = min(3, len(vs) - 1), min(3, len(us) - 1)
    skin = _skin if rational else (lambda curves, degree, at: loft(curves, degree, parameterization=at))
    skin_u = skin(us, p_v, vj)
    skin_v = transposed(skin(vs, p_u, ui))
    if rational:                               # the crossings' homogeneous points (w Q, w), w of the u curves
        w = np.stack([[weight_at(c, float(u)) for u in ui] for c in us], axis=1)
        grid = np.concatenate([grid * w[..., None], w[..., None]], axis=2)
    net, knots_u = interpolate_along(grid, 0, p_u, ui)
    net, knots_v = interpolate_along(net, 1, p_v, vj)
    if rational:
        tensor = from_homogeneous(net, BSplineSurface(net[..., :3], (p_u, p_v), knots=(knots_u, knots_v)))
    else:
        tensor = BSplineSurface(net, (p_u, p_v), knots=(knots_u, knots_v))
    return boolean_sum(skin_u, skin_v, tensor)

