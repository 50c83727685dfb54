"""Tensor-product B-spline / NURBS surfaces as immutable values.

``S(u, v) = sum_ij N_i,p(u) N_j,q(v) w_ij P_ij / sum_ij N_i,p(u) N_j,q(v) w_ij``. Each direction
follows the curve conventions of :mod:`core.geometry.curve` (n + p + 1 knots, modes open / clamped / closed,
closed directions wrap the net by the degree). The first index of the control net is ``u``.
"""
from __future__ import annotations

from math import comb

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.analysis.singular import blended_normals, collapsed_ends, has_degenerate_points, unit_normals
from core.errors import ControlPointError

from .basis import LocalBasis, banded_product
from .direction import Direction
from .validation import (
    as_float_array,
    check_count,
    check_magnitude,
    check_order,
    check_points,
    check_weights,
    replaced_point,
    wrap_rows,
)
from .validation import split_pair as _pair

FloatArray = NDArray[np.float64]


class BSplineSurface:
    """A B-spline / NURBS tensor-product surface in 3-D.

    Parameters
    ----------
    control_net : (nu, nv, 3) array; the first index runs along u
    degree : int or (p, q)
    knots : (U, V) full knot vectors, either may be None (generated), or None
    weights : (nu, nv) positive weights, or None
    mode : one mode or a pair (mode_u, mode_v)
    """

    __slots__ = ("_net", "_weights", "_u", "_v", "_homogeneous")

    def __init__(self, control_net: ArrayLike, degree: object = 3,
                 knots: tuple[ArrayLike | None, ArrayLike | None] | None = None,
                 weights: ArrayLike | None = None, mode: object = "clamped") -> None:
        self._net = check_points(control_net, ndim=3, name="control_net", dims=(3,))
        nu, nv = self._net.shape[:2]
        pu, pv = _pair(degree, "degree")
        mu, mv = _pair(mode, "mode")
        ku, kv = (None, None) if knots is None else _pair(knots, "knots")
        self._u = Direction(nu, pu, mu, ku, "u")
        self._v = Direction(nv, pv, mv, kv, "v")
        check_count(nu, self._u.degree, "control_net (u direction)")
        check_count(nv, self._v.degree, "control_net (v direction)")
        self._weights = check_weights(weights, (nu, nv))
        check_magnitude(self._net, self._weights, "control_net")
        self._homogeneous: FloatArray | None = None

    # ----------------------------------------------------------------- properties
    @property
    def control_net(self) -> FloatArray:
        return self._net

    @property
    def control_points(self) -> FloatArray:
        return self._net

    @property
    def weights(self) -> FloatArray:
        return self._weights

    @property
    def degree(self) -> tuple[int, int]:
        return self._u.degree, self._v.degree

    @property
    def mode(self) -> tuple[str, str]:
        return self._u.mode, self._v.mode

    @property
    def knots(self) -> tuple[FloatArray, FloatArray]:
        return self._u.knots, self._v.knots

    @property
    def knots_generated(self) -> tuple[bool, bool]:
        return self._u.generated, self._v.generated

    @property
    def domain(self) -> tuple[tuple[float, float], tuple[float, float]]:
        return self._u.domain, self._v.domain

    @property
    def directions(self) -> tuple[Direction, Direction]:
        return self._u, self._v

    @property
    def is_rational(self) -> bool:
        return bool(np.any(self._weights != self._weights.flat[0]))

    def _wrap(self, array: FloatArray) -> FloatArray:
        if self._u.mode == "closed":
            array = wrap_rows(array, self._u.degree, axis=0)
        if self._v.mode == "closed":
            array = wrap_rows(array, self._v.degree, axis=1)
        return array

    @property
    def wrapped_control_net(self) -> FloatArray:
        return self._wrap(self._net)

    @property
    def wrapped_weights(self) -> FloatArray:
        return self._wrap(self._weights)

    def homogeneous_net(self) -> FloatArray:
        """Wrapped net in homogeneous form (nu, nv, 4): ``(w P, w)``; plain net if non-rational."""
        if self._homogeneous is None:
            if self.is_rational:
                w = self.wrapped_weights[..., None]
                self._homogeneous = np.concatenate([self.wrapped_control_net * w, w], axis=2)
            else:
                self._homogeneous = np.ascontiguousarray(self.wrapped_control_net)
        return self._homogeneous

    # ----------------------------------------------------------------- evaluation
    def evaluate(self, u: ArrayLike, v: ArrayLike) -> FloatArray:
        """Points on the tensor grid ``u x v``: (len(u), len(v), 3)."""
        uu = self._u.parameters(u, "u")
        vv = self._v.parameters(v, "v")
        if uu.size == 0 or vv.size == 0:
            return np.zeros((uu.size, vv.size, 3))
        values = banded_grid_product(self._u.local(uu), self.homogeneous_net(), self._v.local(vv))
        if self.is_rational:
            return values[..., :3] / values[..., 3:]
        return values

    def derivatives(self, u: ArrayLike, v: ArrayLike, order: int = 1) -> FloatArray:
        """Partial derivatives (order+1, order+1, len(u), len(v), 3), zero where k + l > order.

        ``[k, l]`` is d^(k+l) S / du^k dv^l; rational surfaces use The NURBS Book A4.4.
        """
        order = check_order(order)
        bu = self._u.dense_basis(self._u.parameters(u, "u"), order)
        bv = self._v.dense_basis(self._v.parameters(v, "v"), order)
        net = self.homogeneous_net()
        dim = net.shape[2]
        raw = np.zeros((order + 1, order + 1, bu.shape[1], bv.shape[1], dim))
        for k in range(order + 1):
            for l in range(order + 1 - k):
                raw[k, l] = grid_product(bu[k], net, bv[l])
        if not self.is_rational:
            return raw
        return rational_surface_derivatives(raw, order)

    def normals(self, u: ArrayLike, v: ArrayLike) -> FloatArray:
        """Unit normals ``S_u x S_v / |S_u x S_v|`` on the grid (len(u), len(v), 3).

        Where a partial vanishes (a pole, a collapsed edge) the normal is its limit from inside
        the domain (:mod:`core.analysis.singular`); NaN where no limit exists.
        """
        uu = self._u.parameters(u, "u")
        vv = self._v.parameters(v, "v")
        d = self.derivatives(uu, vv, 1)
        if not has_degenerate_points(self, d, uu, vv) and not collapsed_ends(self):
            return unit_normals(self, uu, vv, d)
        return blended_normals(self, uu, vv, self.derivatives(uu, vv, 2))

    # ----------------------------------------------------------------- new values
    def _replace(self, **changes: object) -> "BSplineSurface":
        u, v = self._u, self._v
        args: dict[str, object] = dict(
            control_net=self._net, degree=(u.degree, v.degree),
            knots=(None if u.generated else u.knots, None if v.generated else v.knots),
            weights=self._weights, mode=(u.mode, v.mode))
        args.update(changes)
        return BSplineSurface(**args)  # type: ignore[arg-type]

    def with_control_net(self, net: ArrayLike) -> "BSplineSurface":
        net = as_float_array(net, "control_net", ControlPointError)
        weights = self._weights if net.shape[:2] == self._net.shape[:2] else None
        return self._replace(control_net=net, weights=weights)

    def with_point(self, index: tuple[int, int], point: ArrayLike) -> "BSplineSurface":
        return self._replace(control_net=replaced_point(self._net, index, point, "control_net"))

    def with_weights(self, weights: ArrayLike | None) -> "BSplineSurface":
        return self._replace(weights=weights)

    def with_knots(self, knots: tuple[ArrayLike | None, ArrayLike | None]) -> "BSplineSurface":
        return self._replace(knots=knots)

    def with_degree(self, degree: object) -> "BSplineSurface":
        """New degrees; knots are regenerated in the directions whose degree changed."""
        pu, pv = _pair(degree, "degree")
        ku = None if pu != self._u.degree or self._u.generated else self._u.knots
        kv = None if pv != self._v.degree or self._v.generated else self._v.knots
        return self._replace(degree=(pu, pv), knots=(ku, kv))

    def with_mode(self, mode: object) -> "BSplineSurface":
        """New modes; knots are regenerated in the directions whose mode changed."""
        mu, mv = _pair(mode, "mode")
        ku = None if mu != self._u.mode or self._u.generated else self._u.knots
        kv = None if mv != self._v.mode or self._v.generated else self._v.knots
        return self._replace(mode=(mu, mv), knots=(ku, kv))

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BSplineSurface):
            return NotImplemented
        return (self._u.same_as(other._u) and self._v.same_as(other._v)
                and np.array_equal(self._net, other._net)
                and np.array_equal(self._weights, other._weights))

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        kind = "NURBS" if self.is_rational else "B-spline"
        return (f"BSplineSurface({kind}, degree={self.degree}, mode={self.mode}, "
                f"net={self._net.shape[0]}x{self._net.shape[1]})")


