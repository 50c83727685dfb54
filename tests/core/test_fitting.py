"""Interpolation and approximation through points (core.construct.fitting, core.construct.surface_fitting), against
scipy's make_interp_spline / make_lsq_spline / CubicSpline on the same knots."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.interpolate as si

from core import (
    BSplineCurve,
    DegenerateParametersError,
    IncompatibleCurvesError,
    PointCountError,
    RepeatedPointError,
    approximate,
    interpolate,
    interpolate_grid,
    loft,
)
from core.construct.fitting import PARAMETERIZATIONS, data_parameters
from core.construct.surface_fitting import averaged_parameters


def helix(count: int) -> np.ndarray:
    t = np.linspace(0, 6 * np.pi, count)
    return np.column_stack([2 * np.cos(t), 2 * np.sin(t), 0.4 * t])


def test_the_helix_and_large_random_sets_interpolate() -> None:
    # the last chord-length parameter used to come out as 1.000000000000001 and be refused
    for points in [helix(57)] + [np.random.default_rng(k).random((1500, 3)) for k in range(4)]:
        u = data_parameters(points)
        assert u[-1] == 1.0
        curve = interpolate(points, 3)
        np.testing.assert_allclose(curve.evaluate(u), points, atol=1e-10)


def test_repeated_consecutive_points_are_named() -> None:
    with pytest.raises(RepeatedPointError, match=r"points\[1\] and points\[2\]"):
        interpolate([[0, 0, 0], [1, 1, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0]], 3)
    # closed: the closing point equal to the first is dropped, and then the seam is checked too
    with pytest.raises(RepeatedPointError, match=r"points\[2\] and points\[0\]"):
        interpolate([[0, 0], [1, 0], [0, 0], [0, 0]], 2, closed=True)


def test_parameterizations_follow_their_formulas() -> None:
    q = np.array([[0, 0], [3, 4], [3, 5], [3, 14]], float)           # chords 5, 1, 9
    np.testing.assert_allclose(data_parameters(q, "uniform"), [0, 1 / 3, 2 / 3, 1])
    np.testing.assert_allclose(data_parameters(q, "chord_length"), [0, 5 / 15, 6 / 15, 1])
    np.testing.assert_allclose(data_parameters(q, "centripetal"),
                               np.cumsum([0, np.sqrt(5), 1, 3]) / (np.sqrt(5) + 4))


@pytest.mark.parametrize("parameterization", PARAMETERIZATIONS)
@pytest.mark.parametrize("degree", [1, 2, 3, 5, 7])
def test_open_interpolant_is_scipys_on_the_same_knots(parameterization: str, degree: int) -> None:
    q = np.random.default_rng(degree).uniform(-4, 4, (25, 3))
    curve = interpolate(q, degree, parameterization)
    u = data_parameters(q, parameterization)
    np.testing.assert_allclose(curve.evaluate(u), q, atol=1e-10 * 4)
    oracle = si.make_interp_spline(u, q, k=degree, t=curve.knots)
    np.testing.assert_allclose(curve.control_points, oracle.c, atol=1e-9 * 4)


def test_end_tangents_are_met() -> None:
    q = np.random.default_rng(31).uniform(-2, 2, (12, 3))
    tangents = np.array([[4.0, 0, 0], [0, -3.0, 1]])
    curve = interpolate(q, 3, end_tangents=tangents)
    u = data_parameters(q)
    assert curve.control_points.shape[0] == 14
    np.testing.assert_allclose(curve.evaluate(u), q, atol=1e-10 * 2)
    np.testing.assert_allclose(curve.derivatives([0, 1], 1)[1], tangents, atol=1e-10 * 4)
    oracle = si.make_interp_spline(u, q, k=3, t=curve.knots, bc_type=([(1, tangents[0])], [(1, tangents[1])]))
    np.testing.assert_allclose(curve.control_points, oracle.c, atol=1e-10 * 2)


@pytest.mark.parametrize("parameterization", PARAMETERIZATIONS)
@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5, 6])
def test_closed_interpolant_passes_every_point_and_is_smooth_at_the_seam(parameterization: str,
                                                                          degree: int) -> None:
    q = np.random.default_rng(40 + degree).uniform(-3, 3, (11, 2))
    curve = interpolate(q, degree, parameterization, closed=True)
    assert curve.mode == "closed" and curve.control_points.shape[0] == 11
    u = data_parameters(q, parameterization, closed=True)[:-1]
    np.testing.assert_allclose(curve.evaluate(u), q, atol=1e-10 * 3)
    low, high = curve.domain
    d = curve.derivatives([low, high], degree - 1)
    for k in range(degree):                                            # C^(p-1) across the seam
        np.testing.assert_allclose(d[k, 0], d[k, 1], atol=1e-9 * max(1.0, float(np.abs(d[k]).max())))


def test_closed_cubic_is_the_periodic_cubic_spline() -> None:
    q = np.random.default_rng(50).uniform(-3, 3, (9, 2))
    curve = interpolate(q, 3, closed=True)
    u = data_parameters(q, closed=True)
    oracle = si.CubicSpline(u, np.vstack([q, q[:1]]), bc_type="periodic")
    s = np.linspace(0, 1, 1001)
    np.testing.assert_allclose(curve.evaluate(s), oracle(s), atol=1e-12 * 3)


def test_a_closing_point_equal_to_the_first_is_dropped() -> None:
    q = np.array([[0, 0], [2, 0], [2, 2], [0, 2]], float)
    with_end = interpolate(np.vstack([q, q[:1]]), 3, closed=True)
    assert with_end == interpolate(q, 3, closed=True)


def test_interpolation_refusals_name_the_rule() -> None:
    with pytest.raises(PointCountError, match="at least 4"):
        interpolate([[0, 0], [1, 1], [2, 0]], 3)
    with pytest.raises(Exception, match="parameterization"):
        interpolate([[0, 0], [1, 1], [2, 0]], 2, parameterization="arc")
    with pytest.raises(Exception, match="end_tangents"):
        interpolate([[0, 0], [1, 1], [2, 0]], 1, end_tangents=[[1, 0], [1, 0]])


@pytest.mark.parametrize("degree", [2, 3, 4])
def test_unconstrained_approximation_is_scipys_least_squares(degree: int) -> None:
    rng = np.random.default_rng(60 + degree)
    x = np.sort(rng.random(200))
    q = np.column_stack([x * 4, np.sin(6 * x) + 0.05 * rng.standard_normal(200)])
    curve, residual = approximate(q, 15, degree, fixed_ends=False)
    u = data_parameters(q)
    oracle = si.make_lsq_spline(u, q, curve.knots, k=degree)
    np.testing.assert_allclose(curve.control_points, oracle.c, atol=1e-10 * 4)
    assert residual == pytest.approx(float(np.linalg.norm(oracle(u) - q, axis=1).max()), rel=1e-9)


def test_approximation_with_fixed_ends() -> None:
    t = np.linspace(0, 2 * np.pi, 400)
    q = np.column_stack([np.cos(t), np.sin(2 * t), t / 4])
    curve, residual = approximate(q, 30, 3)
    np.testing.assert_array_equal(curve.control_points[[0, -1]], q[[0, -1]])
    np.testing.assert_allclose(curve.evaluate([0, 1]), q[[0, -1]], atol=1e-14)
    u = data_parameters(q)
    assert residual == pytest.approx(float(np.linalg.norm(curve.evaluate(u) - q, axis=1).max()))
    finer, finer_residual = approximate(q, 60, 3)
    assert finer_residual < residual / 8                     # O(h^4): twice the points, ~16 x closer
    knots = curve.knots[4:-4]
    assert all(np.any((u > a) & (u < b)) for a, b in zip(knots[:-1], knots[1:]))   # eq. 9.69's promise
    with pytest.raises(PointCountError):
        approximate(q[:10], 11, 3)


def test_grid_interpolation_is_curve_interpolation_in_each_direction() -> None:
    u, v = np.meshgrid(np.linspace(0, 3, 8), np.linspace(0, 2, 6), indexing="ij")
    grid = np.stack([u, v + 0.1 * u**2, np.sin(u) * np.cos(v)], axis=2)
    surface = interpolate_grid(grid, (3, 2))
    pu, pv = averaged_parameters(grid, 0, "chord_length"), averaged_parameters(grid, 1, "chord_length")
    np.testing.assert_allclose(surface.evaluate(pu, pv), grid, atol=1e-12 * 3)
    s = np.linspace(0, 1, 50)
    for j, v_j in enumerate(pv):               # the iso-curve at a data v is the column's interpolant
        column = si.make_interp_spline(pu, grid[:, j], k=3, t=surface.knots[0])
        np.testing.assert_allclose(surface.evaluate(s, [v_j])[:, 0], column(s), atol=1e-12 * 3)


def test_grid_with_coincident_rows_is_refused() -> None:
    u, v = np.meshgrid([0.0, 1.0, 1.0, 2.0], np.arange(4.0), indexing="ij")   # rows 1 and 2 coincide
    grid = np.stack([u, v, u * v], axis=2)
    with pytest.raises(DegenerateParametersError):
        interpolate_grid(grid, 2)


def test_loft_passes_through_its_curves() -> None:
    rng = np.random.default_rng(70)
    sections = [BSplineCurve(rng.uniform(-1, 1, (6, 3)) + [0, 0, 2 * k], 3, mode="closed",
                             weights=rng.uniform(0.9, 1.1, 6)) for k in range(5)]
    surface = loft(sections, 3)
    assert surface.mode == ("closed", "clamped") and surface.degree == (3, 3)
    v = averaged_parameters(np.stack([c.control_points for c in sections], axis=1), 1, "chord_length")
    s = np.linspace(0, 1, 80)
    for section, v_k in zip(sections, v):
        np.testing.assert_allclose(surface.evaluate(s, [v_k])[:, 0], section.evaluate(s), atol=1e-11 * 8)
    with pytest.raises(IncompatibleCurvesError, match=r"curves\[1\]"):
        loft([sections[0], BSplineCurve(rng.random((6, 3)), 2, mode="closed")])
