"""Continuity between two surface edges (core.ops.surface_continuity): the halves of a split
surface meet with no gap and no angle; a plane folded about a common edge by a known angle
reports that angle (exact: atan of the rotation), a known lift reports that gap, whichever way
the edges run; bad edge names are refused."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface, SplineError, nearest_edges, reverse, revolve, split, surface_continuity


def curved() -> BSplineSurface:
    x, y = np.meshgrid(np.linspace(0, 3, 5), np.linspace(0, 2, 4), indexing="ij")
    return BSplineSurface(np.dstack([x, y, 0.3 * np.sin(x) * np.cos(y) + 0.1 * x * y]), 3)


def folded(angle: float, lift: float = 0.0) -> tuple[BSplineSurface, BSplineSurface]:
    """A: the unit square in z = 0 (u along x); B leaves A's edge x = 1 at ``angle`` above the
    plane, lifted by ``lift`` in z (B's u along -y, its v from the edge outwards)."""
    s, y = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 1, 4), indexing="ij")
    a = BSplineSurface(np.dstack([s, y, 0 * s]), (2, 3))
    t, w = np.meshgrid(np.linspace(1, 0, 4), np.linspace(0, 1, 3), indexing="ij")
    b = BSplineSurface(np.dstack([1 + w * np.cos(angle), t, w * np.sin(angle) + lift]), (3, 2))
    return a, b


def test_the_halves_of_a_split_surface_meet_g2() -> None:
    left, right = split(curved(), 0.4, axis=0)                      # inside a span of a cubic: C2 there
    c = surface_continuity(left, "u1", right, "u0")
    assert c.g0 < 1e-12 and c.g1 < 1e-9 and c.g2 < 1e-9 and c.level() == "G2"
    assert nearest_edges(left, right) == ("u1", "u0")


@pytest.mark.parametrize("degrees", [2.1, 30.0, 120.0])
def test_a_fold_reports_its_angle_and_a_lift_its_gap(degrees: float) -> None:
    angle = np.radians(degrees)
    a, b = folded(angle, lift=1e-3)
    c = surface_continuity(a, "u1", b, "v0", samples=17)
    assert c.g0 == pytest.approx(1e-3, abs=1e-12)
    assert c.g1 == pytest.approx(min(angle, np.pi - angle), abs=1e-12)    # between the tangent planes
    assert c.level(distance=1e-2) == "G0"
    assert nearest_edges(a, b) == ("u1", "v0")
    turned = surface_continuity(a, "u1", reverse(b, axis=0), "v0")          # the other edge runs the other way
    assert turned.g0 == pytest.approx(1e-3, abs=1e-12) and turned.g1 == pytest.approx(c.g1, abs=1e-12)


def test_bad_edges_are_named() -> None:
    a, b = folded(0.3)
    with pytest.raises(SplineError, match="edge_b"):
        surface_continuity(a, "u1", b, "left")
    with pytest.raises(SplineError, match="samples"):
        surface_continuity(a, "u1", b, "v0", samples=1)


# --------------------------------------------------------------------------- G2: normal curvature
def cylinder(radius: float, angle: float = np.pi) -> BSplineSurface:
    """The exact rational cylinder x^2 + y^2 = r^2, 0 <= z <= 3 (u along z, v around from +x)."""
    return revolve(BSplineCurve(np.array([[radius, 0.0, 0.0], [radius, 0.0, 3.0]]), 1), (0, 0, 0), (0, 0, 1), angle)


def test_two_pieces_of_a_cylinder_meet_g2() -> None:
    a, b = split(cylinder(2.0), 0.4, axis=1)
    c = surface_continuity(a, "v1", b, "v0")
    assert c.g0 < 1e-12 and c.g1 < 1e-12 and c.g2 < 1e-12 and c.skipped == 0
    assert c.level() == "G2"


@pytest.mark.parametrize("radius", [0.5, 2.0, 7.0])
def test_a_plane_tangent_to_a_cylinder_is_g1_with_the_curvature_jump_one_over_r(radius: float) -> None:
    """The plane x = r, y <= 0, touches the cylinder along its ruling y = 0: the same tangent
    plane, but normal curvature 1/r around the cylinder against 0 on the plane."""
    cyl = cylinder(radius, np.pi / 2)                                  # edge v0: the ruling (r, 0, z)
    z, y = np.meshgrid(np.linspace(0, 3, 3), np.linspace(0, -1.5, 3), indexing="ij")
    plane = BSplineSurface(np.dstack([np.full_like(z, radius), y, z]), (2, 2))
    c = surface_continuity(cyl, "v0", plane, "v0")
    assert c.g0 < 1e-12 and c.g1 < 1e-12
    assert c.g2 == pytest.approx(1 / radius, rel=1e-12)
    assert c.level() == "G1"
    assert surface_continuity(plane, "v0", cyl, "v0").g2 == pytest.approx(1 / radius, rel=1e-12)   # symmetric


def test_a_hemisphere_on_a_cylinder_of_its_radius_is_g1_not_g2() -> None:
    """Along the equator the sphere's normal curvature is 1/r in every direction, the
    cylinder's 1/r around and 0 along its axis, which is the cross-boundary direction."""
    r = 1.5
    w = np.sqrt(0.5)
    quarter = BSplineCurve(np.array([[r, 0, 0], [r, 0, r], [0, 0, r]]), 2, weights=[1, w, 1])  # equator to pole
    cap = revolve(quarter, (0, 0, 0), (0, 0, 1))
    tube = revolve(BSplineCurve(np.array([[r, 0, -2.0], [r, 0, 0.0]]), 1), (0, 0, 0), (0, 0, 1))
    assert nearest_edges(cap, tube) == ("u0", "u1")
    c = surface_continuity(cap, "u0", tube, "u1", samples=25)
    assert c.g0 < 1e-12 and c.g1 < 1e-12 and c.skipped == 0
    assert c.g2 == pytest.approx(1 / r, rel=1e-12) and c.level() == "G1"


def test_two_pieces_of_a_sphere_meet_g2_except_at_the_poles_they_skip() -> None:
    """Two lunes of a sphere share a meridian (pole to pole): umbilic everywhere, so G2; the
    poles themselves (S_v = 0 there) have no tangent frame and are counted as skipped."""
    r = 2.0
    w = np.sqrt(0.5)
    half = BSplineCurve(np.array([[0, 0, -r], [r, 0, -r], [r, 0, 0], [r, 0, r], [0, 0, r]]), 2,
                        weights=[1, w, 1, w, 1], knots=[0, 0, 0, 0.5, 0.5, 1, 1, 1])
    first, second = split(revolve(half, (0, 0, 0), (0, 0, 1), 4.0), 0.55, axis=1)
    c = surface_continuity(first, "v1", second, "v0", samples=21)
    assert c.g0 < 1e-12 and c.g1 < 1e-9 and c.skipped == 2
    assert c.g2 < 1e-9 and c.level() == "G2"


def test_two_planes_at_an_angle_have_no_curvature_jump_but_are_only_g0() -> None:
    a, b = folded(0.2)
    c = surface_continuity(a, "u1", b, "v0")
    assert c.level() == "G0" and c.g2 < 1e-12              # two planes: no curvature, but an angle
