"""Derivatives of every order on every evaluation path against exact rational de Boor
(tests/core/exact_nurbs.py), on knot vectors with short spans beside multiple knots.

Paths: sorted parameters (power basis, per-span blocks), unsorted (gathered), one parameter at
a time and a handful (basis functions, A3.4), rational and not. The measure is the one the
issue states: the error relative to the largest value of that order among the parameters
asked. Tolerance: each path sums O(p) terms of one rounding each, in O(p) levels, so
``8 (p + 1)^2 eps`` (2e-13 at degree 10, inside the 1e-12 asked for).
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface
from core.geometry.basis import local_basis_derivatives

from .exact_nurbs import exact_derivatives

EPS = np.finfo(float).eps


def tolerance(p: int) -> float:
    return 8 * (p + 1) ** 2 * EPS


def relative_errors(values: np.ndarray, exact: np.ndarray) -> np.ndarray:
    order = exact.shape[0] - 1
    scale = np.abs(exact).reshape(order + 1, -1).max(axis=1)
    return np.abs(values - exact).reshape(order + 1, -1).max(axis=1) / np.where(scale > 0, scale, 1.0)


def issue_curve_degree_6() -> BSplineCurve:
    knots = [-0.2802, -0.2776, -0.2508, -0.1495, -0.0818, -0.0419, 0.0, 0.1478, 0.2328, 0.4901, 0.4946,
             0.4946, 0.4946, 0.4946, 0.7538, 0.8542, 1.0, 1.1595, 1.2223, 1.2375, 1.2953, 1.3313, 1.4378]
    return BSplineCurve([[np.cos(i), np.sin(2 * i)] for i in range(16)], 6, knots=knots)


def short_span_beside_8_fold_knot(rational: bool) -> BSplineCurve:
    knots = [0.0] * 10 + [0.2] + [0.5] * 8 + [0.5 + 1.3e-5, 0.8] + [1.0] * 10
    n = len(knots) - 10
    weights = np.linspace(0.5, 2.0, n) if rational else None
    return BSplineCurve([[np.cos(i), np.sin(2 * i)] for i in range(n)], 9, knots=knots, weights=weights)


def paths(curve: BSplineCurve, u: np.ndarray, order: int) -> dict[str, np.ndarray]:
    """The same parameters through every evaluation path (fresh curves: no cached coefficients)."""
    def fresh() -> BSplineCurve:
        return BSplineCurve(curve.control_points, curve.degree, knots=curve.knots,
                            weights=curve.weights if curve.is_rational else None)

    shuffled = np.random.default_rng(0).permutation(u.size)
    warm = fresh()
    warm.evaluate(np.linspace(*curve.domain, 64))              # power coefficients exist now
    return {
        "sorted": fresh().derivatives(np.sort(u), order)[:, np.argsort(np.argsort(u))],
        "unsorted": fresh().derivatives(u[shuffled], order)[:, np.argsort(shuffled)],
        "one at a time": np.stack([fresh().derivatives([x], order)[:, 0] for x in u], axis=1),
        "power basis, few": np.stack([warm.derivatives([x], order)[:, 0] for x in u], axis=1),
        "power basis, all": warm.derivatives(u, order),
    }


@pytest.mark.parametrize("asked", ["pair", "distinct knots"])
def test_the_degree_6_curve_of_the_report(asked: str) -> None:
    curve = issue_curve_degree_6()
    low, high = curve.domain
    knots = np.unique(curve.knots)
    u = np.array([0.4901, 0.5]) if asked == "pair" else knots[(knots >= low) & (knots <= high)]
    exact = exact_derivatives(curve.control_points, curve.weights, curve.knots, 6, u, 6)
    for name, values in paths(curve, u, 6).items():
        assert relative_errors(values, exact).max() <= tolerance(6), name


@pytest.mark.parametrize("rational", [False, True])
def test_a_short_span_beside_an_8_fold_knot(rational: bool) -> None:
    curve = short_span_beside_8_fold_knot(rational)
    u = np.array([0.2, 0.5, 0.5 + 0.4e-5, 0.5 + 1.3e-5, 0.6])
    exact = exact_derivatives(curve.control_points, curve.weights, curve.knots, 9, u, 9)
    for name, values in paths(curve, u, 9).items():
        assert relative_errors(values, exact).max() <= tolerance(9), name
    for name, values in paths(curve, u[1:4], 9).items():      # only the short span's values
        exact_short = exact[:, 1:4]
        assert relative_errors(values, exact_short).max() <= tolerance(9), name


@pytest.mark.parametrize("seed", range(24))
def test_random_curves_with_short_spans_on_every_path(seed: int) -> None:
    rng = np.random.default_rng(seed)
    p = int(rng.integers(1, 11))
    v, gap = float(rng.uniform(0.1, 0.85)), 10.0 ** -rng.uniform(2, 7)
    mult = int(rng.integers(1, p + 1))
    interior = np.sort(np.concatenate([rng.uniform(0, 1, 3), [v] * mult, [v + gap]]))
    knots = np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
    n = knots.size - p - 1
    weights = rng.uniform(0.5, 2.0, n) if seed % 2 else None
    curve = BSplineCurve(rng.uniform(-1, 1, (n, 3)), p, knots=knots, weights=weights)
    u = np.concatenate([[v, v + gap / 3, v + gap], rng.uniform(0, 1, 3)])
    exact = exact_derivatives(curve.control_points, curve.weights, curve.knots, p, u, p + 1)
    for name, values in paths(curve, u, p + 1).items():
        assert relative_errors(values, exact).max() <= tolerance(p), name


@pytest.mark.parametrize("seed", range(12))
def test_basis_function_derivatives_are_exact(seed: int) -> None:
    """The basis derivatives every surface and the power conversion use (A3.3 on unit
    coefficients): exact de Boor with the unit vectors as control points gives them exactly."""
    rng = np.random.default_rng(100 + seed)
    p = int(rng.integers(1, 11))
    v, gap = float(rng.uniform(0.1, 0.85)), 10.0 ** -rng.uniform(2, 7)
    interior = np.sort(np.concatenate([rng.uniform(0, 1, 2), [v] * int(rng.integers(1, p + 1)), [v + gap]]))
    knots = np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
    n = knots.size - p - 1
    u = np.array([v, v + gap / 2, float(rng.uniform(0, 1))])
    exact = exact_derivatives(np.eye(n), np.ones(n), knots, p, u, p)       # (p+1, m, n)
    spans = BSplineCurve(np.zeros((n, 2)), p, knots=knots).direction.spans(u)
    local = local_basis_derivatives(knots, p, spans, u, p)                   # (p+1, m, p+1)
    for m, s in enumerate(spans):
        window = exact[:, m, s - p:s + 1]
        scale = np.abs(window).max(axis=1, keepdims=True)
        assert np.all(np.abs(local[:, m] - window) <= tolerance(p) * np.where(scale > 0, scale, 1.0))


def test_surface_partials_of_a_short_span_are_exact() -> None:
    """A non-rational surface's partials are products of the two directions' basis
    derivatives; along a row of constant v they are the curve's through the v-contracted points."""
    rng = np.random.default_rng(5)
    p = 7
    ku = np.concatenate([np.zeros(p + 1), [0.3, 0.5, 0.5, 0.5 + 2e-6, 0.7], np.ones(p + 1)])
    kv = np.concatenate([np.zeros(3), [0.5], np.ones(3)])
    nu, nv = ku.size - p - 1, kv.size - 3
    surface = BSplineSurface(rng.uniform(-1, 1, (nu, nv, 3)), (p, 2), knots=(ku, kv))
    v = 0.0                                          # N_j(v) = (1, 0, ...): the row is exact
    u = np.array([0.5, 0.5 + 1e-6, 0.5 + 2e-6, 0.6])
    partials = surface.derivatives(u, [v], p)[:, 0, :, 0]                    # d^k/du^k, (p+1, m, 3)
    row = surface.control_net[:, 0]
    exact = exact_derivatives(row, np.ones(nu), ku, p, u, p)
    assert relative_errors(partials, exact).max() <= tolerance(p)
