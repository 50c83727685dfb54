"""Error-controlled arc length of a curve, and its inverse (the parameter at a given length).

The length is ``integral |C'(u)| du``. The speed is smooth inside a knot span but only as smooth
as the curve across a knot, so the integral is taken span by span (non-empty spans only), each
span by adaptive Gauss-Legendre quadrature: an interval is accepted when its 16-node rule and the
sum of the rules on its two halves agree to the interval's share of the tolerance, otherwise both
halves are refined further. All intervals of one refinement level are evaluated in one vectorised
call. The accepted intervals form a partition whose cumulative lengths
:func:`parameter_at_length` inverts by safeguarded Newton iteration (the derivative of the length
is the speed).

Near a cusp the speed is ``sqrt(a^2 + b^2 (u - m)^2)``: a kink of width ``a / b`` that neither
rule resolves while the interval is much wider, so both agree and the interval was accepted
5e-10 short (``[[0,0],[1,1],[0,1.0001],[1,0]]``). Each span is therefore split at its local
minima of the speed that are far below its largest speed, and an interval ending at such a
minimum is accepted only once it is no wider than a few kink widths ``|C'(m)| / |C''(m)|``.

Length is homogeneous in the coordinates, so the curve is measured scaled by a power of two
(exact) that brings its control points near 1: at 1e154 the squared speed overflowed and the
bisection never ended, at 1e-200 it underflowed to a length of 0.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ParameterError

if TYPE_CHECKING:
    from core.geometry.curve import BSplineCurve

FloatArray = NDArray[np.float64]

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(16)
# Intervals narrower than this fraction of the domain are accepted as they are: only a cusp
# (speed 0, a square-root singularity of the integrand) drives the bisection this far.
_MIN_WIDTH = 1e-12
_MAX_LEVELS = 60
_NEWTON_STEPS = 60


def _gauss(curve: "BSplineCurve", low: FloatArray, high: FloatArray) -> FloatArray:
    """16-node Gauss-Legendre integral of the speed over each ``[low_i, high_i]``."""
    half = 0.5 * (high - low)
    params = (0.5 * (low + high))[:, None] + half[:, None] * _NODES[None, :]
    speed = np.linalg.norm(curve.derivatives(params.ravel(), 1)[1], axis=1)
    return half * (speed.reshape(low.size, -1) @ _WEIGHTS)


_CUSP_RATIO = 1e-2        # a speed minimum below this fraction of the span's largest speed is refined to
_KINK_WIDTHS = 4.0        # an interval ending at such a minimum: at most this many kink widths wide
_PROBES = 64              # speed probes per span to bracket its minima


def unit_scale(curve: "BSplineCurve") -> float:
    """A power of two ``s`` with ``s * max|P|`` near 1 (1.0 for a curve at the origin)."""
    size = float(np.max(np.abs(curve.control_points)))
    if not (size > 0 and np.isfinite(size)):
        return 1.0
    return float(2.0 ** -np.round(np.log2(size)))


def _scaled(curve: "BSplineCurve") -> tuple["BSplineCurve", float]:
    scale = unit_scale(curve)
    return (curve if scale == 1.0 else curve.with_control_points(curve.control_points * scale)), scale


def speed_minima(curve: "BSplineCurve", low: FloatArray, high: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Interior local minima ``m`` of the speed on the spans ``[low_i, high_i]`` that lie far below
    the span's largest speed (near-cusps), and their kink widths ``|C'(m)| / |C''(m)|``."""
    t = low[:, None] + (high - low)[:, None] * np.linspace(0, 1, _PROBES + 1)[None, :]
    d = curve.derivatives(t.ravel(), 2)
    slope = np.einsum("ij,ij->i", d[1], d[2]).reshape(t.shape)          # (|C'|^2)' / 2
    speed = np.linalg.norm(d[1], axis=1).reshape(t.shape)
    rows, cols = np.nonzero((slope[:, :-1] < 0) & (slope[:, 1:] >= 0))
    if rows.size == 0:
        return np.empty(0), np.empty(0)
    a, b = t[rows, cols], t[rows, cols + 1]
    for _ in range(60):                                                   # bisection on the slope's sign change
        mid = 0.5 * (a + b)
        dm = curve.derivatives(mid, 2)
        down = np.einsum("ij,ij->i", dm[1], dm[2]) < 0
        a, b = np.where(down, mid, a), np.where(down, b, mid)
    m = 0.5 * (a + b)
    dm = curve.derivatives(m, 2)
    s_m, c2 = np.linalg.norm(dm[1], axis=1), np.linalg.norm(dm[2], axis=1)
    keep = (s_m < _CUSP_RATIO * speed[rows].max(axis=1)) & (m > low[rows]) & (m < high[rows]) & (c2 > 0)
    return m[keep], s_m[keep] / c2[keep]


