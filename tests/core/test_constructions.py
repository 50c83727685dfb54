"""The cubic forms and conics as B-splines (core.construct.cubics, core.construct.conics), against scipy's
CubicSpline / CubicHermiteSpline, the Catmull-Rom matrix form, numpy's polynomial fit and the
circle's and ellipse's implicit equations."""
from __future__ import annotations

import numpy as np
import pytest
import scipy.interpolate as si

from core import (
    ControlPointError,
    ParameterError,
    PointCountError,
    bezier_curve,
    catmull_rom,
    circular_arc,
    composite_bezier,
    cubic_through_four,
    ellipse,
    hermite,
    natural_cubic,
)
from core.construct.fitting import data_parameters

S = np.linspace(0, 1, 1001)


def test_natural_cubic_is_scipys_natural_spline() -> None:
    q = np.random.default_rng(80).uniform(-3, 3, (9, 3))
    curve = natural_cubic(q)
    u = data_parameters(q)
    oracle = si.CubicSpline(u, q, bc_type="natural")
    np.testing.assert_allclose(curve.evaluate(S), oracle(S), atol=1e-12 * 3)
    second = curve.derivatives([0, 1], 2)[2]
    np.testing.assert_allclose(second, 0, atol=1e-10 * max(1.0, float(np.abs(curve.derivatives(S, 2)[2]).max())))
    # non-local control: moving one point moves every span
    moved = natural_cubic(q + np.eye(9)[4][:, None] * [0, 0, 1])
    spans = np.linspace(0, 1, 9)[:-1] + 1 / 16
    assert np.all(np.linalg.norm(moved.evaluate(spans) - curve.evaluate(spans), axis=1) > 1e-6)


def test_hermite_is_scipys_cubic_hermite_spline() -> None:
    rng = np.random.default_rng(81)
    q, tangents = rng.uniform(-3, 3, (7, 2)), rng.uniform(-5, 5, (7, 2))
    u = np.sort(rng.random(7)) * 4
    curve = hermite(q, tangents, u)
    oracle = si.CubicHermiteSpline(u, q, tangents)
    s = np.linspace(u[0], u[-1], 1001)
    np.testing.assert_allclose(curve.evaluate(s), oracle(s), atol=1e-12 * 5)
    np.testing.assert_allclose(curve.derivatives(u, 1)[1], tangents, atol=1e-11 * 5)
    with pytest.raises(ControlPointError, match="one per point"):
        hermite(q, tangents[:-1], u)


def catmull_rom_segment(p0: np.ndarray, p1: np.ndarray, p2: np.ndarray, p3: np.ndarray,
                        t: np.ndarray) -> np.ndarray:
    """The textbook matrix form of the uniform Catmull-Rom segment from p1 to p2."""
    t = t[:, None]
    return 0.5 * (2 * p1 + (p2 - p0) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t**2
                  + (-p0 + 3 * p1 - 3 * p2 + p3) * t**3)


@pytest.mark.parametrize("ends", ["interior", "duplicate", "reflected"])
def test_catmull_rom_matches_the_matrix_form(ends: str) -> None:
    q = np.random.default_rng(82).uniform(-3, 3, (6, 2))
    curve = catmull_rom(q, ends=ends)
    if ends == "interior":
        extended = q
    elif ends == "duplicate":
        extended = np.vstack([q[:1], q, q[-1:]])
    else:
        extended = np.vstack([2 * q[0] - q[1], q, 2 * q[-1] - q[-2]])
    segments = extended.shape[0] - 3
    t = np.linspace(0, 1, 51)
    for i in range(segments):
        expected = catmull_rom_segment(*extended[i:i + 4], t)
        np.testing.assert_allclose(curve.evaluate((i + t) / segments), expected, atol=1e-12 * 3)
    through = q[1:-1] if ends == "interior" else q
    np.testing.assert_allclose(curve.evaluate(np.linspace(0, 1, through.shape[0])), through, atol=1e-12 * 3)


