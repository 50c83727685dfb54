"""Curve derivatives from differenced control points (The NURBS Book A3.3 with A3.4).

The ``k``-th derivative of a degree-``p`` spline is a spline of degree ``p - k`` whose control
points are the ``k``-th differences of the old ones, each divided by a knot gap (A3.3):
``Q^(k)_i = (p - k + 1) (Q^(k-1)_{i+1} - Q^(k-1)_i) / (t_{i+p+1} - t_{i+k})``. Evaluating it by
the non-negative basis of degree ``p - k`` (A2.2) is A3.4 (``CurveDerivsAlg2``). Only the
``p + 1`` points of each parameter's span are differenced, all parameters at once.

Every gap spans at least the parameter's own non-empty knot span, and every difference is taken
once, on the points: unlike the power basis (whose ``k``-th coefficient carries ``h^k`` and loses
``eps |C| / h^k`` on a short span of length ``h``) or A2.3's derivative coefficients (sums of
terms ``1 / gap^k`` of alternating sign), the error of ``C^(k)`` is a few ulps of the differences
themselves, the conditioning of the problem.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from .basis import local_basis

FloatArray = NDArray[np.float64]


def window_derivatives(knots: FloatArray, degree: int, spans: NDArray[np.intp], params: FloatArray,
                       local: FloatArray, order: int) -> FloatArray:
    """Values and derivatives (order+1, m, D) of ``sum_j N_{s-p+j,p} local[:, j]`` at ``params``
    in ``spans``, from each parameter's own window of ``p + 1`` coefficients ``local`` (m, p+1, D)."""
    p = degree
    m, dim = params.shape[0], local.shape[2]
    out = np.zeros((order + 1, m, dim))
    window = (spans - p)[:, None] + np.arange(p + 1)                    # coefficient indices s-p .. s
    q = local
    for k in range(min(order, p) + 1):
        if k:
            i = window[:, :p + 1 - k]                                   # Q^(k)_i, i = s-p .. s-k
            gap = knots[i + p + 1] - knots[i + k]                       # >= the span's own length
            q = (p - k + 1) * (q[:, 1:] - q[:, :-1]) / gap[:, :, None]
        basis = local_basis(knots, p - k, spans, params)                # N_{s-p+k .. s, p-k}
        out[k] = np.einsum("mj,mjd->md", basis, q)
    return out


def difference_derivatives(knots: FloatArray, degree: int, spans: NDArray[np.intp], params: FloatArray,
                           points: FloatArray, order: int) -> FloatArray:
    """Values and derivatives (order+1, m, D) of ``sum_i N_{i,p} P_i`` at ``params`` in ``spans``
    (``points`` the stored control points, any number of coordinates, e.g. homogeneous)."""
    window = (spans - degree)[:, None] + np.arange(degree + 1)
    return window_derivatives(knots, degree, spans, params, points[window], order)


def derivative_points(knots: FloatArray, degree: int, points: FloatArray, order: int) -> FloatArray:
    """Control points (n - order, D) of the ``order``-th derivative curve (A3.3), a spline of
    degree ``p - order`` on the knots ``t[order:-order]``. A zero gap (a knot of multiplicity
    ``p - k + 2`` or more) multiplies a basis function that vanishes: its point is 0."""
    p, q = degree, np.asarray(points, float)
    for k in range(1, order + 1):
        i = np.arange(q.shape[0] - 1)
        gap = knots[i + p + 1] - knots[i + k]
        safe = np.where(gap > 0, gap, 1.0)
        q = np.where((gap > 0)[:, None], (p - k + 1) * (q[1:] - q[:-1]) / safe[:, None], 0.0)
    return q
