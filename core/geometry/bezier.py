"""Bézier curves and surfaces: Bernstein polynomials and de Casteljau's algorithm (seed 002),
and de Boor's algorithm for the construction points of a B-spline at one parameter.

``C(u) = sum_i B_i,n(u) P_i`` with ``B_i,n(u) = n! / (i! (n-i)!) u^i (1-u)^(n-i)``, ``u`` in [0, 1].
Rational forms work in homogeneous coordinates and project the result.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import SplineError

from .validation import check_points, check_weights

FloatArray = NDArray[np.float64]


def bernstein(degree: int, params: ArrayLike) -> FloatArray:
    """Matrix (m, degree+1) of Bernstein polynomials ``B_i,n(u)`` (The NURBS Book A1.2, vectorised).

    Built by the triangular recurrence ``B_i,k = (1-u) B_i,k-1 + u B_i-1,k-1``, which is stable
    on [0, 1] (no large binomials times tiny powers).
    """
    n = int(degree)
    if n < 0:
        raise SplineError(f"degree: must be >= 0, got {degree}")
    u = np.atleast_1d(np.asarray(params, dtype=float))
    b = np.zeros((u.size, n + 1))
    b[:, 0] = 1.0
    v = 1.0 - u
    for k in range(1, n + 1):
        saved = np.zeros(u.size)
        for i in range(k):
            temp = b[:, i].copy()
            b[:, i] = saved + v * temp
            saved = u * temp
        b[:, k] = saved
    return b


def _homogeneous(points: FloatArray, weights: FloatArray | None) -> FloatArray:
    if weights is None:
        return points
    return np.concatenate([points * weights[..., None], weights[..., None]], axis=-1)


def _project(values: FloatArray, rational: bool) -> FloatArray:
    return values[..., :-1] / values[..., -1:] if rational else values


def bezier_curve(points: ArrayLike, params: ArrayLike, weights: ArrayLike | None = None) -> FloatArray:
    """Points (m, d) of the (rational) Bézier curve of ``points`` at ``params`` in [0, 1]."""
    ctrl = check_points(points, ndim=2)
    w = None if weights is None else check_weights(weights, (ctrl.shape[0],))
    values = bernstein(ctrl.shape[0] - 1, params) @ _homogeneous(ctrl, w)
    return _project(values, w is not None)


def bezier_surface(net: ArrayLike, u: ArrayLike, v: ArrayLike,
                   weights: ArrayLike | None = None) -> FloatArray:
    """Grid (len(u), len(v), 3) of the (rational) tensor-product Bézier patch of ``net``."""
    ctrl = check_points(net, ndim=3, name="control_net", dims=(3,))
    w = None if weights is None else check_weights(weights, ctrl.shape[:2])
    bu = bernstein(ctrl.shape[0] - 1, u)
    bv = bernstein(ctrl.shape[1] - 1, v)
    values = np.einsum("ai,ijd,bj->abd", bu, _homogeneous(ctrl, w), bv, optimize=True)
    return _project(values, w is not None)


def de_casteljau(points: ArrayLike, t: float, weights: ArrayLike | None = None) -> list[FloatArray]:
    """All levels of de Casteljau's algorithm at ``t``: ``levels[0]`` are the control points,
    ``levels[r][i] = (1-t) levels[r-1][i] + t levels[r-1][i+1]``, ``levels[-1][0]`` is C(t).

    For a rational curve the interpolation runs in homogeneous space and each level is
    projected (these are the points the editor draws)."""
    ctrl = check_points(points, ndim=2)
    w = None if weights is None else check_weights(weights, (ctrl.shape[0],))
    level = _homogeneous(ctrl, w)
    levels = [level]
    while level.shape[0] > 1:
        level = (1.0 - t) * level[:-1] + t * level[1:]
        levels.append(level)
    return [_project(lv, w is not None) for lv in levels]


def de_boor(curve: "object", t: float) -> list[FloatArray]:
    """Levels of de Boor's algorithm at ``t`` for a :class:`~core.geometry.curve.BSplineCurve`.

    ``levels[0]`` are the p+1 control points of the span holding ``t``; level ``r`` has
    ``p + 1 - r`` points ``d_j^r = (1 - a) d_{j-1}^(r-1) + a d_j^(r-1)`` with
    ``a = (t - t_j) / (t_{j+p+1-r} - t_j)`` (The NURBS Book eq. 5.x / A5.1 specialised to
    evaluation); ``levels[-1][0]`` is C(t).
    """
    from .curve import BSplineCurve

    if not isinstance(curve, BSplineCurve):
        raise SplineError("curve: must be a BSplineCurve")
    u = curve.parameters([t])
    p = curve.degree
    knots = curve.knots
    span = int(curve.direction.spans(u)[0])
    rational = curve.is_rational
    source = curve.homogeneous_points() if rational else curve.wrapped_control_points
    level = source[span - p: span + 1].copy()
    levels = [level]
    x = float(u[0])
    for r in range(1, p + 1):
        j = np.arange(span - p + r, span + 1)
        denom = knots[j + p + 1 - r] - knots[j]
        alpha = np.where(denom > 0, (x - knots[j]) / np.where(denom > 0, denom, 1.0), 0.0)
        level = (1.0 - alpha)[:, None] * level[:-1] + alpha[:, None] * level[1:]
        levels.append(level)
    return [_project(lv, rational) for lv in levels]
