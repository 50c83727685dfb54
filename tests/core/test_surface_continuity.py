"""Continuity between two surface edges (core.ops.surface_continuity): the halves of a split
surface meet with no gap and no angle; a plane folded about a common edge by a known angle
reports that angle (exact: atan of the rotation), a known lift reports that gap, whichever way
the edges run; bad edge names are refused."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineSurface, SplineError, nearest_edges, reverse, split, surface_continuity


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


def test_the_halves_of_a_split_surface_meet_g1() -> None:
    left, right = split(curved(), 0.4, axis=0)
    c = surface_continuity(left, "u1", right, "u0")
    assert c.g0 < 1e-12 and c.g1 < 1e-9 and c.level() == "G1"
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
