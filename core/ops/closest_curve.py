"""The global closest point of a curve, every Bézier piece at once (The NURBS Book section 6.1's
point inversion, made global by branch and bound).

A curve's Bézier pieces (:func:`.subdivision.curve_pieces`, cached per curve object: curves are
immutable) are searched together, each numpy pass handling all of them:

1. every piece's chord cylinder bounds its distance from below (:func:`.subdivision.cylinder_distance`);
   a piece whose bound is not below the best distance so far cannot hold a nearer point and is dropped;
2. every surviving piece is sampled (``4 (p + 1)`` Bernstein evaluations); the best sample is a
   candidate, so the answer is never worse than any sample, and the bound prunes again;
3. Newton's iteration on ``C'(s) . (C(s) - P) = 0`` (eqs. 6.3-6.4), kept inside each piece, runs from
   the surviving pieces' best samples, on the pieces' own Bernstein forms (no knot search);
4. a piece flat enough that the squared distance is convex along it (one minimum, which Newton's
   iteration found) is done; the others are halved (de Casteljau, A1.5) and searched again.

Every piece of every span is either dropped by a lower bound, searched to its one minimum or
split, so the minimum found is the global one (to ``RELATIVE`` of the distance).
"""
from __future__ import annotations

from collections import OrderedDict
from math import comb
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve

from .subdivision import chord_cylinders, curve_pieces, cylinder_distance, split_halves

FloatArray = NDArray[np.float64]

#: halvings at most (a piece of 2^-60 of a span is a point)
DEPTH = 60
#: pieces kept at most: past it (a point equidistant from a whole arc, where no bound prunes)
#: the search stops after Newton's iteration has run from every piece kept
MAX_PIECES = 4096
#: a piece is done once ``thickness * (distance + length) <= CONVEX * length^2``: the squared
#: distance is then convex along it, with one minimum
CONVEX = 0.05
#: a piece is dropped when it cannot be nearer than the best distance by this share of it
RELATIVE = 1e-13
#: curves whose Bézier pieces are kept (the last ones searched)
CACHED = 16

_cache: OrderedDict[int, tuple[BSplineCurve, _Pieces, float]] = OrderedDict()
_samples: dict[int, FloatArray] = {}
_products: dict[tuple[int, int], FloatArray] = {}
#: Bernstein coefficients and exponents: degree p at key p, the three of :func:`_basis3` at key -p
_binomials: dict[int, tuple[FloatArray, NDArray[np.int64], NDArray[np.int64]]] = {}
EPS = float(np.finfo(float).eps)


def _pieces(curve: BSplineCurve) -> tuple[_Pieces, float]:
    """The curve's prepared Bézier pieces and its size, cached by identity (the entry holds the
    curve, so its id is not reused while cached)."""
    key = id(curve)
    hit = _cache.get(key)
    if hit is not None and hit[0] is curve:
        _cache.move_to_end(key)
        return hit[1], hit[2]
    pieces = _prepare(*curve_pieces(curve))
    for field in pieces:
        field.setflags(write=False)
    scale = float(np.abs(curve.control_points).max())
    _cache[key] = (curve, pieces, scale)
    while len(_cache) > CACHED:
        _cache.popitem(last=False)
    return pieces, scale


def _bernstein(s: FloatArray, p: int) -> FloatArray:
    """``B_j^p(s_i)`` (m, p+1)."""
    if p not in _binomials:
        _binomials[p] = (np.array([comb(p, k) for k in range(p + 1)], dtype=float), np.arange(p + 1),
                         np.arange(p, -1, -1))
    binomial, up, down = _binomials[p]
    return binomial * s[:, None] ** up * (1.0 - s)[:, None] ** down


def _basis3(s: FloatArray, p: int) -> FloatArray:
    """``B_j^r(s_i)`` for ``r = p, p-1, p-2`` (m, 3, p+1), zero past ``j = r``."""
    if -p not in _binomials:
        coef, up, down = np.zeros((3, p + 1)), np.zeros((3, p + 1), dtype=int), np.zeros((3, p + 1), dtype=int)
        for k in range(3):
            r = p - k
            for j in range(max(r + 1, 0)):
                coef[k, j], up[k, j], down[k, j] = comb(r, j), j, r - j
        _binomials[-p] = (coef, up, down)
    coef, up, down = _binomials[-p]
    powers = np.arange(p + 1)
    return coef * (s[:, None] ** powers)[:, up] * ((1.0 - s)[:, None] ** powers)[:, down]


