"""Piecewise power-basis form of a B-spline and Horner evaluation over sorted parameters.

This is the Taylor-expansion scheme of seed 000 (after W. Boehm): each non-empty knot span is
converted *once* into a polynomial in a normalised local parameter, then points and derivatives
are evaluated by Horner's rule. The expansion point is the middle of the span and the local
parameter is ``x = (u - mid) / h`` in ``[-1/2, 1/2]`` (``h`` the span length), which keeps the
monomial coefficients well conditioned up to degree 10.

Coefficients come from the derivatives of the basis functions at the span centres
(The NURBS Book A2.3, vectorised over spans): ``a_l = h^l / l! * sum_k N^(l)_{i-p+k}(mid) P_{i-p+k}``.
For sorted parameters (what a sampler produces) each span's parameters form one contiguous block
and the Horner loop runs with scalar coefficients per block; otherwise coefficients are gathered
per parameter.
"""
from __future__ import annotations

from math import factorial

import numpy as np
from numpy.typing import NDArray

from .basis import local_basis_derivatives
from .knots import nonempty_spans

FloatArray = NDArray[np.float64]

# Below this many parameters per span on average, gathering per parameter beats a Python loop
# over the spans.
_MIN_BLOCK = 48


class SpanBasis:
    """Power-basis coefficients of every basis function on every non-empty span.

    ``matrix[s, k, l]`` is the coefficient of ``x^l`` of ``N_{span_s - p + k}`` on span ``s``.
    Depends on the knots and degree only, so a curve computes it once and reuses it for any
    control points.
    """

    __slots__ = ("degree", "spans", "low", "mid", "width", "matrix")

    def __init__(self, knots: FloatArray, degree: int, n: int) -> None:
        p = degree
        self.degree = p
        self.spans = nonempty_spans(knots, p, n)
        self.low = knots[self.spans]
        high = knots[self.spans + 1]
        self.width = high - self.low
        self.mid = 0.5 * (self.low + high)
        with np.errstate(over="ignore", invalid="ignore", under="ignore"):
            ders = local_basis_derivatives(knots, p, self.spans, self.mid, p)   # (p+1, S, p+1)
            scale = self.width[None, :] ** np.arange(p + 1)[:, None]            # (p+1, S)
            scale /= np.array([factorial(k) for k in range(p + 1)], dtype=float)[:, None]
            matrix = np.ascontiguousarray((ders * scale[:, :, None]).transpose(1, 2, 0))
        # a span so short (1e-300) that N^(l) ~ h^-l overflows: the same coefficients from the
        # span's own knots in the local parameter, ((t - mid) / h), where no power of h appears
        for s in np.flatnonzero(~np.all(np.isfinite(matrix), axis=(1, 2))):
            i = int(self.spans[s])
            local = (knots[i - p:i + p + 2] - self.mid[s]) / self.width[s]
            d = local_basis_derivatives(local, p, np.array([p]), np.zeros(1), p)[:, 0, :]    # (l, k)
            matrix[s] = (d / np.array([factorial(k) for k in range(p + 1)], dtype=float)[:, None]).T
        self.matrix = matrix

    def coefficients(self, points: FloatArray) -> FloatArray:
        """Per-span polynomial coefficients (S, p+1, D) of the curve with these control points."""
        p = self.degree
        local = points[(self.spans - p)[:, None] + np.arange(p + 1)]        # (S, p+1, D)
        return np.einsum("skl,skd->sld", self.matrix, local)

    def locate(self, params: FloatArray) -> NDArray[np.intp]:
        """Index into ``spans`` for each parameter (right limit inside, left limit at the end)."""
        idx = np.searchsorted(self.low, params, side="right") - 1
        np.clip(idx, 0, self.low.size - 1, out=idx)
        return idx


