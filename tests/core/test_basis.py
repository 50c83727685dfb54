"""Basis functions: textbook values, scipy as an oracle, and the defining invariants."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import BSpline

from core import basis_functions, generate_knots

from .strategies import random_knots


def test_nurbs_book_example_2_3() -> None:
    knots = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    row = basis_functions(knots, 2, [2.5]).toarray()[0]
    assert row[2] == pytest.approx(1 / 8, abs=1e-15)
    assert row[3] == pytest.approx(6 / 8, abs=1e-15)
    assert row[4] == pytest.approx(1 / 8, abs=1e-15)
    assert np.count_nonzero(row) == 3


def test_uniform_cubic_matches_the_lecture_formula() -> None:
    # seed 001: b_0,4(t) on knots 0..4, piece by piece
    t = np.array([0.5, 1.5, 2.5, 3.5])
    expected = np.array([t[0] ** 3 / 6,
                         (-3 * t[1] ** 3 + 12 * t[1] ** 2 - 12 * t[1] + 4) / 6,
                         (3 * t[2] ** 3 - 24 * t[2] ** 2 + 60 * t[2] - 44) / 6,
                         (-t[3] ** 3 + 12 * t[3] ** 2 - 48 * t[3] + 64) / 6])
    knots = np.arange(-3, 8, dtype=float)  # domain [0, 4], N_3 has support [0, 4]
    got = basis_functions(knots, 3, t).toarray()[:, 3]
    np.testing.assert_allclose(got, expected, atol=1e-14)


def _scipy_basis(knots: np.ndarray, p: int, u: np.ndarray, nu: int) -> np.ndarray:
    n = knots.size - p - 1
    out = np.empty((u.size, n))
    for i in range(n):
        c = np.zeros(n)
        c[i] = 1.0
        out[:, i] = BSpline(knots, c, p, extrapolate=False)(u, nu=nu)
    # scipy takes the left limit at the domain end: as we do
    return out


@pytest.mark.parametrize("kind", ["clamped", "open", "multiple"])
@pytest.mark.parametrize("p", range(1, 11))
def test_against_scipy_with_derivatives(kind: str, p: int) -> None:
    rng = np.random.default_rng(100 * p + len(kind))
    n = p + 1 + int(rng.integers(0, 9))
    knots = random_knots(rng, n, p, kind)
    low, high = knots[p], knots[n]
    inner = knots[(knots >= low) & (knots <= high)]
    u = np.concatenate([rng.uniform(low, high, 200), inner, [low, high]])
    for nu in range(0, min(p, 4) + 1):
        ours = basis_functions(knots, p, u, derivative=nu).toarray()
        ref = _scipy_basis(knots, p, u, nu)
        scale = max(1.0, np.abs(ref).max())
        np.testing.assert_allclose(ours, ref, atol=1e-10 * scale, rtol=0)


@given(p=st.integers(1, 10), extra=st.integers(0, 8), seed=st.integers(0, 10**6),
       kind=st.sampled_from(["clamped", "open", "multiple"]))
def test_partition_of_unity_nonnegativity_and_local_support(p: int, extra: int, seed: int,
                                                            kind: str) -> None:
    rng = np.random.default_rng(seed)
    n = p + 1 + extra
    knots = random_knots(rng, n, p, kind)
    u = np.sort(rng.uniform(knots[p], knots[n], 64))
    matrix = basis_functions(knots, p, u).toarray()
    np.testing.assert_allclose(matrix.sum(axis=1), 1.0, atol=1e-12)
    assert (matrix >= -1e-14).all()
    # N_i,p vanishes outside [t_i, t_{i+p+1})
    i = np.arange(n)
    outside = (u[:, None] < knots[i][None, :]) | (u[:, None] > knots[i + p + 1][None, :])
    assert np.all(matrix[outside] == 0)
    assert np.all(np.count_nonzero(matrix, axis=1) <= p + 1)


def test_derivatives_of_basis_sum_to_zero() -> None:
    knots = generate_knots(12, 5, "open")
    u = np.linspace(knots[5], knots[12], 77)
    for k in range(1, 6):
        total = basis_functions(knots, 5, u, derivative=k).toarray().sum(axis=1)
        np.testing.assert_allclose(total, 0.0, atol=1e-8)


def test_right_limit_inside_left_limit_at_end() -> None:
    knots = [0, 0, 1, 2, 2]        # p = 1, n = 3
    at_knot = basis_functions(knots, 1, [1.0]).toarray()[0]
    np.testing.assert_array_equal(at_knot, [0, 1, 0])
    at_end = basis_functions(knots, 1, [2.0]).toarray()[0]
    np.testing.assert_array_equal(at_end, [0, 0, 1])
    slope_end = basis_functions(knots, 1, [2.0], derivative=1).toarray()[0]
    np.testing.assert_array_equal(slope_end, [0, -1, 1])  # left limit of the last span