def length_partition(curve: "BSplineCurve", rel_tol: float = 1e-12) -> tuple[FloatArray, FloatArray]:
    """Breakpoints ``b`` (K+1,) refining the non-empty spans and the cumulative length at each.

    Every piece ``[b_i, b_i+1]`` is integrated to its share ``rel_tol * width / domain width`` of
    the total; ``cumulative[-1]`` is the arc length. Computed on the curve scaled by
    :func:`unit_scale` (exact), the lengths returned are the curve's own.
    """
    scaled, scale = _scaled(curve)
    breaks, cumulative = _partition(scaled, rel_tol)
    return breaks, cumulative / scale


def _partition(curve: "BSplineCurve", rel_tol: float) -> tuple[FloatArray, FloatArray]:
    basis = curve.span_basis
    low, high = basis.low, basis.low + basis.width
    domain_width = float(high[-1] - low[0])
    minima, kinks = speed_minima(curve, low, high)
    if minima.size:                                  # split the spans at their near-cusps
        cuts = np.unique(np.concatenate([low, high, minima]))
        low, high = cuts[:-1], cuts[1:]
    kink_low = np.full(low.shape, np.inf)            # the kink width at an interval's end, inf: none
    kink_high = np.full(low.shape, np.inf)
    if minima.size:
        at_low, at_high = np.searchsorted(minima, low), np.searchsorted(minima, high)
        hit_low = (at_low < minima.size) & (minima[np.minimum(at_low, minima.size - 1)] == low)
        hit_high = (at_high < minima.size) & (minima[np.minimum(at_high, minima.size - 1)] == high)
        kink_low[hit_low] = kinks[at_low[hit_low]]
        kink_high[hit_high] = kinks[at_high[hit_high]]
    whole = _gauss(curve, low, high)
    estimate = float(whole.sum())
    done_low: list[FloatArray] = []
    done_high: list[FloatArray] = []
    done_len: list[FloatArray] = []
    for _ in range(_MAX_LEVELS):
        mid = 0.5 * (low + high)
        left, right = _gauss(curve, low, mid), _gauss(curve, mid, high)
        refined = left + right
        estimate += float(np.sum(refined - whole))
        share = rel_tol * max(estimate, np.finfo(float).tiny) * (high - low) / domain_width
        resolved = high - low <= _KINK_WIDTHS * np.minimum(kink_low, kink_high)
        accept = ((np.abs(refined - whole) <= share) & resolved) | (high - low < _MIN_WIDTH * domain_width)
        done_low += [low[accept], mid[accept]]
        done_high += [mid[accept], high[accept]]
        done_len += [left[accept], right[accept]]
        todo = ~accept
        if not np.any(todo):
            break
        low = np.concatenate([low[todo], mid[todo]])
        high = np.concatenate([mid[todo], high[todo]])
        whole = np.concatenate([left[todo], right[todo]])
        none = np.full(int(todo.sum()), np.inf)      # a half keeps the kink at its outer end only
        kink_low, kink_high = np.concatenate([kink_low[todo], none]), np.concatenate([none, kink_high[todo]])
    else:  # the level cap: keep the best estimates of what is left
        done_low += [low]
        done_high += [high]
        done_len += [whole]
    starts = np.concatenate(done_low)
    order = np.argsort(starts, kind="stable")
    pieces = np.concatenate(done_len)[order]
    breaks = np.append(starts[order], np.concatenate(done_high)[order][-1])
    return breaks, np.concatenate([[0.0], np.cumsum(pieces)])


def arc_length(curve: "BSplineCurve", rel_tol: float = 1e-12) -> float:
    """Length of the curve over its domain, to ``rel_tol`` relative error.

    Examples
    --------
    >>> from core.construct.conics import circle
    >>> round(arc_length(circle(1.0)) / np.pi, 12)
    2.0
    """
    return float(length_partition(curve, rel_tol)[1][-1])


