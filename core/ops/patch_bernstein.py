"""Bernstein-form algebra of stacks of tensor-product Bézier patches (K, p+1, q+1, c), all at
once: products (the Bernstein product rule in each direction), the coefficients of a distance's
gradient and Hessian, partial derivatives up to order 2 at local parameters (A3.5's derivative
nets on the Bézier form) and de Casteljau halving (A1.5) as one matrix product.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.geometry.surface import rational_surface_derivatives

from .closest_curve import _basis3, _product
from .subdivision import split_halves

FloatArray = NDArray[np.float64]


def times(a: FloatArray, b: FloatArray) -> FloatArray:
    """Tensor Bernstein product of (K, m, n, ...) and (K, r, s, ...) stacks, the trailing axes
    multiplied elementwise (the Bernstein product rule in each direction; two matrix products)."""
    (m, n), (r, s) = a.shape[1:3], b.shape[1:3]
    tu = _product(m - 1, r - 1).reshape(m * r, m + r - 1)
    tv = _product(n - 1, s - 1).reshape(n * s, n + s - 1)
    outer = a[:, :, None, :, None] * b[:, None, :, None, :]
    k, rest = a.shape[0], outer.shape[5:]
    outer = outer.reshape((k, m * r, n * s, -1))
    c = outer.shape[3]
    along = np.matmul(tu.T, outer.reshape(k, m * r, n * s * c)).reshape(k, m + r - 1, n * s, c)
    both = np.matmul(along.transpose(0, 1, 3, 2), tv).transpose(0, 1, 3, 2)
    return both.reshape((k, m + r - 1, n + s - 1) + rest)


def gradient_parts(h: FloatArray, axis: int, rational: bool) -> FloatArray:
    """Coefficients (K, m, n, 4) of ``N . A`` in the last slot and ``N w`` in the first three, where
    ``N = A_u w - A w_u`` (``A_u`` when not rational), so that the gradient's part is
    ``N . A - (N w) . q``."""
    a, w = h[..., :3], h[..., 3:]
    deg = h.shape[axis] - 1
    da = deg * np.diff(a, axis=axis)
    if rational:
        dw = deg * np.diff(w, axis=axis)
        n = times(da, w) - times(dw, a)
    else:
        n = da
    return np.concatenate([times(n, w), times(n, a).sum(axis=-1, keepdims=True)], axis=-1)


def gradient_bound(h: FloatArray, axis: int, rational: bool) -> FloatArray:
    """A bound (4,) of the coefficients of :func:`gradient_parts` computed on absolute values, for
    all patches ``h`` at once, from the factors' maxima (a Bernstein product's coefficients are
    convex combinations of the factors' products): the scale of their rounding."""
    a, w = h[..., :3], h[..., 3:]
    deg = h.shape[axis] - 1
    amax, wmax = float(np.abs(a).max()), float(w.max())
    nmax = deg * float(np.abs(np.diff(a, axis=axis)).max())
    if rational:
        nmax = nmax * wmax + deg * float(np.abs(np.diff(w, axis=axis)).max()) * amax
    return np.array([nmax * wmax] * 3 + [3 * nmax * amax])


def hessian_parts(h: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The entries of the Hessian of ``|S - q|^2 / 2`` of non-rational patches ``h`` (K, p+1, q+1, 4):
    ``S_u . S_u + (S - q) . S_uu``, ``S_u . S_v + (S - q) . S_uv`` and ``S_v . S_v + (S - q) . S_vv``,
    tensor Bernstein polynomials of degrees (2p-2, 2q), (2p-1, 2q-1), (2p, 2q-2), each as
    coefficients (K, m, n, 4): the entry is ``e[..., 3] - e[..., :3] . q``."""
    p, q = h.shape[1] - 1, h.shape[2] - 1
    a = h[..., :3]
    one = np.ones(h.shape[:3] + (1,))
    su, sv = p * np.diff(a, axis=1), q * np.diff(a, axis=2)

    def entry(d1: FloatArray, d2: FloatArray, second: FloatArray | None) -> FloatArray:
        value = times(d1, d2).sum(axis=-1, keepdims=True)
        if second is None:
            return np.concatenate([np.zeros(value.shape[:3] + (3,)), value], axis=-1)
        return np.concatenate([times(one, second), value + times(a, second).sum(axis=-1, keepdims=True)], axis=-1)

    h00 = entry(su, su, p * (p - 1) * np.diff(a, 2, axis=1) if p > 1 else None)
    h11 = entry(sv, sv, q * (q - 1) * np.diff(a, 2, axis=2) if q > 1 else None)
    h01 = entry(su, sv, p * q * np.diff(su / p, axis=2))
    return h00, h01, h11


#: the partials up to order 2, in the order of :func:`derivative_nets`' stack
ORDERS = ((0, 0), (1, 0), (0, 1), (2, 0), (1, 1), (0, 2))


def derivative_nets(h: FloatArray) -> FloatArray:
    """The partials' Bernstein nets of patches ``h`` (m, p+1, q+1, 4), order ``ORDERS``, each
    padded with zeros to (p+1, q+1): (m, 6, p+1, q+1, 4)."""
    p, q = h.shape[1] - 1, h.shape[2] - 1
    out = np.zeros((h.shape[0], len(ORDERS)) + h.shape[1:])
    factor = (1, p, p * (p - 1)), (1, q, q * (q - 1))
    for c, (k, l) in enumerate(ORDERS):
        d = np.diff(np.diff(h, k, axis=1), l, axis=2) * (factor[0][k] * factor[1][l])
        out[:, c, :d.shape[1], :d.shape[2]] = d
    return out


def partials(nets: FloatArray, s: FloatArray, t: FloatArray, rational: bool) -> FloatArray:
    """Partials (3, 3, m, 3) at local ``(s_i, t_i)`` up to order 2 (entries past ``k + l = 2`` zero)."""
    p, q = nets.shape[2] - 1, nets.shape[3] - 1
    bu, bv = _basis3(s, p), _basis3(t, q)                       # (m, 3, p+1), (m, 3, q+1)
    ku, kv = _ORDER_U, _ORDER_V
    values = np.einsum("mci,mcijd,mcj->cmd", bu[:, ku], nets, bv[:, kv])
    raw = np.zeros((3, 3, s.size, 4))
    raw[ku, kv] = values
    if rational:
        return rational_surface_derivatives(raw, 2)
    return raw[..., :3]


_ORDER_U = np.array([k for k, _ in ORDERS])
_ORDER_V = np.array([l for _, l in ORDERS])


_splits: dict[int, FloatArray] = {}


def split_matrix(n: int) -> FloatArray:
    """De Casteljau at 1/2 (A1.5) as one (2n, n) matrix: both halves' points from the points."""
    if n not in _splits:
        left, right = split_halves(np.eye(n)[None], axis=1)
        _splits[n] = np.concatenate([left[0], right[0]])
    return _splits[n]


def halve(a: FloatArray, axis: int) -> FloatArray:
    """Both halves of every Bernstein net in ``a`` (K, m, n, c) along ``axis`` (1 or 2), stacked
    (all first halves, then all second halves): one matrix product."""
    k, m, n, c = a.shape
    if axis == 1:
        both = np.matmul(split_matrix(m), a.reshape(k, m, n * c)).reshape(k, 2, m, n, c)
    else:
        both = np.matmul(split_matrix(n), a).reshape(k, m, 2, n, c).transpose(0, 2, 1, 3, 4)
    return np.concatenate([both[:, 0], both[:, 1]])
