"""Surfaces from curve networks as Boolean sums (The NURBS Book section 10.5):

* the bilinearly blended Coons patch ``S = R_c + R_d - T`` from four boundary curves -- the
  ruled surfaces between opposite boundaries less the bilinear patch of the corners -- so
  ``S(u, 0) = c0(u)``, ``S(u, 1) = c1(u)``, ``S(0, v) = d0(v)``, ``S(1, v) = d1(v)``;
* the Gordon surface ``S = L_u + L_v - T`` from a network of u curves and v curves -- the two
  skins (lofts) less the tensor-product interpolant of the intersection points; every network
  curve lies on it when the u curves meet the v curves at common parameters (eq. 10.31).

The three surfaces are made compatible (degree elevation, knot merging; exact) and their control
nets summed. Boundary curves are non-rational: a Boolean sum of rational surfaces with different
weights is not a NURBS of the same kind, so rational curves are refused.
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
from .surface_fitting import interpolate_along, loft

FloatArray = NDArray[np.float64]


def _nonrational(curves: Sequence[BSplineCurve], name: str) -> None:
    for i, c in enumerate(curves):
        check_curve(c, f"{name}[{i}]")
        if c.is_rational:
            raise CurveNetworkError(f"{name}[{i}]: a rational curve cannot bound a Boolean-sum surface exactly; "
                                    f"approximate it by a non-rational curve first")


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
    """``plus_a + plus_b - minus`` of three non-rational clamped surfaces on [0, 1]^2."""
    surfaces = _merge_axis(_merge_axis([plus_a, plus_b, minus], 0), 1)
    a, b, c = surfaces
    for s in (b, c):
        for axis in (0, 1):
            if not np.allclose(s.knots[axis], a.knots[axis], rtol=0, atol=10 * KNOT_MERGE):
                raise CurveNetworkError("curves: the surfaces of the Boolean sum could not be given common knots")
    return BSplineSurface(a.control_net + b.control_net - c.control_net, a.degree, knots=a.knots)


def transposed(surface: BSplineSurface) -> BSplineSurface:
    """The same surface with u and v exchanged."""
    return BSplineSurface(surface.control_net.transpose(1, 0, 2), surface.degree[::-1],
                          knots=surface.knots[::-1], mode=surface.mode[::-1])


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
    corners must agree within ``tolerance`` (relative to the curves' size)."""
    names = ["c0", "c1", "d0", "d1"]
    _nonrational([c0, c1, d0, d1], "curves")
    a0, a1 = (as_3d(c) for c in make_compatible([c0, c1], "c0/c1"))
    b0, b1 = (as_3d(c) for c in make_compatible([d0, d1], "d0/d1"))
    ends = {n: c.control_points[[0, -1]] for n, c in zip(names, (a0, a1, b0, b1))}
    scale = max(1.0, max(float(np.abs(c.control_points).max()) for c in (a0, a1, b0, b1)))
    _corner_check([("c0", ends["c0"][0], "d0", ends["d0"][0]), ("c0", ends["c0"][1], "d1", ends["d1"][0]),
                   ("c1", ends["c1"][0], "d0", ends["d0"][1]), ("c1", ends["c1"][1], "d1", ends["d1"][1])],
                  scale, tolerance)
    ruled_c = BSplineSurface(np.stack([a0.control_points, a1.control_points], axis=1), (a0.degree, 1),
                             knots=(a0.knots, None))
    ruled_d = BSplineSurface(np.stack([b0.control_points, b1.control_points], axis=0), (1, b0.degree),
                             knots=(None, b0.knots))
    corners = np.array([[ends["c0"][0], ends["c1"][0]], [ends["c0"][1], ends["c1"][1]]])
    bilinear = BSplineSurface(corners, (1, 1))
    return boolean_sum(ruled_c, ruled_d, bilinear)


def _meeting_parameter(along: BSplineCurve, crossing: BSplineCurve, name: str, tolerance: float) -> tuple[float, float]:
    hits = intersect_curves(along, crossing, tolerance)
    if len(hits) != 1:
        raise CurveNetworkError(f"{name}: must meet the crossing curve exactly once, found {len(hits)} "
                                f"intersections")
    return hits[0][0], hits[0][1]


def gordon(u_curves: Sequence[BSplineCurve], v_curves: Sequence[BSplineCurve],
           tolerance: float = 1e-9) -> BSplineSurface:
    """The Gordon surface through a curve network (section 10.5): ``u_curves`` (at least 2, in
    order of increasing v) each meet every one of ``v_curves`` (at least 2, in order of
    increasing u) once. The u curves must meet v curve ``i`` at one common parameter ``u_i``
    and the v curves meet u curve ``j`` at a common ``v_j`` (within ``tolerance``); then
    ``S(u, v_j)`` is u curve ``j`` and ``S(u_i, v)`` is v curve ``i``. Otherwise it raises
    :class:`CurveNetworkError` (reparametrize the curves so their crossings line up)."""
    if len(u_curves) < 2 or len(v_curves) < 2:
        raise CurveNetworkError(f"curves: a Gordon surface needs at least 2 u and 2 v curves, got "
                                f"{len(u_curves)} and {len(v_curves)}")
    _nonrational(u_curves, "u_curves")
    _nonrational(v_curves, "v_curves")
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
    grid = np.stack([np.stack([c.evaluate([u])[0] for u in ui]) for c in us], axis=1)     # Q[i, j] = u_curve_j(u_i)
    other = np.stack([np.stack([c.evaluate([v])[0] for v in vj]) for c in vs], axis=0)    # v_curve_i(v_j)
    scale = max(1.0, float(np.abs(grid).max()))
    gap = float(np.linalg.norm(grid - other, axis=2).max())
    if gap > tolerance * scale:
        raise CurveNetworkError(f"curves: the u and v curves do not cross at common parameters (off by {gap:.3g}); "
                                f"reparametrize them so every u curve meets v curve i at the same u")
    p_u, p_v = min(3, len(vs) - 1), min(3, len(us) - 1)
    skin_u = loft(us, p_v, parameterization=vj)
    skin_v = transposed(loft(vs, p_u, parameterization=ui))
    net, knots_u = interpolate_along(grid, 0, p_u, ui)
    net, knots_v = interpolate_along(net, 1, p_v, vj)
    tensor = BSplineSurface(net, (p_u, p_v), knots=(knots_u, knots_v))
    return boolean_sum(skin_u, skin_v, tensor)

