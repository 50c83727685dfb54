"""Knot refinement by the Oslo algorithm (Cohen, Lyche & Riesenfeld 1980; The NURBS Book
section 5.3's refinement written as discrete B-splines), for all new basis functions at once.

A B-spline of degree ``p`` on a coarse knot vector ``t`` is a combination of the B-splines on
any finer vector ``tau`` (``t`` a sub-multiset of ``tau``): ``B_{i,t} = sum_j alpha_j(i) B_{j,tau}``.
Row ``j`` of the refinement matrix holds the discrete B-splines ``alpha_j(mu-p..mu)``, where
``t_mu <= tau_j < t_{mu+1}``, computed by the Cox--de Boor-like recurrence

    alpha_{j,k}(i) = (tau_{j+k} - t_i) / (t_{i+k} - t_i) alpha_{j,k-1}(i)
                   + (t_{i+k+1} - tau_{j+k}) / (t_{i+k+1} - t_{i+1}) alpha_{j,k-1}(i+1),

whose weights all lie in [0, 1] (every new control point is a convex combination of old ones),
so it is exact to rounding however close the knots are. Unlike a chain of Boehm insertions
(A5.1) it is one vectorised pass: linear in the number of points, whatever the number of knots.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .maps import FloatArray

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)


def _padded(knots: FloatArray, degree: int, low: float, high: float) -> FloatArray:
    """``knots`` with ``degree + 1`` copies of ``low`` before and of ``high`` after: every
    basis function of the original vector then has a full de Boor window."""
    pad = degree + 1
    return np.concatenate([np.full(pad, low), knots, np.full(pad, high)])


def refinement_matrix(coarse: FloatArray, fine: FloatArray, degree: int) -> sp.csr_matrix:
    """(n_fine, n_coarse) matrix taking the coefficients on ``coarse`` to those on ``fine``
    (degree ``degree``; ``coarse`` must be a sub-multiset of ``fine`` with the same first and
    last values, or a prefix / suffix whose basis functions lie inside ``fine``'s)."""
    p = degree
    coarse, fine = np.asarray(coarse, float), np.asarray(fine, float)
    n_coarse, n_fine = coarse.size - p - 1, fine.size - p - 1
    width = max(float(fine[-1] - fine[0]), 1.0)
    low, high = float(min(coarse[0], fine[0])) - width, float(max(coarse[-1], fine[-1])) + width
    t, tau = _padded(coarse, p, low, high), _padded(fine, p, low, high)
    pad = p + 1
    j = np.arange(pad, pad + n_fine)                        # the real fine basis functions
    mu = np.searchsorted(t, tau[j], side="right") - 1
    alpha = np.ones((j.size, 1))
    for k in range(1, p + 1):
        x = tau[j + k][:, None]
        i = mu[:, None] + np.arange(-k, 1)[None, :]         # coarse indices mu-k .. mu
        left_gap = t[i + k] - t[i]
        right_gap = t[i + k + 1] - t[i + 1]
        with np.errstate(divide="ignore", invalid="ignore"):
            w_left = np.where(left_gap > 0, (x - t[i]) / np.where(left_gap > 0, left_gap, 1.0), 0.0)
            w_right = np.where(right_gap > 0, (t[i + k + 1] - x) / np.where(right_gap > 0, right_gap, 1.0), 0.0)
        grown = np.zeros((j.size, k + 1))
        grown[:, 1:] += alpha * w_left[:, 1:]               # alpha_{k-1}(i) for i = mu-k+1 .. mu
        grown[:, :-1] += alpha * w_right[:, :-1]            # alpha_{k-1}(i+1)
        alpha = grown
    cols = mu[:, None] + np.arange(-p, 1)[None, :] - pad
    rows = np.broadcast_to(np.arange(j.size)[:, None], cols.shape)
    keep = (cols >= 0) & (cols < n_coarse) & (alpha != 0.0)
    return sp.csr_matrix((alpha[keep], (rows[keep], cols[keep])), shape=(n_fine, n_coarse))
