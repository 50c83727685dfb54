"""Degree elevation and reduction, splitting, Bézier decomposition, reversal and
reparametrisation (core.ops): the shape is kept exactly where the operation is exact, and the
reported deviation is the measured one where it is not."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from core import (
    BSplineCurve,
    BSplineSurface,
    DegreeError,
    DegreeReductionError,
    EmptyDomainError,
    ParameterError,
    bezier_curve,
    elevate_degree,
    reduce_degree,
    reparametrize,
    reverse,
    split,
    to_bezier,
)
from core.geometry.sampling import breakpoint_parameters

from .ops_helpers import assert_same_curve, assert_same_surface, interior_value, scale_of
from .strategies import curves, random_knots

low_degree_curves = curves().filter(lambda c: c.degree <= 8)


@given(low_degree_curves, st.integers(1, 2))
def test_elevation_keeps_the_shape(curve: BSplineCurve, times: int) -> None:
    raised = elevate_degree(curve, times)
    assert raised.degree == curve.degree + times
    assert raised.mode == ("closed" if curve.mode == "closed" else "clamped")
    assert_same_curve(curve, raised, rtol=1e-11)


def test_elevation_adds_times_to_every_multiplicity() -> None:
    rng = np.random.default_rng(21)
    knots = random_knots(rng, 12, 3, "multiple")
    curve = BSplineCurve(rng.uniform(-5, 5, (12, 3)), 3, knots=knots, weights=rng.uniform(0.5, 2, 12))
    raised = elevate_degree(curve, 2)
    for value in breakpoint_parameters(curve.direction):
        assert np.count_nonzero(raised.knots == value) == np.count_nonzero(knots == value) + 2
    assert_same_curve(curve, raised)
    with pytest.raises(DegreeError, match="exceeds the maximum degree 10"):
        elevate_degree(BSplineCurve(rng.random((11, 2)), 9), 2)


@given(curves(modes=("clamped", "closed")).filter(lambda c: c.degree <= 9))
def test_reducing_an_elevated_curve_gives_it_back(curve: BSplineCurve) -> None:
    back, deviation = reduce_degree(elevate_degree(curve))
    assert back.degree == curve.degree and deviation <= 1e-10 * scale_of(curve)
    np.testing.assert_allclose(back.knots, curve.knots, atol=1e-12)
    np.testing.assert_allclose(back.control_points, curve.control_points, atol=1e-8 * scale_of(curve))


def test_reduction_reports_the_measured_deviation_and_refuses_above_the_tolerance() -> None:
    curve = BSplineCurve([[0, 0], [1, 3], [2, -1], [3, 3], [4, -1], [5, 2], [6, 0]], 3)
    lower, deviation = reduce_degree(curve)
    assert lower.degree == 2
    np.testing.assert_allclose(lower.evaluate([0, 1]), curve.evaluate([0, 1]), atol=1e-12)
    u = np.linspace(0, 1, 100001)
    true_distance = float(np.linalg.norm(lower.evaluate(u) - curve.evaluate(u), axis=1).max())
    assert true_distance <= deviation * (1 + 1e-12) and deviation <= true_distance * (1 + 1e-6)
    with pytest.raises(DegreeReductionError) as refused:
        reduce_degree(curve, tolerance=deviation / 2)
    assert refused.value.deviation == pytest.approx(deviation)
    with pytest.raises(DegreeError):
        reduce_degree(BSplineCurve([[0, 0], [1, 1]], 1))


@given(curves(), st.floats(0.01, 0.99).map(lambda w: round(w, 4)))
def test_both_halves_of_a_split_keep_the_shape(curve: BSplineCurve, where: float) -> None:
    value = interior_value(curve, where)
    left, right = split(curve, value)
    low, high = curve.domain
    assert left.domain == (low, value) and right.domain == (value, high)
    assert_same_curve(curve, left, domain=left.domain)
    assert_same_curve(curve, right, domain=right.domain)
    cut = curve.evaluate([value])[0]
    # clamped at the cut: the halves end and start at a control point on the curve
    np.testing.assert_allclose(left.control_points[-1], cut, atol=1e-12 * scale_of(curve))
    np.testing.assert_allclose(right.control_points[0], cut, atol=1e-12 * scale_of(curve))


def test_split_outside_the_open_domain_is_refused() -> None:
    curve = BSplineCurve(np.random.default_rng(22).random((6, 2)), 3)
    for value in (0.0, 1.0, 1.2):
        with pytest.raises(ParameterError):
            split(curve, value)


@given(curves())
def test_bezier_pieces_are_the_spans(curve: BSplineCurve) -> None:
    pieces = to_bezier(curve)
    breaks = breakpoint_parameters(curve.direction)
    assert len(pieces) == breaks.size - 1
    s = np.linspace(0, 1, 33)
    for piece, a, b in zip(pieces, breaks[:-1], breaks[1:]):
        assert piece.domain == (a, b) and piece.control_points.shape[0] == curve.degree + 1
        # de Casteljau on the piece's own points, independent of the B-spline evaluator
        np.testing.assert_allclose(bezier_curve(piece.control_points, s, piece.weights),
                                   curve.evaluate(a + s * (b - a)), atol=1e-11 * scale_of(curve))


@given(curves())
def test_reverse_runs_the_other_way(curve: BSplineCurve) -> None:
    low, high = curve.domain
    u = np.linspace(low, high, 501)
    backwards = reverse(curve)
    assert backwards.mode == curve.mode and backwards.domain == pytest.approx(curve.domain)
    np.testing.assert_allclose(backwards.evaluate(u), curve.evaluate(low + high - u), atol=1e-12 * scale_of(curve))
    again = reverse(backwards)
    np.testing.assert_allclose(again.control_points, curve.control_points, atol=0)


@given(curves(), st.floats(-50, 50), st.floats(0.01, 100))
def test_reparametrization_keeps_the_shape_and_scales_derivatives(curve: BSplineCurve, a: float,
                                                                  width: float) -> None:
    low, high = curve.domain
    moved = reparametrize(curve, (a, a + width))
    assert moved.domain == (a, a + width)
    u = np.linspace(low, high, 301)
    mapped = a + (u - low) * (width / (high - low))
    np.testing.assert_allclose(moved.evaluate(mapped), curve.evaluate(u), atol=1e-10 * scale_of(curve))
    d_old, d_new = curve.derivatives(u, 1)[1], moved.derivatives(mapped, 1)[1]
    np.testing.assert_allclose(d_new * width / (high - low), d_old,
                               atol=1e-8 * max(1.0, float(np.abs(d_old).max())))


def test_reparametrization_refuses_an_empty_domain() -> None:
    curve = BSplineCurve(np.random.default_rng(23).random((5, 2)), 2)
    with pytest.raises(EmptyDomainError):
        reparametrize(curve, (2.0, 2.0))
    with pytest.raises(ParameterError):
        reparametrize(curve, (0.0, np.inf))


@pytest.mark.parametrize("axis", [0, 1])
def test_surface_elevation_and_split_per_direction(axis: int) -> None:
    rng = np.random.default_rng(24)
    surface = BSplineSurface(rng.uniform(-2, 2, (6, 7, 3)), (3, 2), mode=("clamped", "closed"),
                             weights=rng.uniform(0.5, 2, (6, 7)))
    raised = elevate_degree(surface, axis=axis)
    assert raised.degree[axis] == surface.degree[axis] + 1 and raised.mode == surface.mode
    assert_same_surface(surface, raised)
    first, second = split(surface, 0.4, axis=axis)
    (u0, u1), (v0, v1) = surface.domain
    for part in (first, second):
        (a0, a1), (b0, b1) = part.domain
        u, v = np.linspace(a0, a1, 41), np.linspace(b0, b1, 37)
        np.testing.assert_allclose(part.evaluate(u, v), surface.evaluate(u, v), atol=1e-12 * scale_of(surface))
    assert first.domain[axis] == (0.0, 0.4) and second.domain[axis] == (0.4, 1.0)
    assert first.domain[1 - axis] == surface.domain[1 - axis]


@given(curves())
def test_bezier_form_is_the_same_curve_with_every_breakpoint_at_multiplicity_p(curve: BSplineCurve) -> None:
    from core import bezier_form

    form = bezier_form(curve)
    p = curve.degree
    breaks = breakpoint_parameters(curve.direction)
    assert form.control_points.shape[0] == (breaks.size - 1) * p + 1
    for value in breaks[1:-1]:
        assert np.count_nonzero(form.knots == value) == p
    assert_same_curve(curve, form, rtol=1e-11)
