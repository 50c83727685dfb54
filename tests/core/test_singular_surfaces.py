"""Normals and curvatures at poles and collapsed rows, as limits.

References are analytic: a sphere has K = 1/r^2, H = -1/r along the outward normal and radial
normals; the exact torus and cylinder have their textbook curvatures.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core import surface_curvatures
from core.construct.conics import cylinder, rational_sphere, rational_torus, revolve

NEAR_POLES = np.array([0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-3, 2e-3, 0.25, 0.5, 1 - 1e-9, 1 - 1e-5, 1.0])
AROUND = np.linspace(0.0, 1.0, 13)


def _outward(points: np.ndarray, normals: np.ndarray, centre_to_point: np.ndarray) -> np.ndarray:
    """The orientation of the normals relative to ``centre_to_point`` (unit), one sign for all."""
    signs = np.sign(np.einsum("...i,...i->...", normals, centre_to_point))
    assert np.all(signs == signs.flat[0])
    return signs.flat[0] * normals


@pytest.mark.parametrize("radius", [0.5, 3.0, 40.0])
def test_sphere_curvatures_and_normals_everywhere_including_the_poles(radius: float) -> None:
    sphere = rational_sphere(radius)
    points = sphere.evaluate(NEAR_POLES, AROUND)
    radial = points / np.linalg.norm(points, axis=-1, keepdims=True)
    normals = _outward(points, sphere.normals(NEAR_POLES, AROUND), radial)
    np.testing.assert_allclose(normals, radial, atol=1e-9, rtol=0)
    gauss, mean = surface_curvatures(sphere, NEAR_POLES, AROUND)
    np.testing.assert_allclose(gauss, 1 / radius**2, rtol=1e-9, atol=0)
    np.testing.assert_allclose(np.abs(mean), 1 / radius, rtol=1e-9, atol=0)


def test_issue_reproductions_at_the_pole() -> None:
    gauss, _ = surface_curvatures(rational_sphere(3.0), [0.0, 0.5], np.linspace(0, 1, 9))
    np.testing.assert_allclose(gauss, 1 / 9, rtol=1e-9)
    normals = rational_sphere(3.0).normals([0.0], np.linspace(0, 1, 9))
    np.testing.assert_allclose(np.abs(normals[..., 2]), 1.0, rtol=0, atol=1e-12)


@settings(max_examples=30, deadline=None)
@given(st.floats(0.1, 50.0), st.lists(st.floats(0.0, 1.0), min_size=1, max_size=6),
       st.lists(st.floats(0.0, 1.0), min_size=1, max_size=6), st.sampled_from([0.0, 1.0]))
def test_a_points_result_does_not_depend_on_the_rest_of_the_grid(
        radius: float, us: list[float], vs: list[float], pole: float) -> None:
    """Equal to rounding: the same formulas run per point (a few ulps of the grid products, which
    the conditioning of K near a pole, ~ eps / d^2, magnifies to 1e-12 at d = 4e-3)."""
    sphere = rational_sphere(radius)
    u, v = np.array([pole] + us), np.array(vs)
    normals = sphere.normals(u, v)
    gauss, mean = surface_curvatures(sphere, u, v)
    for i in range(u.size):
        alone_k, alone_h = surface_curvatures(sphere, u[i:i + 1], v[:1])
        np.testing.assert_allclose(sphere.normals(u[i:i + 1], v[:1])[0, 0], normals[i, 0], atol=1e-13)
        np.testing.assert_allclose([alone_k[0, 0], alone_h[0, 0]], [gauss[i, 0], mean[i, 0]], rtol=1e-10)
    assert np.all(np.isfinite(gauss)) and np.all(np.isfinite(normals))


def test_exact_torus_has_its_textbook_curvatures() -> None:
    major, minor = 2.0, 0.5
    torus = rational_torus(major, minor)
    u, v = np.linspace(0, 1, 41), np.linspace(0, 1, 23)
    points = torus.evaluate(u, v)
    rho = np.hypot(points[..., 0], points[..., 1])
    cos_phi = (rho - major) / minor
    centre = np.stack([major * points[..., 0] / rho, major * points[..., 1] / rho, 0 * rho], axis=-1)
    radial = (points - centre) / minor
    normals = torus.normals(u, v)
    orientation = np.sign(np.einsum("...i,...i->...", normals, radial).flat[0])
    np.testing.assert_allclose(orientation * normals, radial, atol=1e-9)
    gauss, mean = surface_curvatures(torus, u, v)
    np.testing.assert_allclose(gauss, cos_phi / (minor * (major + minor * cos_phi)), atol=1e-9)
    expected_mean = -(major + 2 * minor * cos_phi) / (2 * minor * (major + minor * cos_phi))
    np.testing.assert_allclose(orientation * mean, expected_mean, atol=1e-9)


def test_exact_cylinder_is_flat_along_and_curved_across() -> None:
    surface = cylinder(1.5, 2.0)
    u, v = np.linspace(0, 1, 17), np.linspace(0, 1, 5)
    points = surface.evaluate(u, v)
    radial = points * [1, 1, 0] / 1.5
    orientation = np.sign(np.einsum("...i,...i->...", surface.normals(u, v), radial).flat[0])
    np.testing.assert_allclose(orientation * surface.normals(u, v), radial, atol=1e-12)
    gauss, mean = surface_curvatures(surface, u, v)
    np.testing.assert_allclose(gauss, 0.0, atol=1e-12)
    np.testing.assert_allclose(orientation * mean, -1 / 3, atol=1e-12)


def test_cone_apex_has_no_limit_but_its_neighbourhood_is_regular() -> None:
    """At the apex the isolines' normals disagree: NaN there and only there."""
    cone = revolve([[0, 2], [1, 0]], [1, 1], 1, [0, 0, 1, 1])
    u, v = np.array([0.0, 1e-4, 0.5, 1.0]), np.linspace(0, 1, 5)
    normals = cone.normals(u, v)
    gauss, mean = surface_curvatures(cone, u, v)
    assert np.all(np.isnan(normals[0])) and np.all(np.isnan(gauss[0])) and np.all(np.isnan(mean[0]))
    assert np.all(np.isfinite(normals[1:])) and np.all(np.isfinite(mean[1:]))
    np.testing.assert_allclose(gauss[1:], 0.0, atol=1e-9)
