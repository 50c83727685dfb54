"""Spans of 1e-300 (``reparametrize(curve, (0, 1e-300))``, knots 1e-300 apart) evaluate to the
curve's own points: the power-basis coefficients of such a span are formed in its local
parameter, where no power of the span's length appears (they were ``h^l * N^(l)`` with
``N^(l) ~ h^-l`` overflowing: NaN). The first derivative, ~1e300, is finite.

References: the curve on its original domain (a reparametrization moves no point) and exact
rational de Boor. Tolerance: Horner's rule on ``p + 1`` terms of the control points' size,
``(2p + 3) eps`` of it, the local parameter ``x = (u - mid) / h`` rounded once more.
"""
from __future__ import annotations

import warnings

import numpy as np
import pytest

from core import BSplineCurve
from core.ops.pieces import reparametrize

from .exact_nurbs import exact_derivatives

EPS = np.finfo(float).eps


@pytest.mark.parametrize("domain", [(0.0, 1e-300), (0.0, 1e-320), (-1e-300, 1e-300), (1.0, 1.0 + 4 * EPS)])
def test_a_tiny_domain_moves_no_point(domain: tuple[float, float]) -> None:
    curve = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], 3)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        moved = reparametrize(curve, domain)
        a, b = moved.domain
        x = np.array([0.0, 0.125, 0.25, 0.5, 0.75, 1.0])
        got = moved.evaluate(a + x * (b - a))
    # the parameters a + x (b - a) are rounded: compare with the curve where they really are
    actual = ((a + x * (b - a)) - a) / (b - a)
    tol = (2 * 3 + 5) * EPS * 5
    np.testing.assert_allclose(got, curve.evaluate(actual), rtol=0, atol=tol * 4)
    assert np.all(np.isfinite(got))


def test_knots_1e_300_apart_match_exact_de_boor() -> None:
    points = np.array([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], float)
    knots = np.array([0, 0, 0, 0, 1e-300, 1, 1, 1, 1])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        curve = BSplineCurve(points, 3, knots=knots)
        params = np.array([0.0, 2.5e-301, 5e-301, 1e-300, 0.25, 0.5, 1.0])
        got = curve.derivatives(params, 1)
    exact = exact_derivatives(points, np.ones(5), knots, 3, params, 1)
    np.testing.assert_allclose(got[0], exact[0], rtol=0, atol=11 * EPS * 5)
    assert np.all(np.isfinite(got[1]))
