"""core.transforms: affine maps are exact on curves and surfaces (affine invariance, P&T P3.6/P4.6)."""
from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core import BSplineCurve, BSplineSurface
from core.construct.conics import circle
from core.transforms import (
    TransformError,
    map_points,
    mirror,
    mirror_matrix,
    radius_scale,
    rotate,
    rotation_matrix,
    scale,
    scale_matrix,
    transform,
    transform_points,
    translate,
)
from tests.core.strategies import curves


@st.composite
def surfaces(draw: st.DrawFn) -> BSplineSurface:
    p, q = draw(st.integers(1, 4)), draw(st.integers(1, 4))
    nu, nv = draw(st.integers(p + 1, p + 4)), draw(st.integers(q + 1, q + 4))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    modes = (draw(st.sampled_from(["open", "clamped", "closed"])), draw(st.sampled_from(["open", "clamped", "closed"])))
    weights = rng.uniform(0.2, 5.0, (nu, nv)) if draw(st.booleans()) else None
    return BSplineSurface(rng.uniform(-10, 10, (nu, nv, 3)), (p, q), weights=weights, mode=modes)


@st.composite
def affine_matrices(draw: st.DrawFn) -> np.ndarray:
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    m = np.eye(4)
    m[:3, :3] = rng.uniform(-3, 3, (3, 3))
    m[:3, 3] = rng.uniform(-10, 10, 3)
    return m


def _params(domain: tuple[float, float], count: int = 41) -> np.ndarray:
    return np.linspace(domain[0], domain[1], count)


def _tolerance(expected: np.ndarray) -> float:
    """1e-13 relative to the size of the mapped object (measured errors are below 1e-15)."""
    return 1e-13 * max(1.0, float(np.abs(expected).max()))


@settings(max_examples=80, deadline=None)
@given(curve=curves(), m=affine_matrices())
def test_a_transformed_curve_is_the_mapped_curve(curve: BSplineCurve, m: np.ndarray) -> None:
    t = _params(curve.domain)
    expected = map_points(curve.evaluate(t), m)
    moved = transform(curve, m)
    got = moved.evaluate(t)
    got = np.column_stack([got, np.zeros(len(t))]) if got.shape[1] == 2 else got
    assert np.abs(got - expected).max() <= _tolerance(expected)
    assert np.array_equal(moved.knots, curve.knots) and np.array_equal(moved.weights, curve.weights)
    assert (moved.degree, moved.mode) == (curve.degree, curve.mode)


@settings(max_examples=60, deadline=None)
@given(surface=surfaces(), m=affine_matrices())
def test_a_transformed_surface_is_the_mapped_surface(surface: BSplineSurface, m: np.ndarray) -> None:
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, 9), np.linspace(v0, v1, 7)
    original = surface.evaluate(u, v)
    moved = transform(surface, m)
    assert np.abs(moved.evaluate(u, v) - map_points(original, m)).max() <= _tolerance(map_points(original, m))
    assert all(np.array_equal(a, b) for a, b in zip(moved.knots, surface.knots))
    assert np.array_equal(moved.weights, surface.weights)


def test_the_builders_against_independent_formulas() -> None:
    rng = np.random.default_rng(1)
    x = rng.normal(size=(20, 3))
    # rotation by 90 degrees about z through (1, 0, 0): (x, y) -> (1 - y, x - 1)
    r = map_points(x, rotation_matrix([0, 0, 5], np.pi / 2, [1, 0, 0]))
    assert np.allclose(r, np.column_stack([1 - x[:, 1], x[:, 0] - 1, x[:, 2]]), atol=1e-14)
    # scaling about a pivot keeps the pivot and scales the offsets
    s = map_points(x, scale_matrix([2, -1, 0.5], [1, 2, 3]))
    assert np.allclose(s, (x - [1, 2, 3]) * [2, -1, 0.5] + [1, 2, 3], atol=1e-14)
    # mirror in the plane x + y = 2: twice is the identity, and the plane is fixed
    mm = mirror_matrix([1, 1, 0], [3, 3, 0])
    assert np.allclose(map_points(map_points(x, mm), mm), x, atol=1e-14)
    on_plane = np.column_stack([x[:, 0], 2 - x[:, 0], x[:, 2]])
    assert np.allclose(map_points(on_plane, mm), on_plane, atol=1e-14)
    assert np.isclose(np.linalg.det(mm[:3, :3]), -1.0)


