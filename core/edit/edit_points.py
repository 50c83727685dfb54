"""Edit points (Rhino's EditPtOn): points ON the curve, one per control point, that the user drags.

The edit point of control point i is the curve at its Greville abscissa
``t*_i = (t_{i+1} + ... + t_{i+p}) / p`` (de Boor, A Practical Guide to Splines), the parameter where
P_i pulls most. A clamped or closed curve's Greville abscissae lie in its domain (a closed one's
are wrapped by the period); an open (unclamped) curve's first and last ones lie outside it, so
there the abscissae are mapped affinely onto the domain, keeping their order and spacing.

Moving edit point k re-solves the curve: with ``keep_others=True`` (the default, as Rhino does)
the other edit points stay where they are, which is the square system
``R(t*) dP = e_k (target - E_k)`` -- the collocation matrix is non-singular by the
Schoenberg-Whitney theorem, which Greville abscissae meet (the collocation of The NURBS Book
§9.2.1) -- so the whole curve
may change a little (the change decays away from k). With ``keep_others=False`` it is the local
minimal-norm drag of :func:`core.edit.point_on.move_curve_point` at ``t*_k``.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import PointIndexError
from core.geometry.curve import BSplineCurve

from .point_on import ConstraintError, check_target, curve_basis, move_curve_point

FloatArray = NDArray[np.float64]


def edit_parameters(curve: BSplineCurve) -> FloatArray:
    """The parameters (n,) of the curve's edit points: the Greville abscissae, in the domain."""
    direction = curve.direction
    g = direction.greville()
    low, high = curve.domain
    if direction.mode == "open":
        return low + (g - g[0]) * ((high - low) / (g[-1] - g[0]))
    return curve.parameters(g)


def edit_points(curve: BSplineCurve) -> tuple[FloatArray, FloatArray]:
    """``(params, points)``: the edit points' parameters (n,) and positions (n, d)."""
    params = edit_parameters(curve)
    return params, curve.evaluate(params)


def _check_index(curve: BSplineCurve, k: int) -> int:
    n = curve.control_points.shape[0]
    if isinstance(k, bool) or not isinstance(k, (int, np.integer)) or not 0 <= k < n:
        raise PointIndexError(f"k: an edit point index must be an integer in 0..{n - 1}, got {k!r}")
    return int(k)


def move_edit_point(curve: BSplineCurve, k: int, target: ArrayLike, keep_others: bool = True) -> BSplineCurve:
    """The curve through ``target`` at edit point ``k``'s parameter; with ``keep_others`` the
    other edit points stay put (weights, knots, degree and mode are kept either way)."""
    k = _check_index(curve, k)
    goal = check_target(target, curve.dimension)
    params = edit_parameters(curve)
    if not keep_others:
        return move_curve_point(curve, float(params[k]), goal)
    rows = curve_basis(curve, params)
    if np.linalg.cond(rows) > 1e12:
        raise ConstraintError("edit points: they do not determine this curve's control points "
                              "(its knots put two edit points together); move it with keep_others=False")
    fixed = curve.evaluate(params)
    fixed[k] = goal
    moved = curve
    for _ in range(3):                      # solve, then two refinements of the rounding
        residual = fixed - moved.evaluate(params)
        if not np.any(residual):
            break
        moved = moved.with_control_points(moved.control_points + np.linalg.solve(rows, residual))
    return moved
