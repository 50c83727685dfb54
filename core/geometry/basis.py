"""B-spline basis functions and their derivatives, vectorised over parameters.

Implements The NURBS Book Algorithms A2.2 (BasisFuns) and A2.3 (DersBasisFuns) with every
parameter processed at once: the inner loops run over the degree (at most 10), the numpy
operations over all parameters. The Cox-de Boor convention 0/0 := 0 never needs a special case
here, because every denominator is a difference of knots bracketing a non-empty span.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import KnotCountError, ParameterError, describe

from .knots import check_degree, check_knots, find_spans
from .validation import check_order, is_complex

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]


def local_basis(knots: FloatArray, degree: int, spans: NDArray[np.intp],
                params: FloatArray) -> FloatArray:
    """Non-zero basis values ``N_{i-p+k,p}(u)``, ``k = 0..p``, as an (m, p+1) array (A2.2).

    A2.2's inner loop over ``r`` runs as whole-array operations: row ``j`` of the triangle is
    ``right * temp`` shifted by one and added to ``left * temp``, the same sums in the same
    order as the scalar algorithm.
    """
    p = degree
    m = params.shape[0]
    values = np.empty((p + 1, m))
    values[0] = 1.0
    if p == 0:
        return values.T.copy()
    k = np.arange(1, p + 1)[:, None]
    left = params - knots[spans + 1 - k]            # left[j - 1] is A2.2's left[j]
    right = knots[spans + k] - params               # right[j - 1] is A2.2's right[j]
    for j in range(1, p + 1):
        r_side = right[:j]                          # right[r + 1], r = 0..j-1
        l_side = left[j - 1::-1]                    # left[j - r]
        temp = values[:j] / (r_side + l_side)
        saved = l_side * temp
        values[j] = saved[j - 1]
        values[1:j] = saved[:j - 1] + r_side[1:j] * temp[1:j]
        values[0] = r_side[0] * temp[0]
    return np.ascontiguousarray(values.T)


def local_basis_derivatives(knots: FloatArray, degree: int, spans: NDArray[np.intp],
                            params: FloatArray, order: int) -> FloatArray:
    """Non-zero basis functions and derivatives as an (order+1, m, p+1) array.

    ``result[k, :, j]`` is the k-th derivative of ``N_{i-p+j,p}`` at each parameter; orders
    above ``p`` are zero. The k-th derivatives are the lower-degree basis ``N_{., p-k}`` (A2.2)
    times the k-th differences of the unit coefficients (A3.3's derivative control points,
    ``Q^(k)_i = (p-k+1) (Q^(k-1)_{i+1} - Q^(k-1)_i) / (t_{i+p+1} - t_{i+k})``; A3.4): every
    entry of a difference matrix is a sum of terms of one sign, so each derivative is correct to
    a few ulps however short the span, where A2.3's triangle cancels (a span of 1e-5 beside a
    multiple knot lost up to 8 digits of the 8th derivative).
    """
    p = degree
    m = params.shape[0]
    ders = np.zeros((order + 1, m, p + 1))
    ders[0] = local_basis(knots, p, spans, params)
    window = (spans - p)[:, None] + np.arange(p + 1)                  # N_{s-p} .. N_s
    diff = np.broadcast_to(np.eye(p + 1), (m, p + 1, p + 1))          # (m, rows i, unit coefficient j)
    for k in range(1, min(order, p) + 1):
        i = window[:, :p + 1 - k]
        gap = knots[i + p + 1] - knots[i + k]                         # >= the span's own length
        diff = (p - k + 1) * (diff[:, 1:] - diff[:, :-1]) / gap[:, :, None]
        ders[k] = np.einsum("mi,mij->mj", local_basis(knots, p - k, spans, params), diff)
    return ders


def check_params(params: ArrayLike, low: float, high: float, name: str = "params") -> FloatArray:
    """Parameters as a 1-D float array, each finite and inside ``[low, high]``.

    Values within a few rounding errors of an end (as ``linspace`` produces) are snapped onto it.
    """
    if is_complex(params):
        raise ParameterError(f"{name}: must be real numbers, got {describe(params)}")
    try:
        u = np.atleast_1d(np.asarray(params, dtype=float))
    except (TypeError, ValueError, OverflowError):
        raise ParameterError(f"{name}: must be real numbers, got {describe(params)}") from None
    if u.ndim != 1:
        raise ParameterError(f"{name}: must be a number or a 1-D array, got shape {u.shape}")
    if u.size == 0:
        return u
    bad = np.flatnonzero(~np.isfinite(u))
    if bad.size:
        raise ParameterError(f"{name}[{bad[0]}]: must be finite, got {u[bad[0]]}")
    slack = 4 * np.finfo(float).eps * max(abs(low), abs(high), high - low)
    lo, hi = float(u.min()), float(u.max())
    if lo < low - slack or hi > high + slack:
        i = int(np.argmin(u)) if lo < low - slack else int(np.argmax(u))
        raise ParameterError(
            f"{name}[{i}]: must lie in the domain [{low}, {high}], got {u[i]}")
    if lo < low or hi > high:
        u = np.clip(u, low, high)
    return u


def basis_functions(knots: ArrayLike, degree: int, params: ArrayLike,
                    derivative: int = 0) -> sp.csr_matrix:
    """Sparse (m, n) matrix of ``N_{i,p}^(derivative)(u_j)`` for the full knot vector ``knots``.

    ``n = len(knots) - degree - 1``; the knot vector is validated like a curve's
    (:func:`core.geometry.knots.check_knots`). Parameters must lie in the domain ``[t_p, t_n]``; interior
    knots take the right limit, the domain end the left limit of the last span. Each row has at
    most ``p + 1`` non-zeros (local support).

    Examples
    --------
    NURBS Book Ex. 2.3:

    >>> B = basis_functions([0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5], 2, [2.5]).toarray()
    >>> B[0, 2:5].tolist()
    [0.125, 0.75, 0.125]
    """
    p = check_degree(degree)
    size = np.size(knots) if not isinstance(knots, (str, bytes)) else 0
    n = size - p - 1
    if n < p + 1:
        raise KnotCountError(f"knots: degree {p} needs at least 2(p + 1) = {2 * p + 2} knots "
                             f"(n >= p + 1 basis functions), got {size}")
    t = check_knots(knots, n, p)
    derivative = check_order(derivative, "derivative")
    u = check_params(params, t[p], t[n])
    spans = find_spans(t, p, n, u)
    if derivative == 0:
        values = local_basis(t, p, spans, u)
    else:
        values = local_basis_derivatives(t, p, spans, u, derivative)[derivative]
    return assemble(values, spans, p, n)


def assemble(values: FloatArray, spans: NDArray[np.intp], degree: int, n: int) -> sp.csr_matrix:
    """CSR matrix (m, n) from local values (m, p+1) at columns ``span - p + k``."""
    m = values.shape[0]
    cols = (spans - degree)[:, None] + np.arange(degree + 1)
    indptr = np.arange(0, m * (degree + 1) + 1, degree + 1)
    return sp.csr_matrix((values.ravel(), cols.ravel(), indptr), shape=(m, n))


def assemble_dense(values: FloatArray, spans: NDArray[np.intp], degree: int, n: int,
                   out: FloatArray | None = None) -> FloatArray:
    """Dense (m, n) matrix from local values (m, p+1) at columns ``span - p + k`` (written into
    ``out`` when given): :func:`assemble` without scipy.sparse."""
    if out is None:
        out = np.zeros((values.shape[0], n))
    np.put_along_axis(out, (spans - degree)[:, None] + np.arange(degree + 1), values, axis=1)
    return out


#: A basis in local form: the span of each parameter, its p + 1 non-zero values, the degree.
LocalBasis = tuple[NDArray[np.intp], FloatArray, int]

#: Rows a block of the banded product aims at: below this a BLAS call costs more than its work.
BLOCK_ROWS = 16
#: Multiply-adds of a dense product below which the banded one's set-up costs more than it saves.
DENSE_WORK = 10**6


def banded_product(values: FloatArray, spans: NDArray[np.intp], degree: int, n: int,
                   rhs: FloatArray) -> FloatArray:
    """``B @ rhs`` for the (m, n) basis matrix B given in local form (values (m, p+1), spans).

    For sorted spans B is banded: a block of rows covering a few consecutive spans touches only
    their p + 1 + (spans - 1) rows of ``rhs``, so the product is a handful of small dense
    products over those rows (The NURBS Book's local support, grouped so that each BLAS call has
    work to do: at least half the degree in spans and :data:`BLOCK_ROWS` rows per block). All the
    blocks are scattered into one buffer at once. Unsorted spans and small products (below
    :data:`DENSE_WORK`) are one dense product.
    """
    m = spans.shape[0]
    steps = np.diff(spans)
    if m * n * rhs.shape[1] <= DENSE_WORK or np.any(steps < 0):
        return assemble_dense(values, spans, degree, n) @ rhs
    firsts = np.concatenate([[0], np.flatnonzero(steps) + 1])
    group = max((degree + 1) // 2, int(np.ceil(BLOCK_ROWS * firsts.size / m)))
    if group >= firsts.size:
        return assemble_dense(values, spans, degree, n) @ rhs
    starts = firsts[::group]
    ends = np.append(starts[1:], m)
    lows = spans[starts] - degree                     # first rhs row of each block
    widths = spans[ends - 1] + 1 - lows                 # rhs rows of each block
    offsets = np.concatenate([[0], np.cumsum((ends - starts) * widths)])
    block = np.repeat(np.arange(starts.size), ends - starts)
    row = np.arange(m) - starts[block]
    index = (offsets[block] + row * widths[block] + spans - degree - lows[block])[:, None]
    buffer = np.zeros(offsets[-1])
    buffer[index + np.arange(degree + 1)] = values
    out = np.empty((m, rhs.shape[1]))
    for a, b, lo, k, off in zip(starts.tolist(), ends.tolist(), lows.tolist(), widths.tolist(),
                                offsets.tolist()):
        np.matmul(buffer[off: off + (b - a) * k].reshape(b - a, k), rhs[lo: lo + k], out=out[a:b])
    return out
