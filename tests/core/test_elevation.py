"""Degree elevation against OpenCASCADE's ``Geom_BSplineCurve/Surface.IncreaseDegree`` on knot
vectors with close knots (where elevation by Bézier pieces and A5.8 removal lost the shape), and
the operations that elevate (make_compatible, join).

Tolerances: every raised control point is a sum of convex combinations (Prautzsch--Piper with
the Oslo algorithm, ``q = p + t`` levels of ``p + 1`` terms), so its rounding error is at most
about ``(p + q + 2) eps`` times the largest control point; OCCT's own result carries a like
error, and a rational object's Cartesian points divide by weights (``w_max / w_min``).
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface, elevate_degree, join
from core.construct.compatible import make_compatible
from core.exchange.occt_geometry import curve_data_of, surface_data_of, to_geom_curve, to_geom_surface
from core.exchange.occt_knots import curve_data, curve_from_data, surface_data, surface_from_data
from core.ops.degree import elevation_map

from .exact_nurbs import exact_derivatives

EPS = np.finfo(float).eps
pytest.importorskip("OCP")


def elevation_tolerance(p: int, times: int, scale: float, weight_ratio: float = 1.0) -> float:
    q = p + times
    return 2 * times * (p + q + 2) * EPS * scale * weight_ratio


def occt_elevated_curve(curve: BSplineCurve, times: int) -> BSplineCurve:
    geom = to_geom_curve(curve_data(curve))
    geom.IncreaseDegree(curve.degree + times)
    return curve_from_data(curve_data_of(geom))


def close_knot_curve(rng: np.random.Generator, p: int, gap: float, rational: bool) -> BSplineCurve:
    """Clamped, degree ``p``, two or three interior knots ``gap`` apart (a short span) plus others."""
    centre = float(rng.uniform(0.2, 0.8))
    interior = np.sort(np.concatenate([[centre, centre + gap], rng.uniform(0.05, 0.95, 3)]))
    knots = np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
    n = knots.size - p - 1
    weights = rng.uniform(0.3, 3.0, n) if rational else None
    return BSplineCurve(rng.uniform(-10, 10, (n, 3)), p, knots=knots, weights=weights)


def test_the_reported_degree_9_curve_with_knots_1e_4_apart_keeps_its_shape() -> None:
    points = [[10 * np.cos(i), 10 * np.sin(2 * i)] for i in range(12)]
    curve = BSplineCurve(points, 9, knots=[0] * 10 + [0.5, 0.5001] + [1] * 10)
    raised = elevate_degree(curve, 1)
    reference = occt_elevated_curve(curve, 1)
    np.testing.assert_array_equal(raised.knots, reference.knots)
    scale = float(np.abs(curve.control_points).max())
    np.testing.assert_allclose(raised.control_points, reference.control_points[:, :2], rtol=0,
                               atol=elevation_tolerance(9, 1, scale))
    # and on the curve itself, against exact rational de Boor of the original
    u = np.linspace(0.45, 0.55, 41)
    exact = exact_derivatives(curve.control_points, curve.weights, curve.knots, 9, u, 0)[0]
    np.testing.assert_allclose(raised.evaluate(u), exact, rtol=0, atol=64 * 10 * EPS * scale)


@pytest.mark.parametrize("p", range(1, 10))
@pytest.mark.parametrize("gap", [1e-2, 1e-4, 1e-6, 1e-9])
def test_clamped_curves_with_close_knots_match_occt(p: int, gap: float) -> None:
    rng = np.random.default_rng(1000 * p + int(-np.log10(gap)))
    for rational in (False, True):
        curve = close_knot_curve(rng, p, gap, rational)
        for times in range(1, min(2, 10 - p) + 1):
            raised, reference = elevate_degree(curve, times), occt_elevated_curve(curve, times)
            np.testing.assert_array_equal(raised.knots, reference.knots)
            w = curve.weights
            tol = elevation_tolerance(p, times, float(np.abs(curve.control_points).max()), w.max() / w.min())
            np.testing.assert_allclose(raised.control_points, reference.control_points, rtol=0, atol=tol)
            np.testing.assert_allclose(raised.weights, reference.weights, rtol=0,
                                       atol=elevation_tolerance(p, times, w.max()))


@pytest.mark.parametrize("mode", ["open", "closed"])
@pytest.mark.parametrize("p", range(1, 10))
def test_open_and_closed_curves_keep_their_shape_exactly(mode: str, p: int) -> None:
    """Against exact rational de Boor of the original curve (OCCT clamps an open curve's
    result elsewhere and numbers a periodic one's points from another seam)."""
    rng = np.random.default_rng(77 + p)
    n = p + 5
    knots = np.sort(rng.uniform(0, 1, n + p + 1 if mode == "open" else 0))
    curve = (BSplineCurve(rng.uniform(-10, 10, (n, 2)), p, knots=knots, weights=rng.uniform(0.5, 2, n))
             if mode == "open" else
             BSplineCurve(rng.uniform(-10, 10, (n, 2)), p, mode="closed", weights=rng.uniform(0.5, 2, n)))
    raised = elevate_degree(curve, 1)
    assert raised.mode == ("closed" if mode == "closed" else "clamped") and raised.degree == p + 1
    low, high = curve.domain
    u = np.linspace(low, high, 23)
    exact = exact_derivatives(_stored_points(curve), _stored_weights(curve), curve.knots, p, u, 0)[0]
    scale, w = float(np.abs(curve.control_points).max()), curve.weights
    # evaluation of the raised curve: de Boor of degree p + 1, rational quotient
    tol = elevation_tolerance(p, 1, scale, w.max() / w.min()) + 4 * (p + 2) * EPS * scale * w.max() / w.min()
    np.testing.assert_allclose(raised.evaluate(u), exact, rtol=0, atol=tol)
    if mode == "closed":
        occt = occt_elevated_curve(curve, 1)
        np.testing.assert_allclose(raised.evaluate(u), occt.evaluate(u)[:, :2], rtol=0, atol=2 * tol)


def _stored_points(curve: BSplineCurve) -> np.ndarray:
    p = curve.degree
    pts = curve.control_points
    return np.vstack([pts, pts[:p]]) if curve.mode == "closed" else pts


def _stored_weights(curve: BSplineCurve) -> np.ndarray:
    p = curve.degree
    w = curve.weights
    return np.concatenate([w, w[:p]]) if curve.mode == "closed" else w


@pytest.mark.parametrize("mode", ["clamped", "open", "closed"])
def test_the_elevation_map_is_a_convex_combination(mode: str) -> None:
    """Every raised point is a convex combination of old ones (so nothing is amplified)."""
    rng = np.random.default_rng(3)
    for p in range(1, 10):
        n = p + 7
        knots = np.sort(rng.uniform(0, 1, n + p + 1)) if mode == "open" else None
        curve = BSplineCurve(rng.random((n, 2)), p, knots=knots, mode=mode if mode != "open" else "open")
        matrix = elevation_map(curve.direction, 1).matrix.toarray()
        assert matrix.min() >= -EPS
        np.testing.assert_allclose(matrix.sum(axis=1), 1.0, rtol=0, atol=(2 * p + 4) * EPS)


def test_random_surfaces_match_occt_in_both_directions() -> None:
    rng = np.random.default_rng(11)
    for trial in range(12):
        pu, pv = int(rng.integers(1, 8)), int(rng.integers(1, 8))
        ku = np.concatenate([np.zeros(pu + 1), np.sort(rng.uniform(0, 1, 3)), [0.5, 0.5 + 10.0 ** -rng.integers(2, 9)],
                             np.ones(pu + 1)])
        ku = np.sort(ku)
        kv = np.concatenate([np.zeros(pv + 1), np.sort(rng.uniform(0, 1, 2)), np.ones(pv + 1)])
        nu, nv = ku.size - pu - 1, kv.size - pv - 1
        weights = rng.uniform(0.3, 3, (nu, nv)) if trial % 2 else None
        surface = BSplineSurface(rng.uniform(-10, 10, (nu, nv, 3)), (pu, pv), knots=(ku, kv), weights=weights)
        raised = elevate_degree(elevate_degree(surface, 1, axis=0), 2, axis=1)
        geom = to_geom_surface(surface_data(surface))
        geom.IncreaseDegree(pu + 1, pv + 2)
        reference = surface_from_data(surface_data_of(geom))
        for a, b in zip(raised.knots, reference.knots):
            np.testing.assert_array_equal(a, b)
        w = surface.weights
        tol = elevation_tolerance(max(pu, pv), 3, float(np.abs(surface.control_net).max()), w.max() / w.min())
        np.testing.assert_allclose(raised.control_net, reference.control_net, rtol=0, atol=tol)


def test_make_compatible_and_join_keep_a_close_knot_curve() -> None:
    """Both go through elevation: a degree-9 curve with knots 1e-6 apart beside a line."""
    rng = np.random.default_rng(8)
    curve = close_knot_curve(rng, 9, 1e-6, rational=False)
    line = BSplineCurve([curve.control_points[-1], curve.control_points[-1] + [1.0, 2.0, 3.0]], 1)
    scale = float(np.abs(curve.control_points).max())
    first, second = make_compatible([curve, line])
    u = np.linspace(0, 1, 201)
    tol = elevation_tolerance(9, 1, scale) + 32 * 10 * EPS * scale
    np.testing.assert_allclose(first.evaluate(u), curve.evaluate(u), rtol=0, atol=tol)
    np.testing.assert_allclose(second.evaluate(u), line.evaluate(u), rtol=0, atol=tol)
    joined, breaks = join([curve, line], with_parameters=True)
    for piece, (a, b) in zip((curve, line), zip(breaks[:-1], breaks[1:])):
        np.testing.assert_allclose(joined.evaluate(a + u * (b - a)), piece.evaluate(u), rtol=0, atol=tol)