def parameter_at_length(curve: "BSplineCurve", s: ArrayLike, rel_tol: float = 1e-12) -> FloatArray:
    """Parameters ``u`` with ``length(C, domain start .. u) = s``, vectorised over ``s``.

    ``s`` must lie in ``[0, arc_length(curve)]`` (values within a rounding error of the ends
    are snapped); where the speed vanishes on an interval, the smallest such parameter is returned.
    """
    lengths = np.atleast_1d(np.asarray(s, dtype=float))
    scaled, scale = _scaled(curve)
    breaks, cumulative = _partition(scaled, rel_tol)
    total = float(cumulative[-1] / scale)
    slack = 4 * np.finfo(float).eps * max(total, 1.0)
    if lengths.size and not (np.all(np.isfinite(lengths)) and lengths.min() >= -slack
                             and lengths.max() <= total + slack):
        raise ParameterError(f"s: arc lengths must lie in [0, {total!r}] (the curve's length), "
                             f"got values in [{lengths.min()!r}, {lengths.max()!r}]")
    target = np.clip(lengths.ravel() * scale, 0.0, float(cumulative[-1]))      # in the scaled curve's lengths
    piece = np.clip(np.searchsorted(cumulative, target, side="right") - 1, 0, breaks.size - 2)
    return _invert(scaled, breaks, cumulative, piece, target).reshape(lengths.shape)


def _invert(curve: "BSplineCurve", breaks: FloatArray, cumulative: FloatArray,
            piece: NDArray[np.intp], target: FloatArray) -> FloatArray:
    """Safeguarded Newton on ``g(u) = cumulative[piece] + length(b_piece .. u) - target``: a
    step that leaves the bracket of the root becomes a bisection; done when the residual or the
    step is at rounding level, or the bracket has closed."""
    eps = np.finfo(float).eps
    tol = 8 * eps * max(float(cumulative[-1]), np.finfo(float).tiny)
    start, lo, hi = breaks[piece], breaks[piece].copy(), breaks[piece + 1].copy()
    base, span_length = cumulative[piece], np.diff(cumulative)[piece]
    with np.errstate(divide="ignore", invalid="ignore"):
        fraction = np.where(span_length > 0, (target - base) / span_length, 0.0)
    u = lo + np.clip(fraction, 0.0, 1.0) * (hi - lo)
    active = np.ones(u.shape, dtype=bool)
    for _ in range(_NEWTON_STEPS):
        idx = np.flatnonzero(active)
        if idx.size == 0:
            break
        ui = u[idx]
        g = base[idx] + _gauss(curve, start[idx], ui) - target[idx]
        speed = np.linalg.norm(curve.derivatives(ui, 1)[1], axis=1)
        lo[idx] = np.where(g < 0, ui, lo[idx])
        hi[idx] = np.where(g > 0, ui, hi[idx])
        with np.errstate(divide="ignore", invalid="ignore"):
            step = ui - g / speed
        inside = np.isfinite(step) & (step > lo[idx]) & (step < hi[idx])
        u[idx] = np.where(inside, step, 0.5 * (lo[idx] + hi[idx]))
        scale = 4 * eps * np.maximum(np.abs(ui), np.abs(hi[idx] - lo[idx]))
        converged = ((np.abs(g) <= tol) | (np.abs(step - ui) <= scale)
                     | (hi[idx] - lo[idx] <= 4 * eps * np.abs(ui)))
        u[idx[converged]] = ui[converged]
        active[idx[converged]] = False
    return u


def length_to(curve: "BSplineCurve", params: ArrayLike, rel_tol: float = 1e-12) -> FloatArray:
    """Arc length from the domain start to each parameter (the partition of
    :func:`length_partition`, plus one Gauss rule on the partial piece)."""
    u = curve.parameters(np.atleast_1d(np.asarray(params, dtype=float)))
    breaks, cumulative = length_partition(curve, rel_tol)
    piece = np.clip(np.searchsorted(breaks, u, side="right") - 1, 0, breaks.size - 2)
    return cumulative[piece] + _gauss(curve, breaks[piece], u)


def length_between(curve: "BSplineCurve", a: float, b: float, rel_tol: float = 1e-12) -> float:
    """Length of the curve piece between parameters ``a`` and ``b``: from the smaller to the
    larger, except on a closed curve, where a > b runs forward from a across the seam to b."""
    ua, ub = curve.parameters([a, b])
    la, lb, total = length_to(curve, [ua, ub, curve.domain[1]], rel_tol)
    if curve.mode == "closed" and ua > ub:
        return float(total - la + lb)
    return float(abs(lb - la))
