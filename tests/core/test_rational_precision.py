"""NURBS curves at extreme weight ratios, against exact rational arithmetic.

The reference is the homogeneous de Boor triangle evaluated in fractions (tests/core/exact_nurbs.py),
so it is correct to the last bit and shares no code with the engine.
"""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core import BSplineCurve
from core.geometry.rational import FAST_WEIGHT_RATIO, rational_basis_derivatives, unstable_spans

from .exact_nurbs import exact_derivatives

TOLERANCE = 1e-13


def _exact(curve: BSplineCurve, u: np.ndarray, order: int) -> np.ndarray:
    return exact_derivatives(curve.wrapped_control_points, curve.wrapped_weights, curve.knots,
                             curve.degree, curve.parameters(u), order)


def _relative_errors(curve: BSplineCurve, got: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """Per derivative order k: the largest error over the sample relative to the larger of the
    largest value and ``diam(P) / (domain width)^k``, the size a k-th derivative has on the scale
    of the control polygon (so the vanishing third derivative of a nearly polynomial curve is
    measured against the curve, not against itself)."""
    err = np.linalg.norm(got - ref, axis=2).max(axis=1)
    points = curve.wrapped_control_points
    diameter = np.linalg.norm(points.max(axis=0) - points.min(axis=0))
    low, high = curve.domain
    polygon_scale = diameter / (high - low) ** np.arange(got.shape[0])
    return err / np.maximum(np.linalg.norm(ref, axis=2).max(axis=1), polygon_scale)


@st.composite
def spread_weight_curves(draw: st.DrawFn) -> BSplineCurve:
    """Weights log-uniform in [10^-e, 10^e] for e up to 8: ratios from 1 to 1e16."""
    p = draw(st.integers(1, 10))
    n = draw(st.integers(p + 1, p + 6))
    exponent = draw(st.floats(0.0, 8.0))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    weights = 10.0 ** rng.uniform(-exponent, exponent, n)
    mode = draw(st.sampled_from(["clamped", "open", "closed"]))
    return BSplineCurve(rng.uniform(-5, 5, (n, draw(st.sampled_from([2, 3])))), p,
                        weights=weights, mode=mode)


@settings(max_examples=60, deadline=None)
@given(spread_weight_curves(), st.integers(0, 2**32 - 1))
@pytest.mark.slow
def test_values_and_derivatives_match_exact_homogeneous_de_boor(curve: BSplineCurve, seed: int) -> None:
    rng = np.random.default_rng(seed)
    low, high = curve.domain
    inner = curve.knots[(curve.knots >= low) & (curve.knots <= high)]
    u = np.concatenate([rng.uniform(low, high, 10), inner])
    for params in (np.sort(u), u):                                   # block and gather paths
        errors = _relative_errors(curve, curve.derivatives(params, 3), _exact(curve, params, 3))
        assert np.all(errors <= TOLERANCE), errors
    assert np.array_equal(curve.evaluate(u), curve.derivatives(u, 0)[0])


@settings(max_examples=60, deadline=None)
@given(spread_weight_curves())
def test_clamped_ends_are_the_end_control_points_bit_for_bit(curve: BSplineCurve) -> None:
    clamped = curve.with_mode("clamped")
    ends = clamped.evaluate(list(clamped.domain))
    assert np.array_equal(ends, clamped.control_points[[0, -1]])


def test_issue_reproduction_ends_exactly_at_the_last_point() -> None:
    curve = BSplineCurve([[0, 0], [1, 1], [2, 0]], 2, weights=[1, 1e6, 1e-3])
    assert curve.evaluate([1.0]).tolist() == [[2.0, 0.0]]
    assert curve.evaluate([0.0]).tolist() == [[0.0, 0.0]]


def test_one_heavy_point_mixes_fast_and_fallback_spans() -> None:
    """Spans away from the heavy point keep the fast path; all of them are exact."""
    rng = np.random.default_rng(5)
    n, p = 30, 3
    weights = np.ones(n)
    weights[15] = 1e8
    curve = BSplineCurve(rng.normal(size=(n, 3)), p, weights=weights)
    flags = unstable_spans(curve.span_basis.spans, p, curve.wrapped_weights)
    assert 0 < flags.sum() < flags.size
    u = np.sort(rng.uniform(0, 1, 4000))
    check = u[::100]
    got = curve.derivatives(u, 3)[:, ::100]
    assert np.all(_relative_errors(curve, got, _exact(curve, check, 3)) <= TOLERANCE)


def test_fast_path_and_basis_form_agree_below_the_ratio() -> None:
    rng = np.random.default_rng(6)
    for p in range(1, 11):
        n = p + 8
        weights = FAST_WEIGHT_RATIO ** rng.uniform(0, 1, n)
        curve = BSplineCurve(rng.normal(size=(n, 2)), p, weights=weights)
        u = np.sort(rng.uniform(0, 1, 500))
        basis = curve.span_basis
        spans = basis.spans[basis.locate(u)]
        stable = rational_basis_derivatives(curve.knots, p, spans, u, curve.control_points,
                                            curve.weights, 3)
        assert np.all(_relative_errors(curve, curve.derivatives(u, 3), stable) <= TOLERANCE)
