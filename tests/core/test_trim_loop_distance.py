"""The distance in (u, v) to a trimmed surface's exact loops (core.trim.closest.loop_distance)
against closed forms: the unit square's sides and a circle's |q - c| - r. Points near a corner
are the case where the nearest sample of the loop's polygon sits on the other side's pcurve."""
from __future__ import annotations

import numpy as np

from core.construct.conics import circle
from core.geometry.surface import BSplineSurface
from core.trim.classify import ON, classify
from core.trim.closest import loop_distance
from core.trim.model import TrimLoop, domain_loop, oriented_trim

CENTRE, RADIUS = np.array([0.6, 0.4]), 0.15


def face():  # type: ignore[no-untyped-def]
    g = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 4), indexing="ij")
    s = BSplineSurface(np.stack([g[0], g[1], np.zeros((4, 4))], -1), (3, 3))
    return oriented_trim(s, domain_loop(s), [TrimLoop((circle(RADIUS, tuple(CENTRE)),))])


def exact(points: np.ndarray) -> np.ndarray:
    sides = np.minimum.reduce([points[:, 0], 1 - points[:, 0], points[:, 1], 1 - points[:, 1]])
    return np.minimum(np.abs(sides), np.abs(np.linalg.norm(points - CENTRE, axis=1) - RADIUS))


def test_distance_near_the_corners_and_the_hole_is_the_closed_form() -> None:
    rng = np.random.default_rng(7)
    corners = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], float)
    near_corners = corners[rng.integers(0, 4, 200)] + rng.uniform(-0.12, 0.12, (200, 2))
    near_corners = np.clip(near_corners, 0, 1)
    a = rng.uniform(0, 2 * np.pi, 200)
    near_hole = CENTRE + (RADIUS + rng.uniform(-0.05, 0.05, 200))[:, None] * np.column_stack([np.cos(a), np.sin(a)])
    points = np.vstack([near_corners, near_hole])
    chord = 1e-4
    got = loop_distance(face(), points, chord)
    # Newton converges to the foot on the exact pcurve: only its rounding is left (a few ulps of
    # the unit domain, times the Newton system's conditioning near a circle, 1 / r)
    assert np.max(np.abs(got - exact(points))) <= 64 * np.finfo(float).eps / RADIUS


def test_a_point_beside_a_side_near_a_corner_is_on_the_boundary() -> None:
    trimmed = face()
    # 0.01 from the side u = 0, 0.1 from the corner: the polygon's nearest sample is the corner,
    # the start of the side v = 0
    assert classify(trimmed, [0.01], [0.1], tolerance=0.02)[0] == ON
    assert classify(trimmed, [0.0], [0.5], tolerance=1e-3)[0] == ON
