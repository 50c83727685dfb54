"""Dragging a point ON a curve or surface: the least change of the control points that puts it there.

Fowler & Bartels (1993), "Constraint-based curve manipulation", and The NURBS Book §11.5
(constraint-based curve and surface shaping; §11.2 moves one control point instead). With the
weights and knots kept, a point of the curve is linear in the control points,
``C(t) = sum_i R_i(t) P_i``, with the rational basis functions ``R_i`` (``R_i = N_i`` when the
weights are equal). Asking ``C(t) = target`` is one linear constraint per coordinate,
``r . dP = d`` with ``d = target - C(t)``; its minimal-norm solution (the pseudo-inverse's) is
``dP_i = R_i(t) d / sum_j R_j(t)^2``. Only the points whose basis function is non-zero at ``t``
move (local support, at most p + 1 of them), which :func:`curve_point_support` reports for the
editor's overlay. Because the weights are kept the constraint stays linear, so a NURBS curve is
moved exactly too.

A closed curve's wrapped copies are folded onto the user points they repeat, so the seam stays
closed. Surfaces are the same with ``R_ij(u, v)`` (Eq. 4.12) and the net's points.
"""
from __future__ import annotations

from typing import cast

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ControlPointError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.surface import BSplineSurface
from core.ops.maps import user_basis

FloatArray = NDArray[np.float64]
_REFINEMENTS = 2


class ConstraintError(SplineError):
    """Point constraints that no change of the control points can meet (e.g. two different
    targets at one parameter)."""


def check_target(target: ArrayLike, dimension: int, name: str = "target") -> FloatArray:
    """A finite point of the object's dimension; a 3-D target for a 2-D curve must have z = 0."""
    try:
        t = np.asarray(target, dtype=float)
    except (TypeError, ValueError):
        raise ControlPointError(f"{name}: must be a point of numbers, got {target!r}") from None
    if t.shape[-1:] == (3,) and dimension == 2:
        if np.any(t[..., 2] != 0):
            raise ControlPointError(f"{name}: a 2-D curve's target must have z = 0, got {t.tolist()}")
        t = t[..., :2]
    if t.shape[-1:] != (dimension,):
        raise ControlPointError(f"{name}: must have {dimension} coordinates, got shape {t.shape}")
    if not np.all(np.isfinite(t)):
        raise ControlPointError(f"{name}: must be finite, got {t.tolist()}")
    return t


def direction_basis(direction: Direction, params: ArrayLike, name: str = "t") -> FloatArray:
    """Dense (m, n_user) B-spline basis values on the user points (closed wraps folded)."""
    u = direction.parameters(np.atleast_1d(np.asarray(params, dtype=float)), name)
    return np.asarray(user_basis(direction, u).toarray())


def curve_basis(curve: BSplineCurve, params: ArrayLike) -> FloatArray:
    """Rows ``R_i(t)`` (m, n) with ``C(t) = R @ control_points`` (NURBS Book Eq. 4.2)."""
    b = direction_basis(curve.direction, params)
    if not curve.is_rational:
        return b
    weighted = b * curve.weights
    return weighted / weighted.sum(axis=1, keepdims=True)


def surface_basis(surface: BSplineSurface, u: float, v: float) -> FloatArray:
    """``R_ij(u, v)`` (nu, nv) with ``S(u, v) = sum R_ij P_ij`` (Eq. 4.12)."""
    du, dv = surface.directions
    product = np.outer(direction_basis(du, [u], "u")[0], direction_basis(dv, [v], "v")[0])
    if not surface.is_rational:
        return product
    weighted = product * surface.weights
    return weighted / weighted.sum()


def minimal_change(rows: FloatArray, residual: FloatArray) -> FloatArray:
    """Minimal-norm ``dP`` (n, d) with ``rows @ dP = residual`` (m constraints); refused when
    the constraints contradict each other."""
    if rows.shape[0] == 1:
        r = rows[0]
        return np.outer(r / float(r @ r), residual[0])
    change, *_ = np.linalg.lstsq(rows, residual, rcond=None)
    miss = float(np.abs(rows @ change - residual).max(initial=0.0))
    if miss > 1e-9 * max(1.0, float(np.abs(residual).max(initial=0.0))):
        raise ConstraintError(f"targets: the constraints contradict each other (they miss by {miss:.3g}); "
                              "two targets at one parameter, or more targets than the span has points")
    return cast(FloatArray, change)         # lstsq of float64 arrays is float64