def grid_product(bu: FloatArray, net: FloatArray, bv: FloatArray) -> FloatArray:
    """``sum_ij bu[a, i] net[i, j, :] bv[b, j]`` as a contiguous (mu, mv, D) array.

    The small contraction over ``v`` runs first (nu x mv x D); the large one over ``u`` is then a
    single matrix product whose output already has the (mu, mv, D) layout, so no transposing
    copy of the big grid is needed.
    """
    mv, dim = bv.shape[0], net.shape[2]
    return (bu @ _contract_v(net, bv)).reshape(bu.shape[0], mv, dim)


def _contract_v(net: FloatArray, bv: FloatArray) -> FloatArray:
    """``sum_j net[i, j, :] bv[b, j]`` laid out as (nu, mv * D), by one matrix product."""
    nu, nv, dim = net.shape
    product = bv @ net.transpose(1, 0, 2).reshape(nv, nu * dim)          # (mv, nu * D)
    return _v_major(product, nu, dim)


def _v_major(product: FloatArray, nu: int, dim: int) -> FloatArray:
    """(mv, nu * D) laid out (v, u, D) as a contiguous (nu, mv * D) array."""
    mv = product.shape[0]
    # numpy copies a transposed (mv, nu, D) array D values at a time; as (mv, nu) records of D
    # values the same transpose is one 2-D copy, about twice as fast
    records = np.ascontiguousarray(product).view(np.dtype((np.void, dim * product.itemsize)))
    return np.ascontiguousarray(records.T).view(product.dtype).reshape(nu, mv * dim)