def rounding_bounds(basis: SpanBasis, points: FloatArray, coeffs: FloatArray) -> FloatArray:
    """Per span (S,), a bound on the rounding error of Horner's rule with ``coeffs`` anywhere on
    the span (``|x| <= 1/2``): the coefficients' own error (``eps sum_k |M_kl| |P_k|``) and
    Horner's (``(2q + 1) eps sum_l |a_l| / 2^l``), a few ulps of the largest term summed."""
    p = basis.degree
    local = np.abs(points[(basis.spans - p)[:, None] + np.arange(p + 1)])
    spread = np.einsum("skl,skd->sld", np.abs(basis.matrix), local)      # sum_k |M_kl| |P_k|
    halves = 0.5 ** np.arange(coeffs.shape[1])
    terms = np.einsum("sld,l->sd", spread + np.abs(coeffs), halves)
    return (2 * coeffs.shape[1] + 3) * np.finfo(float).eps * terms.max(axis=1)


def is_sorted(params: FloatArray) -> bool:
    """Whether ``params`` are non-decreasing (then each span's parameters form one block)."""
    return params.shape[0] < 2 or bool(np.all(params[1:] >= params[:-1]))


def positions_of(params: FloatArray, value: float, sorted_params: bool) -> NDArray[np.intp]:
    """Indices of the parameters equal to ``value``: a binary search when they are sorted."""
    if sorted_params:
        return np.arange(np.searchsorted(params, value, "left"), np.searchsorted(params, value, "right"))
    return np.flatnonzero(params == value)


def horner(coeffs: FloatArray, basis: SpanBasis, params: FloatArray,
           project: bool = False, sorted_params: bool | None = None, into: FloatArray | None = None) -> FloatArray:
    """Evaluate per-span polynomials ``coeffs`` (S, q+1, D) at ``params``; returns (m, D).

    With ``project`` the last coordinate is a weight: the result is (m, D-1), the first
    coordinates divided by it (the homogeneous divide of a rational curve). ``sorted_params``
    passes on a caller's :func:`is_sorted` (None: checked here). ``into``, a (D, m) buffer,
    receives the values of the sorted-block path (the result is then its transpose)."""
    m = params.shape[0]
    dim = coeffs.shape[2]
    if m == 0:
        return np.empty((0, dim - 1 if project else dim))
    if sorted_params is None:
        sorted_params = is_sorted(params)
    if sorted_params and m >= _MIN_BLOCK * basis.low.size:
        return _horner_blocks(coeffs, basis, params, project, into)
    out = _horner_gather(coeffs, basis, params)
    return out[:, :-1] / out[:, -1:] if project else out


def _horner_blocks(coeffs: FloatArray, basis: SpanBasis, params: FloatArray,
                   project: bool, into: FloatArray | None = None) -> FloatArray:
    q = coeffs.shape[1] - 1
    dim = coeffs.shape[2]
    out = np.empty((dim, params.shape[0])) if into is None else into
    bounds = np.searchsorted(params, basis.low, side="left")
    bounds[0] = 0
    bounds = np.append(bounds, params.shape[0])
    for s in range(basis.low.size):
        a, b = bounds[s], bounds[s + 1]
        if a == b:
            continue
        x = params[a:b] - basis.mid[s]
        x /= basis.width[s]
        block = out[:, a:b]
        c = coeffs[s]
        block[:] = c[q][:, None]
        for l in range(q - 1, -1, -1):
            block *= x
            block += c[l][:, None]
    # the transposed view, not a copy: (m, D) values without a second pass over memory (the
    # copy cost a third of a 10^6-parameter evaluation); numpy and VTK accept strided arrays
    if project:
        out[:-1] /= out[-1]
        return out[:-1].T
    return out.T


def _horner_gather(coeffs: FloatArray, basis: SpanBasis, params: FloatArray) -> FloatArray:
    q = coeffs.shape[1] - 1
    idx = basis.locate(params)
    x = (params - basis.mid[idx]) / basis.width[idx]
    x = x[:, None]
    # each power's coefficients gathered by ``take`` from a contiguous (spans, D) slab: four
    # times faster than the fancy index ``coeffs[idx, l, :]`` (23 against 94 us for 8,000 rows)
    by_power = np.ascontiguousarray(coeffs.transpose(1, 0, 2))
    out = by_power[q].take(idx, axis=0)
    for l in range(q - 1, -1, -1):
        out *= x
        out += by_power[l].take(idx, axis=0)
    return out
