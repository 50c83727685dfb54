"""Surfaces: scipy design matrices as an oracle, rational partials, normals, modes."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core import BSplineSurface, bezier_surface, surface_curvatures


def _design(knots: np.ndarray, p: int, u: np.ndarray, nu: int = 0) -> np.ndarray:
    n = knots.size - p - 1
    out = np.empty((u.size, n))
    for i in range(n):
        c = np.zeros(n)
        c[i] = 1
        out[:, i] = BSpline(knots, c, p)(u, nu=nu)
    return out


@pytest.mark.parametrize("modes", [("clamped", "clamped"), ("open", "closed"), ("closed", "open")])
@pytest.mark.parametrize("degrees", [(1, 3), (3, 3), (5, 2)])
def test_points_and_partials_match_scipy(modes: tuple[str, str], degrees: tuple[int, int]) -> None:
    rng = np.random.default_rng(sum(degrees))
    net = rng.normal(size=(9, 8, 3))
    s = BSplineSurface(net, degrees, mode=modes)
    (u0, u1), (v0, v1) = s.domain
    u, v = np.linspace(u0, u1, 23), np.linspace(v0, v1, 19)
    (ku, kv), (p, q) = s.knots, s.degree
    wrapped = s.wrapped_control_net
    d = s.derivatives(u, v, 2)
    for k in range(3):
        for l in range(3 - k):
            expected = np.einsum("ai,ijd,bj->abd", _design(ku, p, u, k), wrapped, _design(kv, q, v, l))
            np.testing.assert_allclose(d[k, l], expected, atol=1e-9 * max(1, np.abs(expected).max()))
    np.testing.assert_allclose(s.evaluate(u, v), d[0, 0], atol=1e-12)
    assert np.all(d[2, 1] == 0) and np.all(d[1, 2] == 0)


def test_rational_partials_against_finite_differences() -> None:
    rng = np.random.default_rng(5)
    s = BSplineSurface(rng.normal(size=(6, 7, 3)), (3, 2), weights=rng.uniform(0.5, 3, (6, 7)))
    u, v = np.array([0.21, 0.5, 0.77]), np.array([0.33, 0.62])
    d = s.derivatives(u, v, 2)
    h = 1e-5
    du = (s.evaluate(u + h, v) - s.evaluate(u - h, v)) / (2 * h)
    dv = (s.evaluate(u, v + h) - s.evaluate(u, v - h)) / (2 * h)
    duv = (s.evaluate(u + h, v + h) - s.evaluate(u + h, v - h)
           - s.evaluate(u - h, v + h) + s.evaluate(u - h, v - h)) / (4 * h * h)
    np.testing.assert_allclose(d[1, 0], du, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(d[0, 1], dv, rtol=1e-6, atol=1e-6)
    np.testing.assert_allclose(d[1, 1], duv, rtol=1e-4, atol=1e-4)


def test_clamped_surface_passes_through_corners_and_bezier_patch_matches() -> None:
    rng = np.random.default_rng(6)
    net = rng.normal(size=(4, 3, 3))
    s = BSplineSurface(net, (3, 2))
    corners = s.evaluate([0, 1], [0, 1])
    np.testing.assert_allclose(corners, net[np.ix_([0, -1], [0, -1])], atol=1e-14)
    u = np.linspace(0, 1, 11)
    np.testing.assert_allclose(s.evaluate(u, u), bezier_surface(net, u, u), atol=1e-13)


def test_closed_direction_closes_and_open_direction_does_not() -> None:
    rng = np.random.default_rng(8)
    s = BSplineSurface(rng.normal(size=(6, 7, 3)), 3, mode=("closed", "open"))
    (u0, u1), (v0, v1) = s.domain
    v = np.linspace(v0, v1, 9)
    d0 = s.derivatives([u0], v, 2)
    d1 = s.derivatives([u1], v, 2)
    np.testing.assert_allclose(d0[:, :, 0], d1[:, :, 0], atol=1e-9)       # C^2 seam in u
    ends = s.evaluate(np.linspace(u0, u1, 5), [v0, v1])
    assert np.linalg.norm(ends[:, 0] - ends[:, 1], axis=1).min() > 1e-3    # v stays open


def test_normals_are_unit_and_orthogonal_to_the_partials() -> None:
    rng = np.random.default_rng(9)
    s = BSplineSurface(rng.normal(size=(5, 6, 3)), (2, 3), weights=rng.uniform(0.5, 2, (5, 6)))
    u = v = np.linspace(0, 1, 13)
    n = s.normals(u, v)
    d = s.derivatives(u, v, 1)
    np.testing.assert_allclose(np.linalg.norm(n, axis=2), 1.0, atol=1e-12)
    assert np.abs(np.einsum("abi,abi->ab", n, d[1, 0])).max() < 1e-9
    assert np.abs(np.einsum("abi,abi->ab", n, d[0, 1])).max() < 1e-9


def test_rational_sphere_has_constant_curvature_and_pole_normals() -> None:
    from core.construct.conics import rational_sphere

    sphere = rational_sphere(2.0)
    u = np.linspace(0.01, 0.99, 21)
    v = np.linspace(0, 1, 21)
    pts = sphere.evaluate(u, v)
    np.testing.assert_allclose(np.linalg.norm(pts, axis=2), 2.0, atol=1e-12)
    gauss, mean = surface_curvatures(sphere, u, v)
    np.testing.assert_allclose(gauss, 0.25, atol=1e-8)
    np.testing.assert_allclose(np.abs(mean), 0.5, atol=1e-8)
    normals = sphere.normals([0.0, 1.0], v)            # the poles: a collapsed row of the net
    assert np.all(np.isfinite(normals))
    np.testing.assert_allclose(np.abs(normals[..., 2]), 1.0, atol=1e-4)


@pytest.mark.parametrize("modes", [("clamped", "clamped"), ("open", "closed"), ("closed", "clamped")])
@pytest.mark.parametrize("degrees", [(1, 2), (3, 3), (5, 4), (10, 7)])
@pytest.mark.parametrize("rational", [False, True])
def test_large_grids_take_the_banded_products_and_match_scipy(
        modes: tuple[str, str], degrees: tuple[int, int], rational: bool) -> None:
    # grids big enough for the blocked banded products (not the small dense fallback), with
    # sorted, reversed and shuffled parameters
    rng = np.random.default_rng(sum(degrees) + rational)
    net = rng.normal(size=(41, 33, 3))
    weights = rng.uniform(0.3, 3.0, size=(41, 33)) if rational else None
    s = BSplineSurface(net, degrees, mode=modes, weights=weights)
    (u0, u1), (v0, v1) = s.domain
    u = np.linspace(u0, u1, 307)
    v = np.concatenate([np.linspace(v0, v1, 150), [v0, v1]])
    (ku, kv), (p, q) = s.knots, s.degree
    homogeneous = s.homogeneous_net()
    for uu, vv in ((u, v), (u[::-1], v), (rng.permutation(u), rng.permutation(v))):
        bu = BSpline.design_matrix(uu, ku, p).toarray()
        bv = BSpline.design_matrix(vv, kv, q).toarray()
        h = np.einsum("ai,ijd,bj->abd", bu, homogeneous, bv, optimize=True)
        expected = h[..., :3] / h[..., 3:] if rational else h
        np.testing.assert_allclose(s.evaluate(uu, vv), expected, atol=1e-11, rtol=1e-11)
