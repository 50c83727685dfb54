"""B-spline, NURBS and (as a special case) Bézier curves as immutable values.

Conventions
-----------
* ``n`` control points, degree ``p``, ``n + p + 1`` knots (The NURBS Book); domain ``[t_p, t_n]``.
* Interior knots take the right limit; the domain end takes the left limit of the last span.
  Cox-de Boor's 0/0 is taken as 0.
* Generated knots put the domain at [0, 1] (see :func:`core.geometry.knots.generate_knots`).
* ``mode="closed"`` wraps the ``n`` user points by ``p`` (``P_0..P_{n-1}, P_0..P_{p-1}``, weights
  alike) on uniform knots, so the curve closes with C^(p-1) continuity at the seam. Parameters of
  a closed curve outside its domain are wrapped by the period; for other modes they are refused.
* Rational curves are evaluated in homogeneous coordinates ``(w x, w y, [w z,] w)``.
"""
from __future__ import annotations

from math import comb
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ControlPointError

from .differences import derivative_points, difference_derivatives
from .direction import Direction
from .knots import check_degree, check_mode
from .piecewise import SpanBasis, horner, is_sorted, positions_of, rounding_bounds
from .rational import rational_basis_derivatives, unstable_spans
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

FloatArray = NDArray[np.float64]

#: a curve evaluated at fewer parameters than 1/FEW_SHARE of its spans, before its power
#: coefficients exist, is evaluated from its basis functions (:meth:`BSplineCurve._few`)
FEW_SHARE = 8

#: the largest rounding error the power-basis path may make, relative to the largest value of
#: that order among the parameters asked; spans that could exceed it are evaluated by A3.4
PRECISION = 1e-13


