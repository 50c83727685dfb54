"""Loft end conditions (core.construct.loft_ends): the loft still passes through every section
(1e-12) and its v-derivative at a constrained end is parallel to the requested direction (1e-9)
for every u; two sections with both ends given are the cubic Hermite interpolant of every
control row (scipy's CubicHermiteSpline as the oracle); rational sections keep the property;
bad conditions raise EndConditionError and nothing else."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import CubicHermiteSpline

from core import BSplineCurve, basis_functions, circle, loft
from core.construct.loft_ends import EndConditionError
from core.geometry.points import pad3

U = np.linspace(0, 1, 57)


def wavy_sections(count: int = 4) -> list[BSplineCurve]:
    """Planar sections in the planes z = 1.3 k, each a different wave."""
    x = np.linspace(0, 4, 7)
    return [BSplineCurve(np.c_[x, 0.4 * np.sin(x + k) + 0.1 * k, np.full(7, 1.3 * k + 0.2 * k * k)], 3)
            for k in range(count)]


def tilted_circles() -> list[BSplineCurve]:
    """Rational circles in tilted planes (exact NURBS, weights 1 and sqrt(2)/2)."""
    out = []
    for k, tilt in enumerate((0.0, 0.3, -0.2)):
        c = circle(1.0 + 0.3 * k)
        p = pad3(c.control_points)
        rot = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
        out.append(c.with_control_points(p @ rot.T + [0.2 * k, 0, 2.0 * k]))
    return out


def assert_through_sections(surface, v, curves) -> None:  # type: ignore[no-untyped-def]
    for k, c in enumerate(curves):
        np.testing.assert_allclose(surface.evaluate(U, [v[k]])[:, 0], pad3(c.evaluate(U)), atol=1e-12, rtol=0)


def sine_to(derivative: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """|S_v x d| / |S_v|: the sine of the angle between each derivative and the direction."""
    d = direction / np.linalg.norm(direction)
    return np.linalg.norm(np.cross(derivative, d), axis=-1) / np.linalg.norm(derivative, axis=-1)


@pytest.mark.parametrize("curves", [wavy_sections(4), wavy_sections(3), tilted_circles()], ids=["4", "3", "rational"])
def test_given_directions_at_both_ends(curves) -> None:  # type: ignore[no-untyped-def]
    d0, d1 = np.array([0.3, -0.2, 1.0]), np.array([-0.5, 0.4, 1.0])
    surface, v = loft(curves, 3, with_parameters=True, start=d0, end=d1)
    assert_through_sections(surface, v, curves)
    sv = surface.derivatives(U, [0.0, 1.0], 1)[0, 1]
    assert sine_to(sv[:, 0], d0).max() < 1e-9 and sine_to(sv[:, 1], d1).max() < 1e-9
    assert np.all(sv[:, 0] @ d0 > 0) and np.all(sv[:, 1] @ d1 > 0)          # along, not against
    assert surface.control_points.shape[1] == len(curves) + 2                 # one more point per end


def test_normal_to_the_sections_and_one_free_end() -> None:
    curves = tilted_circles()
    surface, v = loft(curves, 3, with_parameters=True, start="normal")
    assert_through_sections(surface, v, curves)
    first = pad3(curves[0].control_points)
    normal = np.cross(first[1] - first[0], first[2] - first[0])
    sv = surface.derivatives(U, [0.0], 1)[0, 1][:, 0]
    assert sine_to(sv, normal).max() < 1e-9
    ends, free = (loft(curves, 3, start="normal", end=e).derivatives(U, [1.0], 1)[0, 1][:, 0] for e in ("normal", None))
    last = pad3(curves[-1].control_points)
    assert sine_to(ends, np.cross(last[1] - last[0], last[2] - last[0])).max() < 1e-9
    assert sine_to(free, np.cross(last[1] - last[0], last[2] - last[0])).max() > 1e-3   # free: not forced


def test_two_sections_with_both_ends_are_the_cubic_hermite_of_each_row() -> None:
    a, b = wavy_sections(2)
    d0, d1 = np.array([0.0, 0.5, 1.0]), np.array([0.2, 0.0, 1.0])
    magnitude = 0.7
    surface = loft([a, b], 3, start=d0, end=d1, magnitude=magnitude)
    assert surface.degree == (3, 3)
    p, q = pad3(a.control_points), pad3(b.control_points)
    lam = magnitude * np.linalg.norm(q - p, axis=1)                          # the chord over dv = 1
    unit0, unit1 = d0 / np.linalg.norm(d0), d1 / np.linalg.norm(d1)
    vv = np.linspace(0, 1, 23)
    rows = np.stack([CubicHermiteSpline([0, 1], np.stack([p[i], q[i]]), np.stack([lam[i] * unit0, lam[i] * unit1]))(vv)
                     for i in range(p.shape[0])])                              # (rows, v, 3)
    blend = basis_functions(a.knots, a.degree, U).toarray()                   # the rows blended in u (A2.2)
    expected = (blend @ rows.reshape(p.shape[0], -1)).reshape(U.size, vv.size, 3)
    np.testing.assert_allclose(surface.evaluate(U, vv), expected, atol=1e-12)


def test_no_conditions_is_the_plain_loft() -> None:
    curves = wavy_sections(4)
    plain = loft(curves, 3).evaluate(U, U)
    np.testing.assert_array_equal(loft(curves, 3, start="free", end=None).evaluate(U, U), plain)


@pytest.mark.parametrize("kwargs, words", [
    (dict(start="normal"), "not planar"),
    (dict(end=(0.0, 0.0, 0.0)), "non-zero"),
    (dict(start="sideways"), "'normal'"),
    (dict(start=(0, 0, 1), magnitude=0.0), "magnitude"),
    (dict(start=(0, 0, 1), degree=1), "degree"),
    (dict(start=(0, 0, 1), closed=True), "closed"),
])
def test_bad_conditions_are_named(kwargs, words) -> None:  # type: ignore[no-untyped-def]
    curves = wavy_sections(3)
    bent = curves[0].with_control_points(pad3(curves[0].control_points) + np.c_[np.zeros(7), np.zeros(7),
                                                                                   np.linspace(0, 0.3, 7) ** 2])
    with pytest.raises(EndConditionError, match=words):
        loft([bent, *curves[1:]], **kwargs)


def test_a_straight_section_has_no_normal() -> None:
    line = BSplineCurve(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float), 2)
    other = BSplineCurve(np.array([[0, 1, 1], [1, 1, 1.5], [2, 1, 1]], float), 2)
    with pytest.raises(EndConditionError, match="straight"):
        loft([line, other], start="normal")
