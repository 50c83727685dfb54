"""Weights spread 1e-12..1e12 evaluate without a RuntimeWarning and to the exact points.

The power-basis fast path rounds the weight function to 0 on such spans (1e-12 beside 1e12: the
monomial coefficients cancel); those spans are redone from the basis functions, so the fast
path's 0/0 was never a result, only a warning that leaked. Reference: exact rational de Boor.
Tolerance: a point is a convex combination of ``p + 1`` control points, each rounded a few
times on the stable path: ``8 (p + 1) eps`` of the control points' size.
"""
from __future__ import annotations

import warnings

import numpy as np

from core import BSplineCurve

from .exact_nurbs import exact_derivatives

EPS = np.finfo(float).eps


def test_weights_1e_minus_12_to_1e12_are_warning_free_and_exact() -> None:
    rng = np.random.default_rng(7)
    checked = 0
    for _ in range(60):
        n = int(rng.integers(3, 9))
        p = int(rng.integers(1, min(n, 6)))
        weights = 10.0 ** rng.choice([-12, 12, 0, -6, 6], n)
        points = rng.uniform(-1, 1, (n, 3))
        curve = BSplineCurve(points, p, weights=weights)
        u = np.linspace(*curve.domain, 33)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            got = curve.evaluate(u)
            derivs = curve.derivatives(u, 2)
            few = curve.derivatives(u[:3], 2)
        assert np.all(np.isfinite(derivs)) and np.all(np.isfinite(few))
        exact = exact_derivatives(points, weights, curve.knots, p, u, 0)[0]
        np.testing.assert_allclose(got, exact, rtol=0, atol=8 * (p + 1) * EPS * np.abs(points).max())
        checked += 1
    assert checked == 60
