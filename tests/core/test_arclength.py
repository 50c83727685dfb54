"""Arc length and its inverse against analytic lengths and scipy.integrate.quad.

The quad integrand is built from scipy's BSpline (homogeneous coordinates and the quotient rule
for NURBS), so the oracle shares no evaluation code with the engine.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from scipy.integrate import quad
from scipy.interpolate import BSpline

from core import BSplineCurve, ParameterError, arc_length, parameter_at_length
from core.construct.conics import circle

from .strategies import curves


def _scipy_speed(curve: BSplineCurve):  # type: ignore[no-untyped-def]
    w = curve.wrapped_weights
    num = BSpline(curve.knots, curve.wrapped_control_points * w[:, None], curve.degree)
    den = BSpline(curve.knots, w, curve.degree)

    def speed(u: float) -> float:
        a, da, v, dv = num(u), num(u, nu=1), den(u), den(u, nu=1)
        return float(np.linalg.norm((da * v - a * dv) / v**2))
    return speed


def _quad_length(curve: BSplineCurve, end: float | None = None) -> float:
    """Length from the domain start to ``end`` by quad, one call per knot span (the speed is
    only piecewise smooth)."""
    low, high = curve.domain
    end = high if end is None else end
    cuts = np.unique(np.concatenate([[low, end], curve.knots[(curve.knots > low) & (curve.knots < end)]]))
    speed = _scipy_speed(curve)
    return sum(quad(speed, a, b, epsabs=0, epsrel=2e-14, limit=200)[0] for a, b in zip(cuts[:-1], cuts[1:]))


@pytest.mark.parametrize("radius", [0.25, 1.0, 3.0, 1e3])
def test_rational_circle_is_two_pi_r(radius: float) -> None:
    assert arc_length(circle(radius)) == pytest.approx(2 * np.pi * radius, rel=1e-14, abs=0)


def test_cusp_and_straight_line_have_their_analytic_lengths() -> None:
    # C'(t) = 3 ((1-2t)^2, 1-2t): a cusp at t = 1/2 and length 2^(3/2) - 1
    cusp = BSplineCurve([[0, 0], [1, 1], [0, 1], [1, 0]], 3)
    assert arc_length(cusp) == pytest.approx(2**1.5 - 1, rel=1e-12, abs=0)
    # out and back along x, turning at t = 1/3 (not a bisection point): 1/3 out, 4/3 back
    turn = BSplineCurve([[0, 0], [1, 0], [-1, 0]], 2)
    assert arc_length(turn) == pytest.approx(5 / 3, rel=1e-12, abs=0)
    assert parameter_at_length(turn, [2 / 3])[0] == pytest.approx(2 / 3, rel=1e-12)
    # unevenly spaced collinear points: the speed varies, the length is the distance
    line = BSplineCurve([[0, 0, 0], [0.1, 0.2, 0.2], [2, 4, 4], [2.5, 5, 5]], 2, weights=[1, 3, 0.5, 1])
    assert arc_length(line) == pytest.approx(7.5, rel=1e-12, abs=0)


@settings(max_examples=25, deadline=None)
@given(curves())
def test_arc_length_matches_quad(curve: BSplineCurve) -> None:
    assert arc_length(curve) == pytest.approx(_quad_length(curve), rel=1e-12, abs=0)


@settings(max_examples=15, deadline=None)
@given(curves())
def test_parameter_at_length_inverts_the_quad_length(curve: BSplineCurve) -> None:
    total = arc_length(curve)
    s = np.linspace(0.0, total, 6)
    u = parameter_at_length(curve, s)
    assert u[0] == curve.domain[0] and u[-1] == pytest.approx(curve.domain[1], abs=1e-12)
    assert np.all(np.diff(u) > 0)
    for target, param in zip(s[1:-1], u[1:-1]):
        assert _quad_length(curve, param) == pytest.approx(target, rel=1e-12, abs=1e-12 * total)


def test_parameter_at_length_on_the_circle_gives_the_angle() -> None:
    radius = 2.0
    s = np.random.default_rng(1).uniform(0, 2 * np.pi * radius, (4, 5))   # any shape of s
    u = parameter_at_length(circle(radius), s)
    assert u.shape == s.shape
    angle = s.ravel() / radius
    expected = radius * np.column_stack([np.cos(angle), np.sin(angle)])
    np.testing.assert_allclose(circle(radius).evaluate(u.ravel()), expected, atol=1e-12, rtol=0)


def test_lengths_outside_the_curve_are_refused_with_the_range() -> None:
    with pytest.raises(ParameterError, match=r"s: arc lengths must lie in \[0, "):
        parameter_at_length(circle(1.0), [1.0, 7.0])
