"""Per-direction edits written once for curves (axis 0) and surfaces (u = 0, v = 1)."""
from __future__ import annotations

import numpy as np
import pytest

from core.construct.conics import flat_grid
from core.design.examples import SEVEN
from core.design.model import CurveObject, SurfaceObject, moved_keys, with_point, with_weight
from core.edit.axis_edits import (
    AxisError,
    direction_of,
    insert_knot_along,
    remove_knot_along,
    with_degree_along,
    with_knot_moved,
    with_knots_along,
    with_mode_along,
)
from core.geometry.curve import BSplineCurve
from tests.tolerances import mean_bound

CURVE = CurveObject("c", BSplineCurve(SEVEN, 3))
SURFACE = SurfaceObject("s", flat_grid(6, 5, (3, 2)))


def test_a_curve_has_one_axis_and_a_surface_two() -> None:
    assert direction_of(CURVE, 0) is CURVE.curve.direction
    assert direction_of(SURFACE, 1) is SURFACE.surface.directions[1]
    with pytest.raises(AxisError):
        direction_of(CURVE, 1)


def test_degree_and_mode_change_only_their_direction() -> None:
    s = with_degree_along(SURFACE, 1, 3).surface
    assert s.degree == (3, 3) and SURFACE.surface.degree == (3, 2)          # the input is unchanged
    s = with_mode_along(SURFACE, 0, "closed").surface
    assert s.mode == ("closed", "clamped")
    assert with_degree_along(CURVE, 0, 4).curve.degree == 4


def test_knots_along_an_axis_keep_the_other_directions_given_knots() -> None:
    v = np.array([0, 0, 0, 0.2, 0.7, 1, 1, 1.0])
    given = with_knots_along(SURFACE, 1, v)
    moved = with_knot_moved(given, 0, 5, 0.4)
    np.testing.assert_array_equal(moved.surface.knots[1], v)
    assert moved.surface.knots[0][5] == 0.4
    regenerated = with_knots_along(given, 1, None)
    assert regenerated.surface.directions[1].generated


def test_insertion_and_removal_along_v_keep_the_shape() -> None:
    u = np.linspace(0, 1, 13)
    bent = SURFACE.with_geometry(SURFACE.surface.with_point((2, 2), [2.0, 2.0, 1.5]))
    more = insert_knot_along(bent, 1, 0.3)
    assert more.surface.control_net.shape[1] == bent.surface.control_net.shape[1] + 1
    np.testing.assert_allclose(more.surface.evaluate(u, u), bent.surface.evaluate(u, u), atol=1e-12)
    index = int(np.flatnonzero(more.surface.knots[1] == 0.3)[0])
    back, deviation = remove_knot_along(more, 1, index)
    assert deviation < 1e-12
    np.testing.assert_allclose(back.surface.control_net, bent.surface.control_net, atol=1e-12)


def test_a_knot_that_is_not_removable_reports_how_far_the_shape_moves() -> None:
    index = int(np.flatnonzero(CURVE.curve.knots == 0.5)[0])
    smaller, deviation = remove_knot_along(CURVE, 0, index)
    t = np.linspace(0, 1, 2001)
    measured = np.max(np.linalg.norm(smaller.curve.evaluate(t) - CURVE.curve.evaluate(t), axis=1))
    assert deviation >= measured - 1e-9 and deviation > 0.01


def test_greville_abscissae_are_the_knot_averages() -> None:
    d = CURVE.curve.direction
    t = d.knots
    expected = [np.mean(t[i + 1: i + d.degree + 1]) for i in range(d.n_user)]
    np.testing.assert_allclose(d.greville(), expected, rtol=0, atol=2 * mean_bound(d.degree, float(np.abs(t).max())))


def test_moved_keys_name_exactly_the_points_that_moved_or_were_reweighted() -> None:
    moved = with_weight(with_point(SURFACE, (1, 3), [9.0, 9.0, 9.0]), (4, 0), 2.0)
    assert moved_keys(SURFACE, moved) == [(1, 3), (4, 0)]
    assert moved_keys(CURVE, with_point(CURVE, 2, [0.0, 0.0, 0.0])) == [2]
    assert moved_keys(CURVE, with_degree_along(CURVE, 0, 2)) is None      # structure changed


def test_deleting_or_inserting_a_point_keeps_a_double_knot_and_its_kink() -> None:
    """The curve's own knots survive a point edit (one knot fewer or more);
    generated knots stay generated."""
    import numpy as np

    from core.edit.curve_edits import insert_point, remove_point

    knots = [0, 0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1, 1]       # a double knot at 0.5: C1 there
    curve = BSplineCurve(np.column_stack([np.arange(8.0), np.sin(np.arange(8.0)), np.zeros(8)]), 3, knots=knots)
    fewer = remove_point(curve, 1)
    assert fewer.control_points.shape[0] == 7 and np.count_nonzero(fewer.knots == 0.5) == 2
    assert fewer.knots.size == 7 + 3 + 1 and not fewer.direction.generated
    more = insert_point(curve, 6, [5.5, 0.0, 0.0])
    assert more.control_points.shape[0] == 9 and np.count_nonzero(more.knots == 0.5) == 2
    assert np.all(np.diff(more.knots) >= 0) and more.knots.size == 9 + 3 + 1
    plain = BSplineCurve(SEVEN, 3)
    assert remove_point(plain, 3).direction.generated and insert_point(plain, 3, [1, 1, 0]).direction.generated