def test_catmull_rom_tension_scales_the_tangents() -> None:
    q = np.array([[0, 0], [1, 2], [3, 2], [4, 0], [5, 1]], float)
    tight, loose = catmull_rom(q, tension=0.0), catmull_rom(q, tension=1.0)
    u = np.linspace(0, 1, 3)
    np.testing.assert_allclose(tight.derivatives(u, 1)[1], 0, atol=1e-12)       # tension 0: polyline-like stops
    np.testing.assert_allclose(loose.derivatives(u[1:2], 1)[1][0], (q[3] - q[1]) * 2, atol=1e-12)
    with pytest.raises(PointCountError):
        catmull_rom(q[:3])


def test_cubic_through_four_points_is_their_interpolating_polynomial() -> None:
    q = np.array([[0, 0], [1, 3], [2, -1], [4, 1]], float)
    curve = cubic_through_four(q)
    assert curve.degree == 3 and curve.control_points.shape == (4, 2)
    nodes = np.array([0, 1 / 3, 2 / 3, 1])
    np.testing.assert_allclose(curve.evaluate(nodes), q, atol=1e-14 * 4)
    for axis in range(2):
        poly = np.polynomial.Polynomial.fit(nodes, q[:, axis], 3)
        np.testing.assert_allclose(curve.evaluate(S)[:, axis], poly(S), atol=1e-12 * 4)


@pytest.mark.parametrize("continuity", [0, 1, 2])
def test_composite_bezier_joins_with_the_requested_continuity(continuity: int) -> None:
    segments = np.random.default_rng(83).uniform(-2, 2, (3, 4, 2))
    curve = composite_bezier(segments, continuity)
    joints = [1 / 3, 2 / 3]
    for joint in joints:
        assert np.count_nonzero(curve.knots == joint) == 3 - continuity
        left, right = curve.derivatives([joint - 1e-9], 3), curve.derivatives([joint], 3)
        for k in range(3):
            jump = np.linalg.norm(left[k, 0] - right[k, 0])
            scale = max(1.0, float(np.linalg.norm(right[k, 0])))
            assert (jump < 1e-5 * scale) == (k <= continuity)
    # the first segment is kept as given (de Casteljau on its own points)
    s = np.linspace(0, 1, 41)
    np.testing.assert_allclose(curve.evaluate(s / 3), bezier_curve(segments[0], s), atol=1e-10 * 2)


@pytest.mark.parametrize("sweep", [0.3, np.pi / 2, 2.0, np.pi, 5.0, 2 * np.pi, -4.0])
def test_arcs_lie_on_their_circle_with_at_most_a_quarter_per_piece(sweep: float) -> None:
    centre, radius, start = np.array([1.0, -2.0]), 2.5, 0.7
    arc = circular_arc(radius, start, start + sweep, centre)
    pieces = (arc.control_points.shape[0] - 1) // 2
    assert pieces == max(1, int(np.ceil(abs(sweep) / (np.pi / 2) - 1e-12)))
    points = arc.evaluate(S) - centre
    np.testing.assert_allclose(np.linalg.norm(points, axis=1), radius, atol=1e-14 * radius * 4)
    ends = start + np.array([0.0, sweep])
    np.testing.assert_allclose(points[[0, -1]], radius * np.column_stack([np.cos(ends), np.sin(ends)]), atol=1e-14 * 8)
    turned = np.unwrap(np.arctan2(points[:, 1], points[:, 0]))
    assert np.all(np.diff(turned) * np.sign(sweep) > 0)               # it runs one way round


def test_ellipse_satisfies_its_equation_and_arcs_are_refused_when_empty() -> None:
    a, b, angle, centre = 3.0, 1.2, 0.4, np.array([2.0, 1.0])
    curve = ellipse((a, b), centre, angle)
    x = (curve.evaluate(S) - centre) @ np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    np.testing.assert_allclose((x[:, 0] / a) ** 2 + (x[:, 1] / b) ** 2, 1, atol=1e-13)
    with pytest.raises(ParameterError):
        circular_arc(1.0, 1.0, 1.0)
    with pytest.raises(ControlPointError):
        ellipse((0.0, 1.0))