def move_curve_points(curve: BSplineCurve, params: ArrayLike, targets: ArrayLike) -> BSplineCurve:
    """The curve with the least (Frobenius-norm) change of its control points that makes
    ``C(params[k]) = targets[k]`` for every k; weights, knots, degree and mode kept."""
    t = np.atleast_1d(np.asarray(params, dtype=float))
    goal = check_target(targets, curve.dimension, "targets").reshape(-1, curve.dimension)
    if goal.shape[0] != t.shape[0]:
        raise ConstraintError(f"targets: need one target per parameter ({t.shape[0]}), got {goal.shape[0]}")
    rows = curve_basis(curve, t)
    t = curve.parameters(t)
    moved = curve
    for _ in range(1 + _REFINEMENTS):                # a second pass removes the rounding of the first
        residual = goal - moved.evaluate(t)
        if not np.any(residual):
            break
        moved = moved.with_control_points(moved.control_points + minimal_change(rows, residual))
    return moved


def move_curve_point(curve: BSplineCurve, t: float, target: ArrayLike) -> BSplineCurve:
    """The curve with ``C(t) = target``, by the minimal-norm change of the control points
    (Fowler & Bartels 1993); only :func:`curve_point_support` points move."""
    return move_curve_points(curve, [t], check_target(target, curve.dimension)[None])


def curve_point_support(curve: BSplineCurve, t: float) -> NDArray[np.intp]:
    """Indices of the control points a drag of ``C(t)`` moves: those with ``R_i(t) != 0``."""
    return np.flatnonzero(curve_basis(curve, [t])[0])


def move_surface_point(surface: BSplineSurface, u: float, v: float, target: ArrayLike) -> BSplineSurface:
    """The surface with ``S(u, v) = target``, by the minimal-norm change of the net."""
    goal = check_target(target, 3)
    r = surface_basis(surface, u, v)
    moved = surface
    uu, vv = surface.directions[0].parameters([u], "u"), surface.directions[1].parameters([v], "v")
    for _ in range(1 + _REFINEMENTS):
        residual = goal - moved.evaluate(uu, vv)[0, 0]
        if not np.any(residual):
            break
        change = (r / float(np.sum(r * r)))[..., None] * residual
        moved = moved.with_control_net(moved.control_net + change)
    return moved


def move_surface_points(surface: BSplineSurface, uvs: ArrayLike, targets: ArrayLike) -> BSplineSurface:
    """The surface with the least (Frobenius-norm) change of its net that makes
    ``S(u_k, v_k) = targets[k]`` for every ``(u_k, v_k)`` of ``uvs`` (NURBS Book §11.5, several
    constraints: the rows ``R_ij(u_k, v_k)`` of Eq. 4.12 solved together by
    :func:`minimal_change`); weights, knots, degrees and modes kept. Refused
    (:class:`ConstraintError`) when the constraints contradict each other."""
    params = np.asarray(uvs, dtype=float).reshape(-1, 2)
    goal = check_target(targets, 3, "targets").reshape(-1, 3)
    if goal.shape[0] != params.shape[0]:
        raise ConstraintError(f"targets: need one target per (u, v) ({params.shape[0]}), got {goal.shape[0]}")
    rows = np.array([surface_basis(surface, u, v).ravel() for u, v in params])
    shape = surface.control_net.shape
    moved = surface
    for _ in range(1 + _REFINEMENTS):
        now = np.array([moved.evaluate(moved.directions[0].parameters([u], "u"),
                                       moved.directions[1].parameters([v], "v"))[0, 0] for u, v in params])
        residual = goal - now
        if not np.any(residual):
            break
        moved = moved.with_control_net(moved.control_net + minimal_change(rows, residual).reshape(shape))
    return moved


def surface_point_support(surface: BSplineSurface, u: float, v: float) -> list[tuple[int, int]]:
    """Net points ``(i, j)`` a drag of ``S(u, v)`` moves (``R_ij(u, v) != 0``)."""
    return [(int(i), int(j)) for i, j in np.argwhere(surface_basis(surface, u, v))]