class BSplineCurve:
    """A B-spline / NURBS curve in 2-D or 3-D.

    Parameters
    ----------
    control_points : (n, d) array, d = 2 or 3
    degree : int, 1..10
    knots : full knot vector of ``n + p + 1`` entries (``n + 2p + 1`` when closed), or None to
        generate one for the mode
    weights : (n,) positive weights, or None for a non-rational curve
    mode : "open", "clamped" or "closed"

    Examples
    --------
    >>> c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], degree=3)
    >>> c.evaluate([0.0, 1.0]).tolist()
    [[0.0, 0.0], [4.0, 0.0]]
    """

    __slots__ = ("_points", "_weights", "_dir", "_homogeneous", "_coeffs", "_unstable", "_derivative_coeffs",
                 "_rounding")

    def __init__(self, control_points: ArrayLike, degree: int = 3, knots: ArrayLike | None = None,
                 weights: ArrayLike | None = None, mode: str = "clamped") -> None:
        check_mode(mode)
        p = check_degree(degree)
        self._points = check_points(control_points, ndim=2)
        n = self._points.shape[0]
        check_count(n, p, "control_points")
        self._weights = check_weights(weights, (n,))
        check_magnitude(self._points, self._weights)
        self._dir = Direction(n, p, mode, knots)
        self._homogeneous: FloatArray | None = None
        self._coeffs: FloatArray | None = None
        self._unstable: NDArray[np.bool_] | None = None
        self._derivative_coeffs: dict[int, FloatArray] = {}
        self._rounding: dict[int, FloatArray] = {}

    # ----------------------------------------------------------------- properties
    @property
    def control_points(self) -> FloatArray:
        """The user's control points (n, d); for a closed curve without the wrapped copies."""
        return self._points

    @property
    def weights(self) -> FloatArray:
        """Weights of the user's control points (n,); all ones for a non-rational curve."""
        return self._weights

    @property
    def degree(self) -> int:
        return self._dir.degree

    @property
    def mode(self) -> str:
        return self._dir.mode

    @property
    def knots(self) -> FloatArray:
        """The full knot vector (of the wrapped points when closed)."""
        return self._dir.knots

    @property
    def knots_generated(self) -> bool:
        """True when the knots were generated for the mode rather than given."""
        return self._dir.generated

    @property
    def direction(self) -> Direction:
        """Degree, mode and knots of the curve's single parametric direction."""
        return self._dir

    @property
    def dimension(self) -> int:
        return int(self._points.shape[1])

    @property
    def is_rational(self) -> bool:
        return bool(np.any(self._weights != self._weights[0]))

    @property
    def wrapped_control_points(self) -> FloatArray:
        """The points the basis acts on: the user points, plus the first p again when closed."""
        if self.mode == "closed":
            return wrap_rows(self._points, self.degree)
        return self._points

    @property
    def wrapped_weights(self) -> FloatArray:
        if self.mode == "closed":
            return wrap_rows(self._weights, self.degree)
        return self._weights

    @property
    def stored_count(self) -> int:
        """Number of basis functions (= wrapped control points)."""
        return self._dir.stored_count

    @property
    def domain(self) -> tuple[float, float]:
        """``(t_p, t_n)``."""
        return self._dir.domain

    @property
    def span_basis(self) -> SpanBasis:
        """Power-basis form of the basis functions on every span (computed once per knots)."""
        return span_basis_for(self._dir)

    # ----------------------------------------------------------------- evaluation
    def homogeneous_points(self) -> FloatArray:
        """Wrapped control points in homogeneous form (n, d+1): ``(w P, w)``."""
        if self._homogeneous is None:
            w = self.wrapped_weights
            self._homogeneous = np.hstack([self.wrapped_control_points * w[:, None], w[:, None]])
        return self._homogeneous

    def parameters(self, params: ArrayLike) -> FloatArray:
        """Validated parameters: in the domain, or wrapped by the period for a closed curve."""
        return self._dir.parameters(params)

    def _power_coefficients(self) -> FloatArray:
        if self._coeffs is None:
            source = self.homogeneous_points() if self.is_rational else self.wrapped_control_points
            self._coeffs = self.span_basis.coefficients(source)
        return self._coeffs

    def _few(self, u: FloatArray) -> bool:
        """Whether ``u`` are too few for the power basis to pay: a curve made by a drag has no
        power coefficients yet, and converting a 1000-span curve for one point costs 0.6 ms,
        against 30 us for the p + 1 basis functions at each parameter."""
        return self._coeffs is None and u.shape[0] * FEW_SHARE < self._dir.stored_count - self.degree

    def _from_basis(self, u: FloatArray, order: int, ordered: bool) -> FloatArray:
        """Points and derivatives from the basis functions at ``u``: differenced control points
        (A3.3 / A3.4, :func:`~core.geometry.differences.difference_derivatives`), with A4.2
        around the point for a rational curve (:func:`~core.geometry.rational.rational_basis_derivatives`)."""
        if self.is_rational:
            out = rational_basis_derivatives(self.knots, self.degree, self._dir.spans(u), u,
                                             self.wrapped_control_points, self.wrapped_weights, order)
        else:
            out = difference_derivatives(self.knots, self.degree, self._dir.spans(u), u,
                                         self.wrapped_control_points, order)
        self._snap_clamped_ends(u, ordered, out[0])
        return out

    def evaluate(self, params: ArrayLike) -> FloatArray:
        """Points on the curve, (m, d), for m parameters (one vectorised pass)."""
        u = self.parameters(params)
        ordered = is_sorted(u)
        if self._few(u):
            return self._from_basis(u, 0, ordered)[0]
        if self.is_rational:
            return self._rational(u, 0, ordered)[0]
        points = horner(self._power_coefficients(), self.span_basis, u, sorted_params=ordered)
        self._snap_clamped_ends(u, ordered, points)
        return points

    def derivatives(self, params: ArrayLike, order: int = 1) -> FloatArray:
        """Points and derivatives (order+1, m, d): ``[k]`` is d^k C / du^k (exact for NURBS).

        Rational derivatives follow the quotient (Leibniz) rule of seed 000, The NURBS Book A4.2:
        ``C^(k) = (A^(k) - sum_{i=1..k} binom(k, i) w^(i) C^(k-i)) / w``; on spans whose weights
        spread too far for the power basis, in the stable form of :mod:`core.geometry.rational`.
        """
        order = check_order(order)
        u = self.parameters(params)
        ordered = is_sorted(u)
        if self._few(u):
            return self._from_basis(u, int(order), ordered)
        if self.is_rational:
            return self._rational(u, int(order), ordered)
        out = self._homogeneous_derivatives(u, int(order), ordered)
        self._snap_clamped_ends(u, ordered, out[0])
        return out

    def _derivative_power_coefficients(self, order: int) -> FloatArray:
        """Per-span power coefficients of the ``order``-th derivative curve, converted from its
        own control points (A3.3, :func:`~core.geometry.differences.derivative_points`) rather
        than differentiated from the curve's: the ``k``-th coefficient of a span of length ``h``
        carries ``h^k``, so the curve's own coefficients lose ``eps |C| / h^k`` of ``C^(k)``
        on a short span, and these lose only ``eps |C^(k)|``. Each span's rounding bound
        (:func:`~core.geometry.piecewise.rounding_bounds`) is kept beside them."""
        coeffs = self._derivative_coeffs.get(order)
        if coeffs is None:
            p, t = self.degree, self.knots
            source = self.homogeneous_points() if self.is_rational else self.wrapped_control_points
            if order == 0:
                basis, points, coeffs = self.span_basis, source, self._power_coefficients()
            elif order > p:
                coeffs = np.zeros((self.span_basis.spans.size, 1, source.shape[1]))
            else:
                points = derivative_points(t, p, source, order)
                basis = _span_basis(t[order:t.size - order], p - order, points.shape[0])
                coeffs = basis.coefficients(points)
            self._derivative_coeffs[order] = coeffs
            self._rounding[order] = (np.zeros(coeffs.shape[0]) if order > p
                                     else rounding_bounds(basis, points, coeffs))
        return coeffs

    def _homogeneous_derivatives(self, u: FloatArray, order: int, ordered: bool) -> FloatArray:
        """Horner on each order's power coefficients; the parameters of spans where that is
        not within ``PRECISION`` of the largest value of an order asked (a short span whose
        values vary by far more than the values asked) are redone by A3.4
        (:func:`~core.geometry.differences.difference_derivatives`)."""
        basis = self.span_basis
        # one (order+1, D, m) buffer the sorted path writes into, returned as (order+1, m, D)
        dim = self._power_coefficients().shape[2]
        buffer = np.empty((order + 1, dim, u.shape[0]))
        result = buffer.transpose(0, 2, 1)
        located = basis.locate(u)
        redo = np.zeros(u.shape[0], bool)
        for k in range(order + 1):
            values = horner(self._derivative_power_coefficients(k), basis, u, sorted_params=ordered,
                            into=buffer[k])
            if not np.shares_memory(values, buffer):
                result[k] = values                       # the gather path made its own array
            largest = float(np.abs(result[k]).max()) if u.size else 0.0
            redo |= self._rounding[k][located] > PRECISION * largest
        if np.any(redo):
            at = np.flatnonzero(redo)
            source = self.homogeneous_points() if self.is_rational else self.wrapped_control_points
            result[:, at] = difference_derivatives(self.knots, self.degree, basis.spans[located[at]], u[at],
                                                   source, order)
        return result

    def _rational(self, u: FloatArray, order: int, ordered: bool) -> FloatArray:
        """NURBS derivatives: the power-basis fast path, redone from the basis functions on the
        spans whose weights spread too far for it (:mod:`core.geometry.rational`); clamped ends are the
        end control points exactly."""
        if self._unstable is None:
            self._unstable = unstable_spans(self.span_basis.spans, self.degree, self.wrapped_weights)
        # on unstable spans the fast path's weight may round to 0 (weights 1e-12 beside 1e12):
        # its 0/0 and x/0 are overwritten below, so they are not the caller's warnings
        quiet: Literal["ignore"] | None = "ignore" if np.any(self._unstable) else None   # None: unchanged
        with np.errstate(divide=quiet, invalid=quiet, over=quiet):
            if order == 0:
                out = horner(self._power_coefficients(), self.span_basis, u, project=True,
                             sorted_params=ordered)[None]
            else:
                out = rational_derivatives(self._homogeneous_derivatives(u, order, ordered))
        if np.any(self._unstable):
            self._redo_unstable(u, out, self._unstable)
        self._snap_clamped_ends(u, ordered, out[0])
        return out

    def _redo_unstable(self, u: FloatArray, out: FloatArray, unstable: NDArray[np.bool_]) -> None:
        basis = self.span_basis
        located = basis.locate(u)
        redo = np.flatnonzero(unstable[located])
        if redo.size:
            out[:, redo] = rational_basis_derivatives(
                self.knots, self.degree, basis.spans[located[redo]], u[redo],
                self.wrapped_control_points, self.wrapped_weights, out.shape[0] - 1)

    def _snap_clamped_ends(self, u: FloatArray, ordered: bool, points: FloatArray) -> None:
        """A clamped end is the end control point (Horner and the divide ``w P / w`` may miss it
        by an ulp)."""
        t, p = self.knots, self.degree
        ends = ((t[p], t[0] == t[p], 0), (t[-p - 1], t[-1] == t[-p - 1], -1))
        for value, clamped, index in ends:
            if clamped:
                points[positions_of(u, value, ordered)] = self.wrapped_control_points[index]

    # ----------------------------------------------------------------- new values
    def _replace(self, **changes: object) -> "BSplineCurve":
        args = dict(control_points=self._points, degree=self.degree,
                    knots=None if self.knots_generated else self.knots,
                    weights=self._weights, mode=self.mode)
        args.update(changes)
        return BSplineCurve(**args)  # type: ignore[arg-type]

    def with_control_points(self, points: ArrayLike) -> "BSplineCurve":
        """Same curve with new points; a new count keeps generated knots generated."""
        points = as_float_array(points, "control_points", ControlPointError)
        same = points.shape[:1] == self._points.shape[:1]
        weights = self._weights if same else None
        return self._replace(control_points=points, weights=weights)

    def with_point(self, index: int, point: ArrayLike) -> "BSplineCurve":
        return self._replace(control_points=replaced_point(self._points, index, point))

    def with_weights(self, weights: ArrayLike | None) -> "BSplineCurve":
        return self._replace(weights=weights)

    def with_knots(self, knots: ArrayLike | None) -> "BSplineCurve":
        """Same points with the given full knot vector (None: generated for the mode)."""
        return self._replace(knots=knots)

    def with_degree(self, degree: int) -> "BSplineCurve":
        """Same points at another degree; the knots are generated anew for the mode."""
        return self._replace(degree=degree, knots=None)

    def with_mode(self, mode: str) -> "BSplineCurve":
        """Same points in another mode; the knots are generated anew for it."""
        return self._replace(mode=mode, knots=None)

    # ----------------------------------------------------------------- value semantics
    def __eq__(self, other: object) -> bool:
        if not isinstance(other, BSplineCurve):
            return NotImplemented
        return (self._dir.same_as(other._dir)
                and np.array_equal(self._points, other._points)
                and np.array_equal(self._weights, other._weights))

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        kind = "NURBS" if self.is_rational else "B-spline"
        return (f"BSplineCurve({kind}, degree={self.degree}, mode={self.mode!r}, "
                f"n={self._points.shape[0]}, d={self.dimension}, domain={self.domain})")