def _sample_matrix(p: int) -> FloatArray:
    if p not in _samples:
        _samples[p] = _bernstein(np.linspace(0.0, 1.0, 4 * (p + 1) + 1), p)
    return _samples[p]


def _product(m: int, n: int) -> FloatArray:
    """``T[i, j, k]`` with ``B_i^m B_j^n = T[i, j, k] B_k^{m+n}`` (the Bernstein product rule)."""
    key = (m, n)
    if key not in _products:
        t = np.zeros((m + 1, n + 1, m + n + 1))
        for i in range(m + 1):
            for j in range(n + 1):
                t[i, j, i + j] = comb(m, i) * comb(n, j) / comb(m + n, i + j)
        _products[key] = t
    return _products[key]


class _Pieces(NamedTuple):
    """What the search needs of a stack of pieces that does not depend on the point: homogeneous
    points (K, p+1, d+1), intervals, chord cylinders, Cartesian samples (K, n, d) and the
    critical-point polynomial's parts (below)."""
    h: FloatArray
    iv: FloatArray
    origin: FloatArray
    axis: FloatArray
    extent: FloatArray
    radius: FloatArray
    samples: FloatArray
    g0: FloatArray
    g1: FloatArray
    b0: FloatArray
    b1: FloatArray

    def take(self, mask: NDArray[np.bool_]) -> _Pieces:
        return _Pieces(*(field[mask] for field in self))

    def critical(self, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Bernstein coefficients (K, 3p) of ``F = (A' w - A w') . (A - w q)`` (A the homogeneous
        point, w the weight; ``F / w^3`` is ``C' . (C - q)`` over ``p``, so ``F``'s sign changes
        bound the number of critical points of the distance inside each piece: Descartes' rule of
        signs for the Bernstein basis) and each coefficient's rounding bound."""
        p = self.h.shape[1] - 1
        f = self.g0 - self.g1 @ q
        return f, (8 * (p + 1) + self.h.shape[2]) * EPS * (self.b0 + self.b1 @ np.abs(q))


def _prepare(h: FloatArray, iv: FloatArray) -> _Pieces:
    p = h.shape[1] - 1
    xyz = h[..., :-1] / h[..., -1:]
    origin, axis, extent, radius, _ = chord_cylinders(xyz)
    values = np.einsum("sj,kje->kse", _sample_matrix(p), h)
    a, w = h[..., :-1], h[..., -1]
    da, dw = np.diff(a, axis=1), np.diff(w, axis=1)
    t1, t2 = _product(p - 1, p), _product(2 * p - 1, p)
    hod = np.einsum("kid,kj,ijm->kmd", da, w, t1) - np.einsum("ki,kjd,ijm->kmd", dw, a, t1)
    habs = np.einsum("kid,kj,ijm->kmd", np.abs(da), w, t1) + np.einsum("ki,kjd,ijm->kmd", np.abs(dw), np.abs(a), t1)
    return _Pieces(h, iv, origin, axis, extent, radius, values[..., :-1] / values[..., -1:],
                   np.einsum("kid,kjd,ijm->km", hod, a, t2), np.einsum("kid,kj,ijm->kmd", hod, w, t2),
                   np.einsum("kid,kjd,ijm->km", habs, np.abs(a), t2), np.einsum("kid,kj,ijm->kmd", habs, w, t2))


def _newton(h: FloatArray, q: FloatArray, s: FloatArray, lo: FloatArray, hi: FloatArray, steps: int = 60) -> FloatArray:
    """The root of ``f(s) = C'(s) . (C(s) - q)`` in ``[lo, hi]`` where ``f(lo) < 0 < f(hi)``, for
    pieces ``h`` (m, p+1, d+1) at once: Newton's iteration (eqs. 6.3-6.4), a bisection where its
    step leaves the bracket, the bracket kept on the sign of ``f``; done within 4 ulps of [0, 1]."""
    p = h.shape[1] - 1
    stacked = np.zeros((h.shape[0], 3) + h.shape[1:])
    stacked[:, 0] = h
    stacked[:, 1, :p] = p * np.diff(h, axis=1)
    stacked[:, 2, :p - 1] = p * (p - 1) * np.diff(h, 2, axis=1)
    for _ in range(steps):
        a0, a1, a2 = np.einsum("mkj,mkje->kme", _basis3(s, p), stacked)
        w, w1, w2 = a0[:, -1:], a1[:, -1:], a2[:, -1:]
        c0 = a0[:, :-1] / w
        c1 = (a1[:, :-1] - w1 * c0) / w
        c2 = (a2[:, :-1] - 2.0 * w1 * c1 - w2 * c0) / w
        diff = c0 - q
        f = np.einsum("md,md->m", c1, diff)
        df = np.einsum("md,md->m", c2, diff) + np.einsum("md,md->m", c1, c1)
        lo, hi = np.where(f < 0, s, lo), np.where(f > 0, s, hi)
        good = df > 0
        step = s - f / np.where(good, df, 1.0)
        done = (f == 0) | (good & (np.abs(step - s) <= 4 * EPS)) | (hi - lo <= 4 * EPS)
        if np.all(done):
            return s
        inside = good & (step >= lo) & (step <= hi)
        s = np.where(done, s, np.where(inside, step, (lo + hi) / 2))
    return s


def search_curve(curve: BSplineCurve, q: FloatArray) -> tuple[float, FloatArray, float]:
    """Parameter, point and distance of the point of ``curve`` nearest the checked point ``q``."""
    top, size = _pieces(curve)
    p = curve.degree
    sample = _sample_matrix(p)
    s_grid = np.linspace(0.0, 1.0, sample.shape[0])
    scale = max(size, float(np.abs(q).max()), 1e-300)
    slack = 1e-15 * scale
    best, best_u = np.inf, curve.domain[0]
    level = top
    for _ in range(DEPTH):
        lower = cylinder_distance(level.origin, level.axis, level.extent, level.radius, q)
        keep = lower < best * (1 - RELATIVE) - slack
        if not np.all(keep):
            level, lower = level.take(keep), lower[keep]
            if lower.size == 0:
                break
        dist = np.linalg.norm(level.samples - q, axis=2)
        at = np.argmin(dist, axis=1)
        near = dist[np.arange(at.size), at]
        k = int(np.argmin(near))
        iv = level.iv
        if near[k] < best:
            best = float(near[k])
            best_u = float(iv[k, 0] + s_grid[at[k]] * (iv[k, 1] - iv[k, 0]))
        keep = lower < best * (1 - RELATIVE) - slack
        if not np.all(keep):
            level, at = level.take(keep), at[keep]
            iv = level.iv
            if at.size == 0:
                break
        f, tol = level.critical(q)
        sign = np.where(f > tol, 1, np.where(f < -tol, -1, 0))
        rows = np.arange(sign.shape[0])[:, None]
        filled = sign[rows, np.maximum.accumulate(np.where(sign != 0, np.arange(sign.shape[1]), 0), axis=1)]
        changes = np.count_nonzero(filled[:, 1:] * filled[:, :-1] < 0, axis=1)
        first, last = sign[rows[:, 0], np.argmax(sign != 0, axis=1)], filled[:, -1]
        done = changes <= 1
        inside = done & (first < 0) & (last > 0)
        if np.any(inside):
            hh, width = level.h[inside], iv[inside, 1] - iv[inside, 0]
            s = _newton(hh, q, s_grid[at[inside]], np.zeros(width.size), np.ones(width.size))
            a = np.einsum("mj,mje->me", _bernstein(s, p), hh)
            found = np.linalg.norm(a[:, :-1] / a[:, -1:] - q, axis=1)
            k = int(np.argmin(found))
            if found[k] < best:
                best = float(found[k])
                u0, u1 = iv[inside][k]
                best_u = float(np.clip(u0 + s[k] * (u1 - u0), u0, u1))
        if np.all(done) or at.size > MAX_PIECES:
            break
        h, iv = level.h[~done], iv[~done]
        left, right = split_halves(h)
        mid = iv.mean(axis=1)
        level = _prepare(np.concatenate([left, right]),
                         np.concatenate([np.column_stack([iv[:, 0], mid]), np.column_stack([mid, iv[:, 1]])]))
    point = curve.evaluate([best_u])[0]
    return best_u, point, float(np.linalg.norm(point - q))
