"""Dragging a point on a curve or surface (Fowler & Bartels 1993): exact, minimal, local."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core import BSplineCurve, BSplineSurface
from core.construct.conics import circle
from core.edit.edit_points import edit_parameters, edit_points, move_edit_point
from core.edit.point_on import (
    ConstraintError,
    curve_point_support,
    move_curve_point,
    move_curve_points,
    move_surface_point,
    surface_point_support,
)
from core.errors import ControlPointError, PointIndexError
from tests.core.strategies import curves


def _basis_row(curve: BSplineCurve, t: float) -> np.ndarray:
    """Independent R_i(t): the curve of the unit vectors e_i, evaluated (wrapped copies follow)."""
    n, rows = curve.control_points.shape[0], []
    for i in range(n):
        lifted = BSplineCurve(np.column_stack([np.eye(n)[i], np.zeros(n)]), curve.degree,
                              knots=curve.direction.given_knots, weights=curve.weights, mode=curve.mode)
        rows.append(lifted.evaluate([t])[0, 0])
    return np.array(rows)


@settings(max_examples=60, deadline=None)
@given(curve=curves(), s=st.floats(0, 1), seed=st.integers(0, 2**16))
def test_a_dragged_curve_point_lands_exactly_by_the_pseudo_inverse_change(curve, s, seed) -> None:
    low, high = curve.domain
    t = low + s * (high - low)
    target = curve.evaluate([t])[0] + np.random.default_rng(seed).uniform(-3, 3, curve.dimension)
    moved = move_curve_point(curve, t, target)
    assert np.abs(moved.evaluate([t])[0] - target).max() <= 1e-12 * max(1.0, np.abs(target).max())
    change = moved.control_points - curve.control_points
    r = _basis_row(curve, t)
    expected = np.linalg.pinv(r[None, :]) @ (target - curve.evaluate([t]))
    assert np.allclose(change, expected, rtol=0, atol=1e-11)
    assert np.array_equal(moved.weights, curve.weights) and np.array_equal(moved.knots, curve.knots)
    support = curve_point_support(curve, t)
    untouched = np.setdiff1d(np.arange(len(r)), support)
    assert np.all(change[untouched] == 0) and len(support) <= curve.degree + 1


def test_a_rational_drag_is_exact_and_keeps_the_circle_weights() -> None:
    c = circle(1.0)
    moved = move_curve_point(c, 0.3, [0.2, 1.4])
    assert np.abs(moved.evaluate([0.3])[0] - [0.2, 1.4]).max() < 1e-14
    assert np.array_equal(moved.weights, c.weights)


def test_several_constraints_are_met_with_the_least_change() -> None:
    rng = np.random.default_rng(5)
    c = BSplineCurve(rng.normal(size=(12, 3)), 3)
    t, goal = np.array([0.2, 0.5, 0.55]), rng.normal(size=(3, 3))
    moved = move_curve_points(c, t, goal)
    assert np.abs(moved.evaluate(t) - goal).max() < 1e-13
    rows = np.array([_basis_row(c, x) for x in t])
    assert np.allclose(moved.control_points - c.control_points,
                       np.linalg.pinv(rows) @ (goal - c.evaluate(t)), atol=1e-12)
    with pytest.raises(ConstraintError, match="contradict"):
        move_curve_points(c, [0.4, 0.4], [[0, 0, 0], [1, 1, 1]])


def test_a_closed_curve_stays_closed_across_the_seam() -> None:
    c = BSplineCurve(np.random.default_rng(6).normal(size=(7, 2)), 3, mode="closed")
    low, high = c.domain
    moved = move_curve_point(c, low + 1e-3, [4.0, 4.0])
    assert np.allclose(moved.evaluate([low + 1e-3])[0], [4.0, 4.0], atol=1e-13)
    assert np.allclose(moved.evaluate([low])[0], moved.evaluate([high])[0], atol=1e-13)


def test_a_surface_point_drag_is_exact_and_minimal() -> None:
    rng = np.random.default_rng(7)
    s = BSplineSurface(rng.normal(size=(6, 5, 3)), (3, 2), weights=rng.uniform(0.5, 2, (6, 5)),
                       mode=("clamped", "closed"))
    u, v, target = 0.37, 0.81, np.array([1.0, -2.0, 0.5])
    moved = move_surface_point(s, u, v, target)
    assert np.abs(moved.evaluate([u], [v])[0, 0] - target).max() < 1e-12
    # R_ij(u, v) from the surface of unit "heights" e_ij, independently of the code under test
    r = np.zeros((6, 5))
    for i in range(6):
        for j in range(5):
            net = np.zeros((6, 5, 3))
            net[i, j, 0] = 1.0
            r[i, j] = s.with_control_net(net).evaluate([u], [v])[0, 0, 0]
    expected = np.linalg.pinv(r.reshape(1, -1)) @ (target - s.evaluate([u], [v])[0, 0])[None]
    assert np.allclose((moved.control_net - s.control_net).reshape(-1, 3), expected, atol=1e-12)
    assert sorted(surface_point_support(s, u, v)) == sorted(map(tuple, np.argwhere(np.abs(r) > 0)))


def test_bad_targets_are_refused() -> None:
    c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
    with pytest.raises(ControlPointError, match="z = 0"):
        move_curve_point(c, 0.5, [1, 1, 1])
    with pytest.raises(ControlPointError, match="finite"):
        move_curve_point(c, 0.5, [np.nan, 1])
    assert move_curve_point(c, 0.5, [1, 1, 0]).dimension == 2


@pytest.mark.parametrize("mode", ["clamped", "closed", "open"])
@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_moving_an_edit_point_keeps_the_others(mode: str, degree: int) -> None:
    rng = np.random.default_rng(degree)
    c = BSplineCurve(rng.normal(size=(9, 3)), degree, weights=rng.uniform(0.5, 2, 9), mode=mode)
    params, points = edit_points(c)
    low, high = c.domain
    assert np.all((params >= low) & (params <= high))
    if mode == "clamped":
        assert np.allclose(params, c.direction.greville()) and np.allclose(points[[0, -1]], c.control_points[[0, -1]])
    target = points[4] + [0.5, -1.0, 2.0]
    moved = move_edit_point(c, 4, target)
    after = moved.evaluate(params)
    assert np.abs(after[4] - target).max() < 1e-12
    assert np.abs(np.delete(after - points, 4, 0)).max() < 1e-12
    np.testing.assert_array_equal(edit_parameters(moved), params)
    local = move_edit_point(c, 4, target, keep_others=False)
    assert np.abs(local.evaluate([params[4]])[0] - target).max() < 1e-12
    with pytest.raises(PointIndexError):
        move_edit_point(c, 9, target)