def test_a_rotated_circle_stays_an_exact_circle() -> None:
    c = circle(2.0, (1.0, 0.0))
    tilted = rotate(c, [1, 1, 0], 0.7, pivot=[1, 0, 0])
    t = np.linspace(*tilted.domain, 301)
    assert np.abs(np.linalg.norm(tilted.evaluate(t) - [1, 0, 0], axis=1) - 2.0).max() < 1e-14 * 10
    assert tilted.dimension == 3 and tilted.is_rational


def test_a_2d_curve_stays_2d_under_a_map_of_its_plane() -> None:
    c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
    assert translate(c, [1, 2]).dimension == 2
    assert rotate(c, [0, 0, 1], 0.3).dimension == 2
    assert mirror(c, [0, 0, 0], [1, 0, 0]).dimension == 2
    lifted = translate(c, [0, 0, 1])
    assert lifted.dimension == 3 and np.allclose(lifted.control_points[:, 2], 1.0)


def test_scale_and_radius_factor() -> None:
    c = BSplineCurve(np.random.default_rng(2).normal(size=(6, 3)), 3)
    assert np.allclose(scale(c, 2.0, [1, 1, 1]).control_points, (c.control_points - 1) * 2 + 1)
    assert np.isclose(radius_scale(scale_matrix(-3.0)), 3.0)
    assert np.isclose(radius_scale(rotation_matrix([1, 2, 3], 1.0) @ mirror_matrix([0, 0, 0], [0, 1, 0])), 1.0)
    assert np.isclose(radius_scale(scale_matrix([1, 2, 4])), 2.0)


def test_transform_points_moves_only_the_chosen_points() -> None:
    rng = np.random.default_rng(3)
    c = BSplineCurve(rng.normal(size=(7, 3)), 3, weights=rng.uniform(0.5, 2, 7))
    m = rotation_matrix([0, 1, 0], 0.4, [1, 0, 0])
    moved = transform_points(c, [1, 4], m)
    assert np.allclose(moved.control_points[[1, 4]], map_points(c.control_points[[1, 4]], m))
    assert np.array_equal(np.delete(moved.control_points, [1, 4], 0), np.delete(c.control_points, [1, 4], 0))
    s = BSplineSurface(rng.normal(size=(4, 5, 3)), 2)
    ms = transform_points(s, [(0, 0), (3, 4)], m)
    assert np.allclose(ms.control_net[3, 4], map_points(s.control_net[3, 4], m))
    assert np.array_equal(ms.control_net[1:3], s.control_net[1:3])


@pytest.mark.parametrize("call, message", [
    (lambda c: scale(c, [1, 0, 1]), "y factor is 0"),
    (lambda c: scale(c, 0.0), "must not be zero"),
    (lambda c: mirror(c, [0, 0, 0], [0, 0, 0]), "normal"),
    (lambda c: rotate(c, [0, 0, 0], 1.0), "axis"),
    (lambda c: transform(c, np.full((4, 4), np.nan)), "finite"),
    (lambda c: transform(c, np.eye(4) + np.eye(4, k=-3)), "last row"),
    (lambda c: transform(c, np.eye(3)), "4 x 4"),
    (lambda c: transform_points(c, [9], np.eye(4)), "outside"),
])
def test_bad_transforms_are_refused_clearly(call, message: str) -> None:
    c = BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0]], 3)
    with pytest.raises(TransformError if "outside" not in message else Exception, match=message):
        call(c)