def banded_grid_product(u: LocalBasis, net: FloatArray, v: LocalBasis) -> FloatArray:
    """:func:`grid_product` with both bases in local form (spans, p+1 values per row, degree).

    Each contraction is :func:`~core.geometry.basis.banded_product`: p+1 instead of n terms per
    sample where the parameters are sorted (local support), the small one over ``v`` first.
    """
    nu, nv, dim = net.shape
    (su, bu, p), (sv, bv, q) = u, v
    half = banded_product(bv, sv, q, nv, net.transpose(1, 0, 2).reshape(nv, nu * dim))
    out = banded_product(bu, su, p, nu, _v_major(half, nu, dim))
    return out.reshape(su.shape[0], sv.shape[0], dim)


def rational_surface_derivatives(raw: FloatArray, order: int) -> FloatArray:
    """Derivatives of ``A / w`` from homogeneous partials ``raw`` (The NURBS Book A4.4)."""
    a, w = raw[..., :3], raw[..., 3:]
    out = np.zeros_like(a)
    for k in range(order + 1):
        for l in range(order + 1 - k):
            value = a[k, l].copy()
            for i in range(k + 1):
                for j in range(l + 1):
                    if i or j:
                        value -= comb(k, i) * comb(l, j) * w[i, j] * out[k - i, l - j]
            out[k, l] = value / w[0, 0]
    return out
