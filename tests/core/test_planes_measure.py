"""Working planes (three points, fit, projection, rays) and measuring (distance, angle, piece length)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from core import BSplineCurve, arc_length
from core.analysis.measure import MeasureError, angle, curve_piece_length, distance
from core.construct.conics import circle
from core.geometry.planes import Plane, PlaneError, best_fit_plane, curve_plane, is_planar, plane_from_points
from core.transforms import rotate
from tests.tolerances import orthonormal_bound


def test_a_plane_through_three_points_contains_them_and_is_orthonormal() -> None:
    a, b, c = np.array([1.0, 2, 3]), np.array([4.0, 0, 1]), np.array([0.0, -1, 5])
    plane = plane_from_points(a, b, c)
    assert np.abs(plane.signed_distance([a, b, c])).max() < 1e-14
    frame = np.array([plane.u_axis, plane.v_axis, plane.normal])
    assert np.allclose(frame @ frame.T, np.eye(3), rtol=0, atol=orthonormal_bound(3))
    assert np.isclose(np.linalg.det(frame), 1.0)
    assert np.allclose(plane.u_axis, (b - a) / np.linalg.norm(b - a))
    assert np.allclose(np.cross(b - a, c - a) / np.linalg.norm(np.cross(b - a, c - a)), plane.normal)


@pytest.mark.parametrize("points", [
    ([0, 0, 0], [1, 1, 1], [2, 2, 2]), ([0, 0, 0], [0, 0, 0], [1, 0, 0]), ([1, 2, 3], [1, 2, 3], [1, 2, 3]),
    ([0, 0, 0], [1, 1e-14, 0], [2, 0, 0]),
])
def test_collinear_points_fix_no_plane(points) -> None:
    with pytest.raises(PlaneError, match="collinear"):
        plane_from_points(*points)


def test_projection_and_local_coordinates_round_trip() -> None:
    plane = Plane.through([1, 1, 1], [1, 2, 2])
    x = np.random.default_rng(0).normal(size=(30, 3)) * 5
    feet = plane.project(x)
    assert np.abs(plane.signed_distance(feet)).max() < 1e-13
    assert np.allclose(np.cross(x - feet, plane.normal), 0, atol=1e-13)    # along the normal
    assert np.allclose(plane.to_world(plane.to_local(x)), feet, atol=1e-13)
    with pytest.raises(PlaneError, match="normal"):
        Plane.through([0, 0, 0], [0, 0, 0])


def test_a_ray_meets_the_plane_where_the_line_formula_says() -> None:
    plane = Plane.world("xy")
    hit = plane.intersect_ray([1, 2, 5], [1, 0, -2])
    assert np.allclose(hit, [3.5, 2, 0])
    assert plane.intersect_ray([0, 0, 1], [1, 1, 0]) is None                # parallel
    assert plane.intersect_ray([0, 0, 1], [0, 0, 1], both_ways=False) is None
    assert np.allclose(plane.intersect_ray([0, 0, 1], [0, 0, 1]), [0, 0, 0])
    tilted = plane_from_points([0, 0, 1], [1, 0, 2], [0, 1, 1])
    got = tilted.intersect_ray([0.3, 0.4, 9], [0, 0, -1])
    assert abs(tilted.signed_distance(got)) < 1e-14 and np.allclose(got[:2], [0.3, 0.4])


def test_keep_planar_finds_the_plane_of_a_rotated_circle() -> None:
    c = rotate(circle(2.0), [1, 0.5, 0], 0.8)
    plane = curve_plane(c)
    assert plane is not None
    t = np.linspace(*c.domain, 101)
    assert np.abs(plane.signed_distance(c.evaluate(t))).max() < 1e-13
    bent = c.with_point(3, c.control_points[3] + plane.normal * 0.01)
    assert curve_plane(bent) is None and not is_planar(bent.control_points, 1e-3)
    assert is_planar(bent.control_points, 0.02)
    assert curve_plane(BSplineCurve([[0, 0, 0], [1, 1, 1], [2, 2, 2], [3, 3, 3]], 3)) is None  # straight
    assert curve_plane(BSplineCurve([[0, 0], [1, 2], [3, 1]], 2)).normal.tolist() == [0, 0, 1]
    with pytest.raises(PlaneError, match="one line"):
        best_fit_plane([[0, 0, 0], [1, 1, 1], [2, 2, 2]])


def test_distance_and_angle() -> None:
    assert distance([0, 0, 0], [3, 4, 12]) == 13.0
    assert distance([0, 0], [3, 4]) == 5.0
    assert np.isclose(angle([1, 0, 0], [0, 0, 0], [0, 2, 0], degrees=True), 90.0)
    assert np.isclose(angle([1, 0, 0], [0, 0, 0], [1, np.sqrt(3), 0]), np.pi / 3)
    assert angle([1, 0, 0], [0, 0, 0], [-1, 1e-9, 0]) == pytest.approx(np.pi - 1e-9, abs=1e-15)
    with pytest.raises(MeasureError, match="zero length"):
        angle([0, 0, 0], [0, 0, 0], [1, 0, 0])


def test_the_length_of_a_circle_piece_is_radius_times_angle() -> None:
    c = circle(3.0)
    a, b = 0.1, 0.62
    pa, pb = c.evaluate([a, b])
    swept = np.arctan2(pb[1], pb[0]) - np.arctan2(pa[1], pa[0])
    assert curve_piece_length(c, a, b) == pytest.approx(3.0 * (swept % (2 * np.pi)), rel=1e-12)
    assert curve_piece_length(c, b, a) == curve_piece_length(c, a, b)     # a clamped circle: no seam
    closed = BSplineCurve(np.random.default_rng(3).normal(size=(8, 3)), 3, mode="closed")
    low, high = closed.domain
    u, v = low + 0.3 * (high - low), low + 0.8 * (high - low)
    across = curve_piece_length(closed, v, u)
    assert across == pytest.approx(arc_length(closed) - curve_piece_length(closed, u, v), rel=1e-12)
    assert across == pytest.approx(curve_piece_length(closed, v, high) + curve_piece_length(closed, low, u), rel=1e-12)


def test_piece_lengths_add_up_and_match_scipy_quad() -> None:
    rng = np.random.default_rng(4)
    c = BSplineCurve(rng.normal(size=(9, 3)), 3, weights=rng.uniform(0.5, 2, 9))
    cuts = [0.0, 0.13, 0.5, 0.77, 1.0]
    pieces = [curve_piece_length(c, x, y) for x, y in zip(cuts, cuts[1:])]
    assert sum(pieces) == pytest.approx(arc_length(c), rel=1e-12)
    speed = lambda u: float(np.linalg.norm(c.derivatives([u], 1)[1, 0]))       # noqa: E731
    reference, _ = quad(speed, 0.13, 0.77, points=c.knots[4:-4], epsabs=1e-13, epsrel=1e-13, limit=200)
    assert curve_piece_length(c, 0.77, 0.13) == pytest.approx(reference, rel=1e-10)


def test_best_fit_plane_of_a_hundred_thousand_points() -> None:
    """The thin SVD (U is n × 3): the full one would need an n × n matrix, 80 GB here (the press
    on a point of a 10,000-point curve, which asks for its plane, took 2.8 s with it)."""
    rng = np.random.default_rng(3)
    p = rng.random((100_000, 3))
    p[:, 2] = 0.25 * p[:, 0] - 0.5 * p[:, 1] + 2.0                 # on the plane z = x/4 - y/2 + 2
    plane, deviation = best_fit_plane(p)
    normal = np.array([0.25, -0.5, -1.0]) / np.linalg.norm([0.25, -0.5, -1.0])
    assert abs(abs(float(plane.normal @ normal)) - 1.0) < 1e-12 and deviation < 1e-12
