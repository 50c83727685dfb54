"""The area of a trimmed surface: the integral of ``|S_u x S_v|`` over the trimmed part of the
(u, v) domain, turned into an integral along the trim loops by Green's theorem.

With ``F(u, v) = integral from u0 to u of J(s, v) ds`` (``J = |S_u x S_v|``) we have
``dF/du = J``, so the area is ``the loop integral of F dv`` over the outer loop (counter-clockwise)
and the holes (clockwise). ``F`` is a Gauss–Legendre sum over the surface's u-spans (``J`` is
smooth inside each); the loop integral is adaptive Gauss–Legendre on each pcurve, its spans
halved until two levels agree to ``rtol`` of the running total. No polygon of the loops is
involved: the boundary is the exact pcurves, so the result is the area of the exact face to
the quadrature's tolerance (checked against OpenCASCADE's ``BRepGProp``).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve

from .model import TrimmedSurface
from .pointwise import area_element

FloatArray = NDArray[np.float64]
INNER_NODES = 12          # Gauss–Legendre nodes per u-span of F
OUTER_NODES = 8           # per piece of a pcurve
MAX_ROUNDS = 40


def _gauss(n: int) -> tuple[FloatArray, FloatArray]:
    x, w = np.polynomial.legendre.leggauss(n)
    return 0.5 * (x + 1), 0.5 * w                              # on [0, 1]


def antiderivative(trimmed: TrimmedSurface, u: FloatArray, v: FloatArray) -> FloatArray:
    """``F(u, v)``: the area of the strip from the domain's left edge to ``u`` per unit of ``v``."""
    surface = trimmed.surface
    du = surface.directions[0]
    (u0, u1), _ = surface.domain
    breaks = np.unique(np.clip(du.knots, u0, u1))
    x, w = _gauss(INNER_NODES)
    a = breaks[:-1][None, :]                                    # (1, spans)
    b = np.minimum(breaks[1:][None, :], u[:, None])            # each point's part of each span
    width = np.maximum(b - a, 0.0)                              # (K, spans)
    s = a[..., None] + width[..., None] * x                     # (K, spans, nodes)
    vv = np.broadcast_to(v[:, None, None], s.shape)
    j = area_element(surface, s.ravel(), vv.ravel()).reshape(s.shape)
    return np.einsum("ksn,ks,n->k", j, width, w)


def _pieces(curve: BSplineCurve) -> FloatArray:
    lo, hi = curve.domain
    knots = curve.knots[(curve.knots > lo) & (curve.knots < hi)]
    return np.unique(np.concatenate([[lo, hi], knots]))


def _rule(trimmed: TrimmedSurface, curve: BSplineCurve, a: FloatArray, b: FloatArray) -> FloatArray:
    """Gauss–Legendre of ``F(c(t)) v'(t)`` on each interval [a_i, b_i]."""
    x, w = _gauss(OUTER_NODES)
    t = (a[:, None] + (b - a)[:, None] * x).ravel()
    d = curve.derivatives(t, 1)
    f = antiderivative(trimmed, d[0][:, 0], d[0][:, 1])
    return ((f * d[1][:, 1]).reshape(a.size, -1) @ w) * (b - a)


def curve_integral(trimmed: TrimmedSurface, curve: BSplineCurve, rtol: float, scale: float) -> float:
    """The integral of ``F dv`` along one pcurve, adaptive (each piece halved until its two
    halves agree with it to ``rtol * scale``)."""
    breaks = _pieces(curve)
    a, b = breaks[:-1], breaks[1:]
    whole = _rule(trimmed, curve, a, b)
    total = 0.0
    for _ in range(MAX_ROUNDS):
        mid = 0.5 * (a + b)
        left, right = _rule(trimmed, curve, a, mid), _rule(trimmed, curve, mid, b)
        share = (b - a) / max(float(np.ptp(breaks)), 1e-300)        # each piece's part of the allowance
        done = np.abs(left + right - whole) <= rtol * scale * share + 1e-15 * scale
        total += float(np.sum((left + right)[done]))
        if done.all():
            return total
        keep = ~done
        a, b = np.concatenate([a[keep], mid[keep]]), np.concatenate([mid[keep], b[keep]])
        whole = np.concatenate([left[keep], right[keep]])
    return total + float(np.sum(whole))


def trimmed_area(trimmed: TrimmedSurface, rtol: float = 1e-11) -> float:
    """The area of the trimmed face (Green's theorem over the exact loops; see the module)."""
    scale = untrimmed_area_bound(trimmed)
    return float(sum(curve_integral(trimmed, c, rtol, scale) for loop in trimmed.loops for c in loop.curves))


def untrimmed_area_bound(trimmed: TrimmedSurface) -> float:
    """A rough size of the integrals (the whole surface's area on a coarse grid), for the tolerance."""
    (u0, u1), (v0, v1) = trimmed.surface.domain
    uu, vv = np.meshgrid(np.linspace(u0, u1, 9), np.linspace(v0, v1, 9), indexing="ij")
    return max(float(np.mean(area_element(trimmed.surface, uu.ravel(), vv.ravel()))) * (u1 - u0) * (v1 - v0), 1e-300)
