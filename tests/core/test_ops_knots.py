"""Knot insertion, refinement and removal (core.ops): shape kept, closed curves stay closed,
removal after insertion gives the original back, deviations measured, refusals change nothing."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.interpolate as si
from hypothesis import assume, given
from hypothesis import strategies as st

from core import (
    BSplineCurve,
    BSplineSurface,
    KnotMultiplicityError,
    KnotRemovalError,
    NotAKnotError,
    ParameterError,
    PointCountError,
    insert_knot,
    refine_knots,
    remove_knot,
)
from core.construct.conics import circle
from core.edit.curve_edits import remove_knot as remove_knot_at_index

from .ops_helpers import assert_same_curve, assert_same_surface, interior_value, scale_of
from .strategies import curves

# four decimals: knots either coincide exactly or lie well apart (near-coincident ones snap)
wheres = st.floats(0.0, 1.0).map(lambda w: round(w, 4))


def room_for(curve: BSplineCurve, value: float) -> int:
    """How many more times ``value`` may be inserted (interior: up to p)."""
    period = curve.knots[curve.degree:curve.stored_count] if curve.mode == "closed" else curve.knots
    if curve.mode == "closed" and value == curve.domain[1]:
        value = curve.domain[0]                 # the end of a period is its seam, the start
    return curve.degree - int(np.count_nonzero(period == value))


@given(curves(), wheres, st.integers(1, 3))
def test_insertion_keeps_the_shape_and_the_mode(curve: BSplineCurve, where: float, times: int) -> None:
    value = interior_value(curve, where)
    times = min(times, room_for(curve, value))
    assume(not (times < 1))
    refined = insert_knot(curve, value, times)
    assert refined.control_points.shape[0] == curve.control_points.shape[0] + times
    assert refined.mode == curve.mode and refined.degree == curve.degree
    assert_same_curve(curve, refined)


@given(curves(modes=("closed",)), wheres)
def test_a_closed_curve_stays_closed_across_the_period(curve: BSplineCurve, where: float) -> None:
    value = interior_value(curve, where)
    assume(not (room_for(curve, value) < 1))
    refined = insert_knot(curve, value)
    low, high = curve.domain
    outside = np.linspace(low - 2 * (high - low), high + 2 * (high - low), 301)   # wraps by the period
    np.testing.assert_allclose(refined.evaluate(outside), curve.evaluate(outside), atol=1e-12 * scale_of(curve))
    d = refined.derivatives([low, high], max(curve.degree - 1, 0))
    np.testing.assert_allclose(d[:, 0], d[:, 1], atol=1e-9 * max(1.0, float(np.abs(d).max())))


def test_insertion_matches_fitpack() -> None:
    rng = np.random.default_rng(11)
    for mode in ("clamped", "open"):
        curve = BSplineCurve(rng.uniform(-3, 3, (9, 3)), 4, mode=mode)
        for value in (0.13, 0.5, 0.87):
            t, c, _ = si.insert(value, (curve.knots, list(curve.control_points.T), 4))
            ours = insert_knot(curve, value)
            np.testing.assert_allclose(ours.knots, t, atol=1e-15)
            np.testing.assert_allclose(ours.control_points, np.asarray(c).T[:10], atol=1e-13)


@given(curves(), st.lists(wheres, min_size=1, max_size=5))
def test_refinement_equals_one_insertion_after_another(curve: BSplineCurve, wheres: list[float]) -> None:
    values = [interior_value(curve, w) for w in wheres]
    counts = {v: values.count(v) for v in values}
    assume(not (any(room_for(curve, v) < k for v, k in counts.items())))
    refined = refine_knots(curve, values)
    one_by_one = curve
    for v in sorted(values):
        one_by_one = insert_knot(one_by_one, v)
    np.testing.assert_allclose(refined.control_points, one_by_one.control_points, atol=1e-12 * scale_of(curve))
    assert_same_curve(curve, refined)


def test_a_value_a_rounding_error_from_a_knot_is_that_knot() -> None:
    curve = BSplineCurve(np.random.default_rng(16).random((6, 2)), 3)
    refined = insert_knot(curve, 1 / 3 + 1e-17)
    assert np.count_nonzero(refined.knots == 1 / 3) == 2
    assert_same_curve(curve, refined)


def test_insertion_refusals_name_the_rule() -> None:
    curve = BSplineCurve([[0, 0], [1, 2], [2, -1], [3, 2], [4, 0]], 2, knots=[0, 0, 0, 0.5, 0.5, 1, 1, 1])
    with pytest.raises(KnotMultiplicityError, match="multiplicity 2"):
        insert_knot(curve, 0.5)
    with pytest.raises(ParameterError, match=r"domain \[0.0, 1.0\]"):
        insert_knot(curve, 1.5)
    with pytest.raises(KnotMultiplicityError):
        insert_knot(curve, 0.0)                                  # clamped end already p + 1


@pytest.mark.parametrize("mode", [("clamped", "closed"), ("open", "clamped"), ("closed", "open")])
@pytest.mark.parametrize("axis", [0, 1])
def test_surface_insertion_per_direction_keeps_the_surface(mode: tuple[str, str], axis: int) -> None:
    rng = np.random.default_rng(12)
    surface = BSplineSurface(rng.uniform(-2, 2, (6, 7, 3)), (3, 2), mode=mode, weights=rng.uniform(0.5, 2, (6, 7)))
    refined = insert_knot(surface, 0.37, times=2, axis=axis)
    assert refined.mode == surface.mode
    assert refined.control_net.shape[axis] == surface.control_net.shape[axis] + 2
    assert refined.control_net.shape[1 - axis] == surface.control_net.shape[1 - axis]
    assert_same_surface(surface, refined)
    back, deviation = remove_knot(refined, 0.37, times=2, axis=axis)
    assert deviation < 1e-12 * scale_of(surface)
    np.testing.assert_allclose(back.control_net, surface.control_net, atol=1e-9 * scale_of(surface))


@given(curves(), wheres.filter(lambda w: 0 < w < 1), st.integers(1, 3))
@pytest.mark.slow
def test_removing_inserted_knots_gives_the_original_back(curve: BSplineCurve, where: float, times: int) -> None:
    value = interior_value(curve, where)
    times = min(times, room_for(curve, value))
    assume(not (times < 1))
    refined = insert_knot(curve, value, times)
    back, deviation = remove_knot(refined, value, times)
    scale = scale_of(curve)
    assert deviation <= 1e-9
    np.testing.assert_allclose(back.knots, curve.knots, atol=1e-12 * max(1.0, float(np.abs(curve.knots).max())))
    np.testing.assert_allclose(back.control_points, curve.control_points, atol=1e-8 * scale)
    np.testing.assert_allclose(back.weights, curve.weights, atol=1e-8 * float(curve.weights.max()))
    assert back.mode == curve.mode


def test_a_needed_knot_is_refused_with_its_deviation_and_nothing_changes() -> None:
    c = circle()
    before = (c.control_points.copy(), c.knots.copy(), c.weights.copy())
    with pytest.raises(KnotRemovalError) as refused:
        remove_knot(c, 0.25)
    np.testing.assert_array_equal(c.control_points, before[0])
    np.testing.assert_array_equal(c.knots, before[1])
    np.testing.assert_array_equal(c.weights, before[2])
    assert refused.value.tolerance == 1e-9 and refused.value.deviation > 0.01
    # tolerance=None removes it anyway; the deviation is the one refused, and it bounds (and
    # nearly equals) a much denser independent measurement
    smaller, deviation = remove_knot(c, 0.25, tolerance=None)
    assert smaller.control_points.shape[0] == c.control_points.shape[0] - 1
    assert deviation <= refused.value.deviation * (1 + 1e-12)
    u = np.linspace(0, 1, 200001)
    measured = float(np.abs(np.linalg.norm(smaller.evaluate(u), axis=1) - 1).max())
    true_distance = float(np.linalg.norm(smaller.evaluate(u) - c.evaluate(u), axis=1).max())
    assert measured <= true_distance * (1 + 1e-9)
    assert true_distance <= deviation * (1 + 1e-12) and deviation <= true_distance * (1 + 1e-6)
    assert remove_knot(c, 0.25, tolerance=2 * deviation)[1] == pytest.approx(deviation)


def test_removal_within_a_loose_tolerance_reports_the_measured_change() -> None:
    c = BSplineCurve(np.array([[0, 0], [1, 3], [2, -1], [3, 3], [4, -1], [5, 2], [6, 0]], float), 3)
    smaller, deviation = remove_knot(c, 0.5, tolerance=10.0)
    u = np.linspace(0, 1, 100001)
    true_distance = float(np.linalg.norm(smaller.evaluate(u) - c.evaluate(u), axis=1).max())
    assert true_distance <= deviation * (1 + 1e-12) and deviation <= true_distance * (1 + 1e-6)
    np.testing.assert_allclose(smaller.evaluate([0, 1]), c.evaluate([0, 1]), atol=1e-12)   # ends kept
    with pytest.raises(KnotRemovalError):
        remove_knot(c, 0.5, tolerance=0.5 * deviation)


def test_removal_refusals_name_the_rule() -> None:
    c = BSplineCurve(np.random.default_rng(13).random((6, 2)), 3)
    with pytest.raises(NotAKnotError, match="not a knot"):
        remove_knot(c, 0.3)
    with pytest.raises(NotAKnotError):
        remove_knot(c, 0.0)                                      # an end, not interior
    with pytest.raises(NotAKnotError, match="multiplicity 1"):
        remove_knot(c, 1 / 3, times=2)
    smallest_loop = BSplineCurve(np.random.default_rng(14).random((4, 2)), 3, mode="closed")
    with pytest.raises(PointCountError, match="needs at least 4"):
        remove_knot(smallest_loop, 0.5)


def test_the_ruler_removes_knots_of_closed_curves_by_index() -> None:
    curve = BSplineCurve(np.random.default_rng(15).random((7, 3)), 3, mode="closed")
    refined = insert_knot(curve, 0.3)
    index = int(np.flatnonzero(refined.knots == 0.3)[0])
    back = remove_knot_at_index(refined, index)
    assert back.mode == "closed"
    assert_same_curve(curve, back, rtol=1e-10)


def test_an_open_high_degree_curve_gets_its_points_back_not_just_its_shape() -> None:
    # one span, ten basis functions: the end ones are tiny there, so a least-squares refit would
    # find the shape but not the points; A5.8 recovers both
    curve = BSplineCurve(np.random.default_rng(17).uniform(-10, 10, (10, 2)), 9, mode="open")
    back, _ = remove_knot(insert_knot(curve, 0.75), 0.75)
    np.testing.assert_allclose(back.control_points, curve.control_points, atol=1e-10 * scale_of(curve))
