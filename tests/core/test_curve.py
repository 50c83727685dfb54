"""Curves: scipy as an oracle, the rational circle, and hypothesis properties."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from core import BSplineCurve, bezier_curve, convex_hull, curvature

from .strategies import curves, random_knots

SQ = np.sqrt(0.5)
CIRCLE_POINTS = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]]
CIRCLE_WEIGHTS = [1, SQ, 1, SQ, 1, SQ, 1, SQ, 1]
CIRCLE_KNOTS = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]


@pytest.mark.parametrize("kind", ["clamped", "open", "multiple"])
@pytest.mark.parametrize("p", range(1, 11))
def test_points_and_derivatives_match_scipy(kind: str, p: int) -> None:
    rng = np.random.default_rng(7 * p + len(kind))
    n = p + 1 + int(rng.integers(0, 30))
    knots = random_knots(rng, n, p, kind)
    pts = rng.normal(size=(n, 3))
    curve = BSplineCurve(pts, p, knots=knots)
    low, high = curve.domain
    inner = knots[(knots >= low) & (knots <= high)]
    sorted_u = np.sort(np.concatenate([rng.uniform(low, high, 5000), inner]))
    shuffled = rng.permutation(sorted_u)
    ref = BSpline(knots, pts, p)
    order = min(p + 1, 4)
    for u in (sorted_u, shuffled):
        got = curve.derivatives(u, order)
        for k in range(order + 1):
            expected = ref(u, nu=k)
            scale = max(1.0, np.abs(expected).max())
            np.testing.assert_allclose(got[k], expected, atol=1e-10 * scale, rtol=0,
                                       err_msg=f"derivative {k}")
        np.testing.assert_allclose(curve.evaluate(u), ref(u), atol=1e-10, rtol=0)


def test_nurbs_matches_scipy_through_homogeneous_coordinates() -> None:
    rng = np.random.default_rng(3)
    n, p = 40, 4
    pts, w = rng.normal(size=(n, 3)), rng.uniform(0.3, 4, n)
    curve = BSplineCurve(pts, p, weights=w)
    u = np.linspace(0, 1, 3001)
    num = BSpline(curve.knots, pts * w[:, None], p)(u)
    den = BSpline(curve.knots, w, p)(u)
    np.testing.assert_allclose(curve.evaluate(u), num / den[:, None], atol=1e-12)


def test_rational_derivatives_against_quotient_rule_with_scipy() -> None:
    rng = np.random.default_rng(4)
    n, p = 12, 3
    pts, w = rng.normal(size=(n, 2)), rng.uniform(0.3, 4, n)
    curve = BSplineCurve(pts, p, weights=w, mode="open")
    u = np.linspace(*curve.domain, 401)
    a = BSpline(curve.knots, pts * w[:, None], p)
    b = BSpline(curve.knots, w, p)
    # independent second derivative of A/w by the plain quotient rule
    A, A1, A2 = a(u), a(u, 1), a(u, 2)
    W, W1, W2 = b(u)[:, None], b(u, 1)[:, None], b(u, 2)[:, None]
    first = (A1 * W - A * W1) / W**2
    second = (A2 * W**2 - A * W * W2 - 2 * A1 * W * W1 + 2 * A * W1**2) / W**3
    got = curve.derivatives(u, 2)
    np.testing.assert_allclose(got[1], first, rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(got[2], second, rtol=1e-9, atol=1e-8)


def test_rational_quadratic_circle() -> None:
    circle = BSplineCurve(CIRCLE_POINTS, 2, knots=CIRCLE_KNOTS, weights=CIRCLE_WEIGHTS)
    u = np.linspace(0, 1, 20001)
    radius = np.linalg.norm(circle.evaluate(u), axis=1)
    assert np.abs(radius - 1.0).max() < 1e-12
    np.testing.assert_allclose(curvature(circle, u), 1.0, atol=1e-10)
    scaled = circle.with_control_points(np.array(CIRCLE_POINTS) * 2.5)
    np.testing.assert_allclose(curvature(scaled, u), 1 / 2.5, atol=1e-10)


def test_clamped_interpolates_end_points_and_closed_wraps() -> None:
    pts = np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, -1], [5, 2], [6, 0]], float)
    c = BSplineCurve(pts, 3)
    np.testing.assert_allclose(c.evaluate([0, 1]), pts[[0, -1]], atol=1e-15)
    np.testing.assert_array_equal(c.knots, [0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1])
    closed = c.with_mode("closed")
    assert closed.control_points.shape == (7, 2)
    assert closed.wrapped_control_points.shape == (10, 2)
    np.testing.assert_allclose(closed.knots, (np.arange(14) - 3) / 7)
    # parameters outside the domain wrap by the period
    np.testing.assert_allclose(closed.evaluate([1.25, -0.75]), closed.evaluate([0.25, 0.25]), atol=1e-12)


def test_open_knots_are_uniform() -> None:
    c = BSplineCurve(np.zeros((6, 2)) + np.arange(6)[:, None], 2, mode="open")
    np.testing.assert_allclose(c.knots, (np.arange(9) - 2) / 4)
    assert c.domain == (0.0, 1.0)


@given(curves(modes=("clamped",)))
def test_clamped_curves_interpolate_their_ends(curve: BSplineCurve) -> None:
    ends = curve.evaluate(list(curve.domain))
    np.testing.assert_allclose(ends, curve.control_points[[0, -1]], atol=1e-9)


@given(curves(modes=("closed",)))
def test_closed_curves_close_with_c_p_minus_1_seam(curve: BSplineCurve) -> None:
    p = curve.degree
    low, high = curve.domain
    d = curve.derivatives([low, high], p - 1) if p > 1 else curve.derivatives([low, high], 0)
    scale = max(1.0, float(np.abs(d).max()))
    np.testing.assert_allclose(d[:, 0], d[:, 1], atol=1e-8 * scale)


@given(curves(), st.integers(0, 10**6))
def test_affine_invariance(curve: BSplineCurve, seed: int) -> None:
    rng = np.random.default_rng(seed)
    d = curve.dimension
    matrix, shift = rng.normal(size=(d, d)), rng.normal(size=d)
    moved = curve.with_control_points(curve.control_points @ matrix.T + shift)
    u = np.linspace(*curve.domain, 97)
    expected = curve.evaluate(u) @ matrix.T + shift
    scale = max(1.0, float(np.abs(expected).max()))
    np.testing.assert_allclose(moved.evaluate(u), expected, atol=1e-9 * scale)


@given(curves())
def test_points_lie_in_the_convex_hull(curve: BSplineCurve) -> None:
    u = np.linspace(*curve.domain, 101)
    hull = convex_hull(curve.wrapped_control_points)
    assert hull.contains(curve.evaluate(u), tol=1e-9).all()


@given(st.integers(1, 10), st.integers(0, 10**6), st.booleans())
def test_single_span_clamped_curve_is_the_bezier_curve(p: int, seed: int, rational: bool) -> None:
    rng = np.random.default_rng(seed)
    pts = rng.normal(size=(p + 1, 3))
    w = rng.uniform(0.2, 5, p + 1) if rational else None
    curve = BSplineCurve(pts, p, knots=[0] * (p + 1) + [1] * (p + 1), weights=w)
    u = np.linspace(0, 1, 53)
    np.testing.assert_allclose(curve.evaluate(u), bezier_curve(pts, u, w), atol=1e-11)


def test_values_are_immutable_and_operations_return_new_objects() -> None:
    c = BSplineCurve(np.arange(12, dtype=float).reshape(6, 2), 2)
    with pytest.raises(ValueError):
        c.control_points[0, 0] = 5
    with pytest.raises(ValueError):
        c.knots[0] = 5
    moved = c.with_point(2, [9, 9])
    assert moved is not c and moved != c
    assert c.control_points[2].tolist() == [4.0, 5.0]
    assert c.with_degree(3).knots.size == 10
    assert c.with_weights([1, 1, 2, 1, 1, 1]).is_rational
    assert c == BSplineCurve(np.arange(12, dtype=float).reshape(6, 2), 2)


@pytest.mark.parametrize("mode", ["clamped", "open", "closed"])
@pytest.mark.parametrize("degree", [1, 3, 6])
@pytest.mark.parametrize("weights", ["none", "mild", "wide"])
def test_a_few_parameters_of_a_long_fresh_curve_agree_with_the_power_basis_and_scipy(
        mode: str, degree: int, weights: str) -> None:
    # A curve evaluated at fewer parameters than an eighth of its spans, before its
    # power coefficients exist, is evaluated from the basis functions at each parameter
    rng = np.random.default_rng(degree)
    points = rng.normal(size=(60, 2 if degree == 3 else 3))
    w = {"none": None, "mild": rng.uniform(0.5, 2.0, 60), "wide": rng.uniform(1e-3, 1e3, 60)}[weights]
    def fresh() -> BSplineCurve:
        return BSplineCurve(points, degree, mode=mode, weights=w)
    lo, hi = fresh().domain
    u = np.array([lo, lo + 0.3 * (hi - lo), lo + 0.7 * (hi - lo), hi])
    few = fresh().derivatives(u, 2)
    assert fresh()._few(u)
    many = fresh()
    many.derivatives(np.linspace(lo, hi, 500), 2)                    # now it has its power basis
    assert not many._few(u)
    reference = many.derivatives(u, 2)
    scale = np.abs(reference).max(axis=(1, 2), keepdims=True) + 1
    np.testing.assert_allclose(few / scale, reference / scale, atol=1e-9)
    np.testing.assert_allclose(fresh().evaluate(u), reference[0], atol=1e-9 * scale[0, 0, 0])
    curve = fresh()
    homogeneous = np.column_stack([curve.wrapped_control_points * curve.wrapped_weights[:, None],
                                   curve.wrapped_weights])
    h = BSpline(curve.knots, homogeneous, degree)(u)
    np.testing.assert_allclose(few[0], h[:, :-1] / h[:, -1:], rtol=1e-9, atol=1e-9)
    if mode == "clamped":
        np.testing.assert_array_equal(few[0][[0, -1]], points[[0, -1]])   # the ends exactly
