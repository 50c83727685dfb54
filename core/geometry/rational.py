"""Rational curve evaluation that stays exact at any weight ratio.

The fast path of :mod:`core.geometry.piecewise` turns each span of the homogeneous curve ``(w P, w)`` into a
polynomial in the power basis. When the weights of a span differ by orders of magnitude its
coefficients cancel one another and the weight polynomial loses relative precision, which the
homogeneous divide then spreads to the point (6e-9 at weights 1e-4..1e4). Those spans
(decided once per curve from their p + 1 weights, see :func:`unstable_spans`) are evaluated here
from the basis functions themselves (The NURBS Book A2.3), which are non-negative:

* the point is ``C = sum_j R_j P_j`` with the rational basis ``R_j = w_j N_j / W`` — a convex
  combination, so its error is a few ulps of the control points whatever the weights;
* derivatives follow A4.2 rewritten around ``C`` so the big terms never cancel, the sums
  over ``N_j^(k)`` taken by differencing ``(w_j (P_j - C), w_j)`` (A3.3 / A3.4), not from A2.3:
  ``C^(k) = sum_j (w_j N_j^(k) / W) (P_j - C) - sum_{i=1..k-1} binom(k, i) (W^(i) / W) C^(k-i)``
  (``A^(k) - W^(k) C = sum_j w_j N_j^(k) (P_j - C)``, divided through by ``W``), with the
  offsets ``P_j - C`` summed from control point differences (:func:`_offsets_from_curve`).
"""
from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import NDArray

from .basis import local_basis
from .differences import window_derivatives

FloatArray = NDArray[np.float64]

# Largest ratio of the largest to the smallest weight of a span for which the power-basis form is
# kept. Measured against exact rational arithmetic (tests/core/exact_nurbs.py), the fast path at a
# ratio of 100 is within 4e-14 for degrees 1..10 and derivatives up to order 3; 16 keeps a margin
# below the 1e-13 target. Typical designs (weights within 0.5..2, the benchmarks) stay fast.
FAST_WEIGHT_RATIO = 16.0


def unstable_spans(spans: NDArray[np.intp], degree: int, weights: FloatArray) -> NDArray[np.bool_]:
    """For each knot span index, True when its p + 1 weights spread beyond the fast path's range."""
    local = weights[(spans - degree)[:, None] + np.arange(degree + 1)]
    return np.asarray(local.max(axis=1) > FAST_WEIGHT_RATIO * local.min(axis=1))


def rational_basis_derivatives(knots: FloatArray, degree: int, spans: NDArray[np.intp],
                               params: FloatArray, points: FloatArray, weights: FloatArray,
                               order: int) -> FloatArray:
    """Points and derivatives (order+1, m, d) of the NURBS curve from its basis functions.

    ``spans`` are the knot spans of ``params`` (A2.1); ``points`` and ``weights`` the wrapped
    control points and weights the basis acts on.
    """
    p = degree
    basis = local_basis(knots, p, spans, params)                          # (m, p+1)
    support = (spans - p)[:, None] + np.arange(p + 1)
    local_w = weights[support]
    weighted = basis * local_w                                            # w_j N_j
    total = weighted.sum(axis=1)                                          # W
    local = points[support]                                               # (m, p+1, d)
    out = np.empty((order + 1, params.shape[0], points.shape[1]))
    out[0] = np.einsum("mj,mjd->md", weighted / total[:, None], local)
    if order == 0:
        return out
    offsets = _offsets_from_curve(weighted / total[:, None], local)       # P_j - C
    # sum_j w_j N_j^(k) (P_j - C) and W^(k), by differencing (w_j (P_j - C), w_j) (A3.3 / A3.4)
    lifted = np.concatenate([offsets * local_w[:, :, None], local_w[:, :, None]], axis=2)
    raw = window_derivatives(knots, p, spans, params, lifted, order) / total[None, :, None]
    weight_ders = raw[..., -1]                                            # W^(k) / W
    for k in range(1, order + 1):
        value = raw[k, :, :-1].copy()
        for i in range(1, k):
            value -= comb(k, i) * weight_ders[i][:, None] * out[k - i]
        out[k] = value
    return out


def _offsets_from_curve(rational_basis: FloatArray, local: FloatArray) -> FloatArray:
    """``P_i - C = sum_j R_j (P_i - P_j)`` (m, p+1, d), summed term by term.

    Subtracting the computed point instead would cancel: where one weight dominates, ``C`` is
    that control point to within ``eps |P|`` while ``P_i - C`` itself may be far smaller.
    """
    offsets = np.zeros_like(local)
    for j in range(local.shape[1]):
        offsets += rational_basis[:, j, None, None] * (local - local[:, j:j + 1, :])
    return offsets
