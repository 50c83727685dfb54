"""The 2-D basis function of a net point against independent references: scipy's 1-D B-spline
basis (outer product), the surface's own evaluation of a net that is 1 at the point and 0
elsewhere (the rational form, closed wrapping), partition of unity and the support rectangle."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core.errors import PointIndexError
from core.geometry.surface import BSplineSurface
from core.geometry.surface_basis import surface_point_basis

RNG = np.random.default_rng(12)


def scipy_basis(knots: np.ndarray, degree: int, f: int, t: np.ndarray) -> np.ndarray:
    coefficients = np.zeros(knots.size - degree - 1)
    coefficients[f] = 1.0
    return BSpline(knots, coefficients, degree, extrapolate=False)(t)


def indicator_surface(surface: BSplineSurface, key: tuple[int, int]) -> BSplineSurface:
    """The surface with x = 1 at net point ``key``, 0 elsewhere: its x(u, v) is that point's
    basis function, computed by the surface's own evaluation."""
    net = np.zeros(surface.control_net.shape)
    net[key[0], key[1], 0] = 1.0
    return surface.with_control_net(net)


def grid(surface: BSplineSurface, count: int = 23) -> tuple[np.ndarray, np.ndarray]:
    (u0, u1), (v0, v1) = surface.domain
    return np.linspace(u0, u1, count), np.linspace(v0, v1, count + 4)


def test_non_rational_value_is_the_outer_product_of_scipys_basis() -> None:
    surface = BSplineSurface(RNG.random((7, 6, 3)), (3, 2), knots=(None, [0, 0, 0, 0.2, 0.5, 0.5, 1, 1, 1]))
    u, v = grid(surface)
    (tu, tv), (p, q) = surface.knots, surface.degree
    for key in [(0, 0), (3, 2), (6, 5), (4, 3)]:
        expected = np.outer(scipy_basis(tu, p, key[0], u[:-1]), scipy_basis(tv, q, key[1], v[:-1]))
        np.testing.assert_allclose(surface_point_basis(surface, key, u[:-1], v[:-1]), expected, atol=1e-14)


@pytest.mark.parametrize("mode", [("clamped", "clamped"), ("clamped", "closed"), ("closed", "open")])
def test_value_is_the_coefficient_of_the_point_in_the_surface(mode) -> None:  # type: ignore[no-untyped-def]
    weights = RNG.uniform(0.2, 4.0, (6, 5))
    surface = BSplineSurface(RNG.random((6, 5, 3)), (2, 3), mode=mode, weights=weights)
    assert surface.is_rational
    u, v = grid(surface)
    for key in [(0, 0), (1, 4), (2, 2), (5, 1)]:
        expected = indicator_surface(surface, key).evaluate(u, v)[..., 0]
        np.testing.assert_allclose(surface_point_basis(surface, key, u, v), expected, atol=1e-13)


def test_functions_sum_to_one_and_vanish_outside_the_support_rectangle() -> None:
    surface = BSplineSurface(RNG.random((6, 7, 3)), (3, 2), weights=RNG.uniform(0.5, 2.0, (6, 7)))
    u, v = grid(surface, 41)
    values = {(i, j): surface_point_basis(surface, (i, j), u, v) for i in range(6) for j in range(7)}
    np.testing.assert_allclose(sum(values.values()), 1.0, atol=1e-13)
    (tu, tv), (p, q) = surface.knots, surface.degree
    for (i, j), value in values.items():
        inside = ((u >= tu[i]) & (u < tu[i + p + 1]))[:, None] & ((v >= tv[j]) & (v < tv[j + q + 1]))[None, :]
        inside[-1, :] |= (u[-1] == tu[i + p + 1]) & inside[-2, :]      # the domain's end belongs to the last span
        inside[:, -1] |= (v[-1] == tv[j + q + 1]) & inside[:, -2]
        interior = ((u > tu[i]) & (u < tu[i + p + 1]))[:, None] & ((v > tv[j]) & (v < tv[j + q + 1]))[None, :]
        assert np.all(value[~inside] == 0), (i, j)
        assert np.all(value[interior] > 0), (i, j)           # N_i,p > 0 inside its support (P2.1)


def test_a_point_outside_the_net_is_refused() -> None:
    surface = BSplineSurface(RNG.random((4, 4, 3)), 3)
    with pytest.raises(PointIndexError, match="j=4"):
        surface_point_basis(surface, (0, 4), [0.5], [0.5])