_SPAN_BASES: dict[tuple[bytes, int], SpanBasis] = {}


def _span_basis(knots: FloatArray, degree: int, n: int) -> SpanBasis:
    """Shared :class:`SpanBasis` for a knot vector and degree (a small cache: a dragged curve
    keeps its knots, so every new curve value reuses the conversion). Derivative curves use it
    too, with their lower degree (0 included) and knots of multiplicity up to ``degree + 1``."""
    key = (knots.tobytes(), degree)
    basis = _SPAN_BASES.get(key)
    if basis is None:
        if len(_SPAN_BASES) > 64:
            _SPAN_BASES.clear()
        basis = _SPAN_BASES[key] = SpanBasis(knots, degree, n)
    return basis


def span_basis_for(direction: Direction) -> SpanBasis:
    """Shared :class:`SpanBasis` of a direction (see :func:`_span_basis`)."""
    return _span_basis(direction.knots, direction.degree, direction.stored_count)


def rational_derivatives(raw: FloatArray) -> FloatArray:
    """Derivatives of ``A / w`` from homogeneous derivatives ``raw`` (K+1, ..., d+1) (A4.2)."""
    order = raw.shape[0] - 1
    a, w = raw[..., :-1], raw[..., -1:]
    out = np.empty_like(a)
    for k in range(order + 1):
        value = a[k].copy()
        for i in range(1, k + 1):
            value -= comb(k, i) * w[i] * out[k - i]
        out[k] = value / w[0]
    return out
