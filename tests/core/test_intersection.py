"""Curve-curve intersection by Bézier subdivision against OpenCASCADE's
``Geom2dAPI_InterCurveCurve``, kinks and ends included, in memory linear in the input.

Tolerance: an intersection point is the midpoint of two converged curve points, each a few ulps
of the curves' size per basis term: ``8 (p + 1) eps`` times the size; OCCT's own points are
computed to its 1e-9 intersection tolerance, so the two lists are matched at that distance.
"""
from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from core import BSplineCurve, intersect
from core.errors import SplineError

EPS = np.finfo(float).eps
pytest.importorskip("OCP")


def occt_2d(curve: BSplineCurve):
    from OCP.collections import Array1_double, Array1_gp_Pnt2d, Array1_int
    from OCP.Geom2d import Geom2d_BSplineCurve
    from OCP.gp import gp_Pnt2d

    poles = Array1_gp_Pnt2d(1, len(curve.control_points))
    for i, p in enumerate(curve.control_points):
        poles.SetValue(i + 1, gp_Pnt2d(*map(float, p)))
    values, counts = np.unique(curve.knots, return_counts=True)
    knots, mults = Array1_double(1, len(values)), Array1_int(1, len(values))
    for i, (v, m) in enumerate(zip(values, counts)):
        knots.SetValue(i + 1, float(v))
        mults.SetValue(i + 1, int(m))
    return Geom2d_BSplineCurve(poles, knots, mults, curve.degree)


def test_the_reported_kinked_polylines_meet_at_an_end() -> None:
    a = BSplineCurve([[0, 0, 0], [10, 0, 0], [10, 5, 0]], 1)
    b = BSplineCurve([[9.9, 0, 0], [9.9, -5, 5]], 1)
    hits = intersect(a, b)
    assert len(hits) == 1
    s, t, point = hits[0]
    np.testing.assert_allclose(point, [9.9, 0, 0], rtol=0, atol=16 * EPS * 10)
    assert t == 0.0 and abs(s - 0.495) <= 16 * EPS


@pytest.mark.parametrize("seed", range(4))
def test_random_planar_pairs_find_every_crossing_occt_finds(seed: int) -> None:
    from OCP.Geom2dAPI import Geom2dAPI_InterCurveCurve

    rng = np.random.default_rng(seed)
    for _ in range(10):
        p, q = int(rng.integers(1, 6)), int(rng.integers(1, 6))
        a = BSplineCurve(rng.uniform(-1, 1, (p + int(rng.integers(1, 5)), 2)), p)
        b = BSplineCurve(rng.uniform(-1, 1, (q + int(rng.integers(1, 5)), 2)), q)
        ours = intersect(a, b)
        solver = Geom2dAPI_InterCurveCurve(occt_2d(a), occt_2d(b), 1e-9)
        theirs = [np.array([solver.Point(i).X(), solver.Point(i).Y()]) for i in range(1, solver.NbPoints() + 1)]
        for point in theirs:
            assert any(np.linalg.norm(point - o[2]) <= 1e-8 for o in ours), "a crossing OCCT finds is missing"
        tol = 8 * (max(p, q) + 1) * EPS
        for s, t, point in ours:       # every one reported is a real intersection
            assert np.linalg.norm(a.evaluate([s])[0] - b.evaluate([t])[0]) <= 1e-9
            np.testing.assert_allclose(point, a.evaluate([s])[0], rtol=0, atol=1e-9 + tol)


def test_a_tangency_and_a_shared_end_are_found() -> None:
    parabola = BSplineCurve([[-1, 1], [0, -1], [1, 1]], 2)          # y = 2 x^2 - ... touches y = 0 at x = 0
    line = BSplineCurve([[-1, 0], [1, 0]], 1)
    hits = intersect(parabola, line)
    assert len(hits) == 1 and np.linalg.norm(hits[0][2]) <= 1e-4  # a tangency: to the root of the gap
    joined = intersect(BSplineCurve([[0, 0], [1, 1]], 1), BSplineCurve([[1, 1], [2, 0], [3, 1]], 2))
    assert [(s, t) for s, t, _ in joined] == [(1.0, 0.0)]


def test_two_500_point_cubics_stay_within_linear_memory() -> None:
    rng = np.random.default_rng(7)
    a = BSplineCurve(rng.uniform(-1, 1, (500, 3)), 3)
    b = BSplineCurve(rng.uniform(-1, 1, (500, 3)), 3)
    tracemalloc.start()
    try:
        hits = intersect(a, b)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert peak <= 200e6
    for s, t, _ in hits:
        assert np.linalg.norm(a.evaluate([s])[0] - b.evaluate([t])[0]) <= 1e-9


def test_refusals_are_spline_errors() -> None:
    curve = BSplineCurve([[0, 0], [1, 1]], 1)
    with pytest.raises(SplineError, match="other"):
        intersect(curve, "plane")          # type: ignore[arg-type]
    with pytest.raises(SplineError, match="tolerance"):
        intersect(curve, curve, tolerance=-1.0)
