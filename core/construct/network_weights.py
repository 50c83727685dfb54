"""Weights of rational curve networks for the Boolean-sum surfaces (Coons, Gordon; The NURBS
Book section 10.5, built in homogeneous space).

A Boolean sum ``S = R_1 + R_2 - T`` of rational surfaces is formed on the homogeneous nets
``(w P, w)``: the sum of three polynomial surfaces in 4-D is again one, and its projection is a
NURBS surface. The boundary (network) curves are reproduced EXACTLY -- ``S(u, 0) = c0(u)`` at
every parameter, not only as point sets -- when the homogeneous curves agree where they meet:
at a meeting point the curves must carry the same weight as well as the same point, since the
terms that cancel there are 4-D points. A rational curve is unchanged by scaling all its weights
by one factor, so each curve gets one factor (its homogeneous form is scaled, its shape and
parameterisation stay) chosen to make the weights agree:

* Coons (four curves, four corners): one condition is left over after the factors,
  ``w_c0(0) w_d0(1) w_c1(1) w_d1(0) = w_c0(1) w_d1(1) w_d0(0) w_c1(0)`` (the corner weights'
  cross ratio is 1). Four arcs with end weights 1 meet it; curves that do not are refused
  with :class:`CurveNetworkError` naming the corner -- making it hold needs a linear fractional
  reparameterisation of one curve (P&T section 6.4, eq. 6.57), which changes the parameter at
  which the patch reproduces that curve, so it is left to the caller.
* Gordon (m u curves, n v curves, m n crossings): the factors solve
  ``lambda_j w_uj(u_i) = mu_i w_vi(v_j)`` when the log weight ratios are a sum
  ``a_j - b_i`` (a rank-one condition); otherwise refused, naming the first crossing off.

Finally the summed homogeneous net must have positive weights (it can have a zero or negative
one when the curves' weights differ much); otherwise refused.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.ops.errors import CurveNetworkError

FloatArray = NDArray[np.float64]
#: relative disagreement of weights (after the factors) still taken as agreement
WEIGHT_TOLERANCE = 1e-10


def weight_at(curve: BSplineCurve, t: float) -> float:
    """The curve's weight function ``w(t) = sum N_i(t) w_i`` (the homogeneous coordinate)."""
    return float((basis_functions(curve.knots, curve.degree, [t]) @ curve.weights)[0])


def scaled(curve: BSplineCurve, factor: float) -> BSplineCurve:
    """The same curve (points and parameterisation) with every weight times ``factor``."""
    return curve if factor == 1.0 else curve.with_weights(curve.weights * factor)


def coons_factors(c0: BSplineCurve, c1: BSplineCurve, d0: BSplineCurve, d1: BSplineCurve) -> list[float]:
    """One weight factor per boundary curve (c0, c1, d0, d1, clamped on [0, 1]) making the four
    corners' homogeneous points agree; :class:`CurveNetworkError` when the cross ratio is not 1."""
    w = {n: (float(c.weights[0]), float(c.weights[-1])) for n, c in zip(("c0", "c1", "d0", "d1"), (c0, c1, d0, d1))}
    lc0 = 1.0 / w["c0"][0]                           # corner (0, 0) gets weight 1
    ld0 = lc0 * w["c0"][0] / w["d0"][0]
    ld1 = lc0 * w["c0"][1] / w["d1"][0]
    lc1 = ld0 * w["d0"][1] / w["c1"][0]
    ratio = (lc1 * w["c1"][1]) / (ld1 * w["d1"][1])
    if abs(ratio - 1.0) > WEIGHT_TOLERANCE:
        raise CurveNetworkError(
            f"c1 and d1: a rational Coons patch reproduces its boundaries only when the corner weights agree up "
            f"to one factor per curve (w_c0(0) w_d0(1) w_c1(1) w_d1(0) = w_c0(1) w_d1(1) w_d0(0) w_c1(0)); the "
            f"corner (1, 1) is off by the ratio {ratio:.6g}. Reparameterise a curve (P&T section 6.4) so its end "
            f"weights fit, or use non-rational curves")
    return [lc0, lc1, ld0, ld1]


def gordon_factors(us: Sequence[BSplineCurve], vs: Sequence[BSplineCurve], ui: FloatArray,
                   vj: FloatArray) -> tuple[list[float], list[float]]:
    """Weight factors (u curves, v curves) making the homogeneous points agree at every crossing
    ``u_curve_j(u_i) = v_curve_i(v_j)``; :class:`CurveNetworkError` naming the first crossing
    where no factors can."""
    wu = np.array([[weight_at(c, float(u)) for u in ui] for c in us])        # (m, n): u curve j at u_i
    wv = np.array([[weight_at(c, float(v)) for v in vj] for c in vs])        # (n, m): v curve i at v_j
    log_ratio = np.log(wv.T / wu)                                            # (m, n): a_j - b_i wanted
    a = log_ratio[:, 0]
    b = a[0] - log_ratio[0, :]
    off = np.abs(log_ratio - a[:, None] + b[None, :])
    j, i = np.unravel_index(int(np.argmax(off)), off.shape)
    if off[j, i] > WEIGHT_TOLERANCE:
        raise CurveNetworkError(
            f"u_curves[{j}] and v_curves[{i}]: a rational Gordon surface reproduces its curves only when their "
            f"weights agree at every crossing up to one factor per curve; at this crossing they are off by the "
            f"ratio {np.exp(off[j, i]):.6g}. Use curves whose weight functions fit, or non-rational curves")
    return [float(x) for x in np.exp(a)], [float(x) for x in np.exp(b)]


def homogeneous(surface: BSplineSurface) -> FloatArray:
    """``(w P, w)`` of every control point (the stored weights, also when they are all equal)."""
    w = surface.weights[..., None]
    return np.concatenate([surface.control_net * w, w], axis=2)


def from_homogeneous(net: FloatArray, like: BSplineSurface) -> BSplineSurface:
    """The surface of the homogeneous ``net`` with ``like``'s degrees and knots; refused when a
    weight is not positive."""
    w = net[..., 3]
    if not np.all(w > 0):
        i, j = np.unravel_index(int(np.argmin(w)), w.shape)
        raise CurveNetworkError(f"curves: the Boolean sum's weight at net point [{i}, {j}] is {w[i, j]:.3g}, not "
                                f"positive: the curves' weights differ too much for an exact rational surface")
    return BSplineSurface(net[..., :3] / w[..., None], like.degree, knots=like.knots, weights=w)
