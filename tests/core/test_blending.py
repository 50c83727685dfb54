"""The uniform cubic blending matrix against independent references: scipy's B-spline basis
(the blending values are N_{i-3..i}(t)), the curve's own evaluation, the textbook values at
u = 0 (1/6, 4/6, 1/6, 0) and the matrix's invariants (rows of the partition of unity)."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core.analysis.blending import UNIFORM_CUBIC_MATRIX, is_uniform_cubic_span, uniform_cubic_span
from core.geometry.curve import BSplineCurve


def wavy(n: int) -> np.ndarray:
    k = np.arange(float(n))
    return np.column_stack([k, np.sin(k), np.cos(2 * k)])


def scipy_basis(knots: np.ndarray, f: int, t: float) -> float:
    return float(np.nan_to_num(BSpline.basis_element(knots[f: f + 5], extrapolate=False)(t), nan=0.0))


def test_matrix_is_the_seed_matrix_and_a_partition_of_unity() -> None:
    # columns sum to [0, 0, 0, 6]: the four blending values add up to 1 for every u
    np.testing.assert_array_equal(UNIFORM_CUBIC_MATRIX.sum(axis=1), [0, 0, 0, 6])
    assert UNIFORM_CUBIC_MATRIX.tolist()[3] == [1, 4, 1, 0]
    with pytest.raises(ValueError):
        UNIFORM_CUBIC_MATRIX[0, 0] = 2.0


@pytest.mark.parametrize("mode", ["open", "closed"])
@pytest.mark.parametrize("t_fraction", [0.0, 0.13, 0.5, 0.77, 0.999])
def test_blending_values_are_scipys_basis_and_blend_to_the_curve(mode: str, t_fraction: float) -> None:
    curve = BSplineCurve(wavy(9), 3, mode=mode)
    a, b = curve.domain
    t = a + t_fraction * (b - a)
    blend = uniform_cubic_span(curve, t)
    assert blend is not None
    expected = [scipy_basis(curve.knots, f, t) for f in blend.point_indices]
    np.testing.assert_allclose(blend.blending, expected, atol=1e-13)
    np.testing.assert_allclose(blend.point, curve.evaluate([t])[0], atol=1e-12)
    np.testing.assert_allclose(blend.monomials, [blend.u**3, blend.u**2, blend.u, 1])


def test_at_a_knot_the_textbook_values() -> None:
    curve = BSplineCurve(wavy(8), 3, mode="open")
    knots = curve.knots
    blend = uniform_cubic_span(curve, float(knots[5]))
    assert blend is not None and blend.span == 5 and blend.u == 0.0
    np.testing.assert_allclose(blend.blending, [1 / 6, 4 / 6, 1 / 6, 0])


def test_rational_curve_blends_homogeneous_points() -> None:
    weights = np.array([1, 2, 0.5, 3, 1, 1, 2, 1.0])
    curve = BSplineCurve(wavy(8), 3, mode="open", weights=weights)
    t = float(np.mean(curve.domain))
    blend = uniform_cubic_span(curve, t)
    assert blend is not None
    np.testing.assert_allclose(blend.point, curve.evaluate([t])[0], atol=1e-12)


def test_clamped_ends_non_uniform_spans_and_other_degrees_have_no_matrix() -> None:
    clamped = BSplineCurve(wavy(9), 3)                                  # knots repeat at the ends
    assert uniform_cubic_span(clamped, clamped.domain[0]) is None
    knots = clamped.knots                                               # 0 0 0 0 1/6 .. 5/6 1 1 1 1
    assert not is_uniform_cubic_span(knots, 4)                          # t_2 = t_3 = t_4 = 0
    assert is_uniform_cubic_span(knots, 6)                              # 1/6 .. 1, equal to rounding
    blend = uniform_cubic_span(clamped, 0.55)
    assert blend is not None and blend.span == 6
    np.testing.assert_allclose(blend.point, clamped.evaluate([0.55])[0], atol=1e-12)
    assert uniform_cubic_span(clamped, 0.1) is None
    uneven = BSplineCurve(wavy(6), 3, mode="open", knots=[0, 1, 2, 3, 4, 4.5, 6, 7, 8, 9])
    assert uniform_cubic_span(uneven, 3.5) is None                      # t_{i+2} = 4.5 breaks the spacing
    assert uniform_cubic_span(BSplineCurve(wavy(6), 2, mode="open"), 2.5) is None
