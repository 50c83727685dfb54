"""The global closest point of curves and surfaces against OpenCASCADE's
``GeomAPI_ProjectPointOnCurve / Surf`` and against dense samples.

OCCT reports interior extrema only (a foot point on an end or an edge of the domain is not one of
them), so the reference distance is the smaller of OCCT's and the ends' / edges'. Tolerance: both
distances come from evaluating the object at a converged parameter, whose rounding is a few ulps
of its size per basis term, ``8 (p + 1) eps`` times the size.
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface, closest_point
from core.exchange.occt_geometry import to_geom_curve, to_geom_surface
from core.exchange.occt_knots import curve_data, surface_data

EPS = np.finfo(float).eps
pytest.importorskip("OCP")


def size_of(points: np.ndarray, q: np.ndarray) -> float:
    return max(float(np.abs(points).max()), float(np.abs(q).max()))


def test_the_reported_polyline_point_lies_on_the_curve() -> None:
    curve = BSplineCurve([[0, 0], [100, 0], [50.9, 0.5], [50.5, 0.5]], 1)
    u, point, distance = closest_point(curve, [50.7, 0])
    assert distance <= 8 * EPS * 100
    np.testing.assert_allclose(point, [50.7, 0.0], rtol=0, atol=8 * EPS * 100)
    np.testing.assert_allclose(curve.evaluate([u])[0], point, rtol=0, atol=0)


@pytest.mark.parametrize("mode", ["clamped", "open", "closed"])
def test_random_curves_match_occt_and_beat_every_sample(mode: str) -> None:
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
    from OCP.gp import gp_Pnt

    rng = np.random.default_rng({"clamped": 1, "open": 2, "closed": 3}[mode])
    for trial in range(10):
        p = int(rng.integers(1, 9))
        n = p + int(rng.integers(1, 7))
        weights = rng.uniform(0.5, 2.0, n) if trial % 2 else None
        curve = BSplineCurve(rng.uniform(-1, 1, (n, 3)), p, mode=mode, weights=weights)
        geom = to_geom_curve(curve_data(curve))
        for q in rng.uniform(-1.5, 1.5, (2, 3)):
            u, point, distance = closest_point(curve, q)
            tol = 8 * (p + 1) * EPS * size_of(curve.control_points, q)
            assert abs(np.linalg.norm(curve.evaluate([u])[0] - q) - distance) <= tol
            projection = GeomAPI_ProjectPointOnCurve(gp_Pnt(*q), geom)
            ends = np.linalg.norm(curve.evaluate(list(curve.domain)) - q, axis=1).min()
            reference = min(projection.LowerDistance() if projection.NbPoints() else np.inf, ends)
            assert distance <= reference + tol
            assert distance >= reference - tol, "closer than OCCT's global minimum: a wrong point"
            samples = np.linspace(*curve.domain, 2001)
            assert distance <= np.linalg.norm(curve.evaluate(samples) - q, axis=1).min() + tol


@pytest.mark.parametrize("mode", ["clamped", "closed", "open"])
def test_random_surfaces_match_occt_and_beat_every_sample(mode: str) -> None:
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    rng = np.random.default_rng({"clamped": 11, "closed": 12, "open": 13}[mode])
    for trial in range(4):
        pu, pv = int(rng.integers(1, 5)), int(rng.integers(1, 5))
        nu, nv = pu + int(rng.integers(1, 4)), pv + int(rng.integers(1, 4))
        weights = rng.uniform(0.5, 2.0, (nu, nv)) if trial % 2 else None
        surface = BSplineSurface(rng.uniform(-1, 1, (nu, nv, 3)), (pu, pv), weights=weights, mode=(mode, "clamped"))
        geom = to_geom_surface(surface_data(surface))
        (u0, u1), (v0, v1) = surface.domain
        uu, vv = np.linspace(u0, u1, 201), np.linspace(v0, v1, 201)
        for q in rng.uniform(-1.5, 1.5, (2, 3)):
            (u, v), point, distance = closest_point(surface, q)
            tol = 8 * (pu + 1) * (pv + 1) * EPS * size_of(surface.control_net, q)
            projection = GeomAPI_ProjectPointOnSurf(gp_Pnt(*q), geom)
            edges = [surface.evaluate(uu, [v0, v1]), surface.evaluate([u0, u1], vv)]
            edge = min(float(np.linalg.norm(e - q, axis=-1).min()) for e in edges)
            occt = projection.LowerDistance() if projection.NbPoints() else np.inf
            assert distance <= occt + tol and distance <= edge + tol
            samples = np.linalg.norm(surface.evaluate(uu, vv) - q, axis=-1).min()
            assert distance <= samples + tol


def test_bad_points_are_refused_with_a_spline_error() -> None:
    from core.errors import SplineError

    curve = BSplineCurve([[0, 0], [1, 1], [2, 0]], 2)
    for bad in ([1.0], [np.nan, 0.0], "here"):
        with pytest.raises(SplineError, match="point"):
            closest_point(curve, bad)
    with pytest.raises(SplineError, match="geometry"):
        closest_point("curve", [0.0, 0.0])     # type: ignore[arg-type]
