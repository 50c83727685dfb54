"""The vectorised closest-point search (every Bezier piece at once, :mod:`core.ops.closest_curve`)
on the cases a branch and bound finds hardest: a point equidistant from a whole arc (no bound
prunes), points near the centre of curvature (the distance barely convex), parameters far from 0
(Newton's stopping test in the piece's own [0, 1]), high degrees, and the per-curve cache.

References: the exact radius of a NURBS circle, OCCT's ``GeomAPI_ProjectPointOnCurve`` and dense
samples. Tolerance: the distance is evaluated at a converged parameter, ``8 (p + 1) eps`` of the
size (as in test_closest_point.py); a circle's own rounding is a few eps of its radius.
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, closest_point
from core.construct.conics import circle

EPS = np.finfo(float).eps


def test_the_centre_of_a_circle_is_one_radius_from_every_point() -> None:
    for radius in (1e-3, 1.0, 7.5e4):
        c = circle(radius, (0.3, -0.2))
        u, point, distance = closest_point(c, [0.3, -0.2])
        assert abs(distance - radius) <= 16 * EPS * max(radius, 0.3)
        assert c.domain[0] <= u <= c.domain[1]


@pytest.mark.parametrize("degree", [1, 2, 5, 9, 10])
def test_near_the_centre_of_curvature_and_far_parameters(degree: int) -> None:
    pytest.importorskip("OCP")
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
    from OCP.gp import gp_Pnt

    from core.exchange.occt_geometry import to_geom_curve
    from core.exchange.occt_knots import curve_data

    rng = np.random.default_rng(100 + degree)
    n = degree + 4
    inner = np.sort(rng.uniform(0, 1, n - degree - 1))
    knots = 1e6 + np.concatenate([[0] * (degree + 1), inner, [1] * (degree + 1)])
    # a closed-ish loop of radius 1: points near its centre sit near the centre of curvature
    angles = np.linspace(0, 1.8 * np.pi, n)
    points = np.column_stack([np.cos(angles), np.sin(angles), 0.1 * rng.uniform(-1, 1, n)])
    curve = BSplineCurve(points, degree, knots=knots, weights=rng.uniform(0.5, 2, n))
    geom = to_geom_curve(curve_data(curve))
    samples = np.linspace(*curve.domain, 4001)
    dense = curve.evaluate(samples)
    for q in np.column_stack([rng.uniform(-0.4, 0.4, (6, 2)), np.zeros(6)]):
        u, point, distance = closest_point(curve, q)
        tol = 8 * (degree + 1) * EPS * 1e6 * max(1.0, float(np.abs(q).max()))   # parameters near 1e6
        tol = max(tol, 8 * (degree + 1) * EPS * 2)
        np.testing.assert_array_equal(curve.evaluate([u])[0], point)
        projection = GeomAPI_ProjectPointOnCurve(gp_Pnt(*q), geom)
        ends = np.linalg.norm(curve.evaluate(list(curve.domain)) - q, axis=1).min()
        reference = min(projection.LowerDistance() if projection.NbPoints() else np.inf, ends)
        assert distance <= reference + tol
        assert distance <= np.linalg.norm(dense - q, axis=1).min() + tol


def test_the_cache_answers_for_the_curve_asked_not_an_earlier_one() -> None:
    """Many curves in turn (more than the cache holds), each asked twice: the answers are each
    curve's own (a curve built at a freed curve's address must not get its pieces)."""
    rng = np.random.default_rng(5)
    first = {}
    for k in range(40):
        curve = BSplineCurve(rng.uniform(-1, 1, (6, 2)) + k, 3)
        q = np.array([k + 0.1, k - 0.2])
        first[k] = closest_point(curve, q)[2]
        samples = curve.evaluate(np.linspace(*curve.domain, 2001))
        assert first[k] <= np.linalg.norm(samples - q, axis=1).min() + 64 * EPS * (k + 2)
        assert closest_point(curve, q)[2] == first[k]
        del curve
