"""Proportional editing: falloff factors, dragged rows, and X / Y / Z symmetry."""
from __future__ import annotations

import numpy as np
import pytest

from core.edit.proportional import (
    ProportionalError,
    falloff,
    net_line,
    proportional_factors,
    proportional_offsets,
    symmetric_partners,
)
from core.errors import PointIndexError


def test_the_falloffs_match_their_formulas() -> None:
    x = np.array([0.0, 0.25, 0.5, 0.999, 1.0, 3.0])
    assert falloff(x, "constant").tolist() == [1, 1, 1, 1, 0, 0]
    assert np.allclose(falloff(x, "linear"), [1, 0.75, 0.5, 0.001, 0, 0])
    s = 1 - x[:4]
    assert np.allclose(falloff(x, "smooth")[:4], 3 * s**2 - 2 * s**3) and falloff(x, "smooth")[4] == 0
    # the smooth falloff has zero slope at both ends (finite differences)
    h = 1e-6
    assert abs(falloff(h, "smooth") - 1) < 1e-10 and falloff(1 - h, "smooth") < 1e-10


def test_factors_along_a_line_of_points() -> None:
    points = np.column_stack([np.arange(7.0), np.zeros(7), np.zeros(7)])
    f = proportional_factors(points, 3, radius=2.0, kind="linear")
    assert np.allclose(f, [0, 0, 0.5, 1, 0.5, 0, 0])
    assert np.allclose(proportional_factors(points, [0, 6], 2.0, "linear"), [1, 0.5, 0, 0, 0, 0.5, 1])
    assert proportional_factors(points, 3, 0.0).tolist() == [0, 0, 0, 1, 0, 0, 0]


def test_a_dragged_row_of_a_net_carries_its_neighbour_rows() -> None:
    i, j = np.meshgrid(np.arange(5.0), np.arange(4.0), indexing="ij")
    net = np.stack([i, j, np.zeros_like(i)], axis=-1)
    row = net_line(net.shape[:2], 0, 2)
    assert row == [(2, 0), (2, 1), (2, 2), (2, 3)]
    f = proportional_factors(net, row, radius=1.5, kind="constant")
    assert np.array_equal(f, np.repeat([[0], [1], [1], [1], [0]], 4, axis=1).astype(float))
    offsets = proportional_offsets(net, row, [0, 0, 1.0], radius=2.0, kind="linear")
    assert np.allclose(offsets[:, 0, 2], [0, 0.5, 1, 0.5, 0])


def test_symmetry_moves_the_mirrored_points_and_keeps_a_symmetric_net_symmetric() -> None:
    x = np.array([-2.0, -1.0, 0.0, 1.0, 2.0])
    i, j = np.meshgrid(x, x, indexing="ij")
    net = np.stack([i, j, 0.1 * (i**2 + j**2)], axis=-1)
    partners = symmetric_partners(net, (0, 1), "xy")
    assert {k for k, _ in partners} == {(4, 1), (0, 3), (4, 3)}
    delta = np.array([0.3, 0.2, 0.5])
    moved = net + proportional_offsets(net, (0, 1), delta, radius=1.2, kind="smooth", symmetry="xy")
    assert np.allclose(moved[0, 1] - net[0, 1], delta)
    assert np.allclose(moved[4, 3] - net[4, 3], [-0.3, -0.2, 0.5])
    mirrored_x = moved[::-1] * [-1, 1, 1]
    mirrored_y = moved[:, ::-1] * [1, -1, 1]
    assert np.allclose(moved, mirrored_x) and np.allclose(moved, mirrored_y)


def test_a_point_on_the_plane_has_no_partner_and_tolerance_matters() -> None:
    points = np.array([[0.0, 1, 0], [1, 0, 0], [-1.001, 0, 0]])
    assert symmetric_partners(points, 0, "x") == []
    assert symmetric_partners(points, 1, "x") == []
    assert [k for k, _ in symmetric_partners(points, 1, "x", tolerance=0.01)] == [(2,)]


@pytest.mark.parametrize("call, error, message", [
    (lambda p: proportional_factors(p, 0, -1.0), ProportionalError, "radius"),
    (lambda p: proportional_factors(p, 0, 1.0, "sharp"), ProportionalError, "falloff"),
    (lambda p: proportional_factors(p, 9, 1.0), PointIndexError, "outside"),
    (lambda p: proportional_factors(p, [], 1.0), PointIndexError, "no control point"),
    (lambda p: symmetric_partners(p, 0, "w"), ProportionalError, "axes"),
    (lambda p: proportional_offsets(p, 0, [1, np.nan, 0], 1.0), ProportionalError, "delta"),
])
def test_bad_settings_are_refused(call, error, message: str) -> None:
    with pytest.raises(error, match=message):
        call(np.zeros((3, 3)))
