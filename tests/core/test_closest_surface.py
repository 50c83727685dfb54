"""The surface closest point's branch and bound (``core/ops/closest_surface.py``): exact answers on
a sphere, a plane and a creased roof, and never worse than OpenCASCADE's
``GeomAPI_ProjectPointOnSurf`` (plus the edges it does not report) or than dense samples on
random surfaces of every mode and degree, rational or not, with C0 joints (knots of multiplicity
the degree) where a patch's gradient test alone would lose a minimum on the joint.

Tolerance: a distance comes from evaluating the surface at a converged parameter, whose rounding
is a few ulps of its size per basis term, ``8 (p + 1) (q + 1) eps`` times the size; a point on
the surface is found to the square root of that (the distance is flat at its minimum only
to second order, so only the distance is compared there).
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineSurface, closest_point
from core.construct.conics import rational_sphere

EPS = np.finfo(float).eps


def tolerance(surface: BSplineSurface, q: np.ndarray) -> float:
    (pu, pv), size = surface.degree, max(float(np.abs(surface.control_net).max()), float(np.abs(q).max()))
    return 8 * (pu + 1) * (pv + 1) * EPS * size


def test_a_sphere_gives_the_radial_foot_point() -> None:
    rng = np.random.default_rng(41)
    sphere = rational_sphere(2.0)
    for q in rng.uniform(-5, 5, (12, 3)):
        if np.linalg.norm(q) < 0.2:
            continue
        (u, v), point, distance = closest_point(sphere, q)
        tol = tolerance(sphere, q) * 8          # weights sqrt(1/2): the quotient's rounding
        assert abs(distance - abs(np.linalg.norm(q) - 2.0)) <= tol
        np.testing.assert_allclose(point, 2.0 * q / np.linalg.norm(q), rtol=0, atol=np.sqrt(tol))
        np.testing.assert_allclose(sphere.evaluate([u], [v])[0, 0], point, rtol=0, atol=0)


def test_a_plane_gives_the_orthogonal_projection_or_the_nearest_edge_point() -> None:
    rng = np.random.default_rng(42)
    xs = np.linspace(-1, 2, 4)
    net = np.stack([*np.meshgrid(xs, xs, indexing="ij"), np.zeros((4, 4))], axis=2)
    plane = BSplineSurface(net, 3)
    for q in rng.uniform(-3, 4, (12, 3)):
        (u, v), point, distance = closest_point(plane, q)
        foot = np.array([np.clip(q[0], -1, 2), np.clip(q[1], -1, 2), 0.0])
        tol = tolerance(plane, q)
        assert abs(distance - np.linalg.norm(q - foot)) <= tol
        np.testing.assert_allclose(point, foot, rtol=0, atol=np.sqrt(tol))


def test_a_point_above_a_c0_ridge_finds_the_ridge() -> None:
    """Degree 1 across a roof: every patch's gradient points to the ridge (a C0 joint), so the
    ridge must be searched as a line. The nearest point is on the ridge, straight below q."""
    x = np.linspace(0, 3, 4)
    y = np.array([0.0, 1.0, 2.0])
    z = np.array([0.0, 1.0, 0.0])
    net = np.stack([np.repeat(x[:, None], 3, axis=1), np.tile(y, (4, 1)), np.tile(z, (4, 1))], axis=2)
    roof = BSplineSurface(net, (3, 1))
    for qx in (0.4, 1.3, 2.9):
        q = np.array([qx, 1.0, 1.7])
        (u, v), point, distance = closest_point(roof, q)
        assert abs(distance - 0.7) <= tolerance(roof, q)
        assert abs(v - 0.5) <= 8 * EPS


def test_repeated_and_equal_surfaces_give_the_same_answer() -> None:
    rng = np.random.default_rng(43)
    net = rng.uniform(-1, 1, (6, 5, 3))
    first, second = BSplineSurface(net, 3), BSplineSurface(net.copy(), 3)
    for q in rng.uniform(-1.5, 1.5, (4, 3)):
        a, b, c = closest_point(first, q), closest_point(first, q), closest_point(second, q)
        assert a[0] == b[0] == c[0] and a[2] == b[2] == c[2]


def c0_knots(n: int, p: int, rng: np.random.Generator) -> np.ndarray:
    """A clamped knot vector for n points of degree p with one interior knot of multiplicity p."""
    inner = n - p - 1
    if inner < p:
        return np.concatenate([np.zeros(p + 1), np.sort(rng.uniform(0.1, 0.9, inner)), np.ones(p + 1)])
    free = np.sort(rng.uniform(0.1, 0.9, inner - p))
    return np.concatenate([np.zeros(p + 1), np.sort(np.concatenate([free, np.full(p, 0.5)])), np.ones(p + 1)])


@pytest.mark.parametrize("mode", ["clamped", "open", "closed", "c0"])
def test_random_surfaces_never_lose_to_occt_or_to_samples(mode: str) -> None:
    pytest.importorskip("OCP")
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    from core.exchange.occt_geometry import to_geom_surface
    from core.exchange.occt_knots import surface_data

    rng = np.random.default_rng({"clamped": 51, "open": 52, "closed": 53, "c0": 54}[mode])
    for trial in range(6):
        pu, pv = int(rng.integers(1, 6)), int(rng.integers(1, 6))
        nu, nv = pu + int(rng.integers(1, 6)), pv + int(rng.integers(1, 6))
        weights = rng.uniform(0.5, 2.0, (nu, nv)) if trial % 2 else None
        if mode == "c0":
            nu, nv = nu + pu, nv + pv
            weights = rng.uniform(0.5, 2.0, (nu, nv)) if trial % 2 else None
            knots = (c0_knots(nu, pu, rng), c0_knots(nv, pv, rng))
            surface = BSplineSurface(rng.uniform(-1, 1, (nu, nv, 3)), (pu, pv), knots=knots, weights=weights)
        else:
            modes = (mode, ["clamped", "open", "closed"][trial % 3])
            surface = BSplineSurface(rng.uniform(-1, 1, (nu, nv, 3)), (pu, pv), weights=weights, mode=modes)
        geom = to_geom_surface(surface_data(surface))
        (u0, u1), (v0, v1) = surface.domain
        uu, vv = np.linspace(u0, u1, 241), np.linspace(v0, v1, 241)
        grid = surface.evaluate(uu, vv)
        for q in rng.uniform(-1.5, 1.5, (3, 3)):
            (u, v), point, distance = closest_point(surface, q)
            tol = tolerance(surface, q)
            assert abs(np.linalg.norm(surface.evaluate([u], [v])[0, 0] - q) - distance) <= tol
            projection = GeomAPI_ProjectPointOnSurf(gp_Pnt(*q), geom)
            occt = projection.LowerDistance() if projection.NbPoints() else np.inf
            assert distance <= occt + tol
            assert distance <= float(np.linalg.norm(grid - q, axis=-1).min()) + tol
