"""Hulls, caches, knot insertion, Bézier constructions, sampling and curve analysis."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from core import (
    BSplineCurve,
    BSplineSurface,
    CurveSampler,
    SurfaceSampler,
    bernstein,
    bezier_curve,
    breakpoints,
    convex_hull,
    curvature,
    de_boor,
    de_casteljau,
    frenet_frame,
    sample_parameters,
    strong_convex_hulls,
    torsion,
)
from core.analysis.differential import arc_length
from core.construct.conics import circle
from core.ops import insert_knot, to_bezier_segments

from .strategies import curves


def test_core_imports_no_gui_or_vtk() -> None:
    code = ("import sys, core, core.ops, core.construct.conics; "
            "bad = [m for m in sys.modules if m.split('.')[0] in "
            "('PyQt6', 'PySide6', 'pyvista', 'pyvistaqt', 'vtk', 'vtkmodules', 'app')]; "
            "print(bad); sys.exit(1 if bad else 0)")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


@pytest.mark.parametrize(("points", "kind"), [
    (np.random.default_rng(0).random((12, 3)), "polyhedron"),
    (np.column_stack([np.random.default_rng(1).random((12, 2)), np.zeros(12)]), "polygon"),
    (np.random.default_rng(2).random((12, 2)), "polygon"),
    (np.outer(np.linspace(0, 1, 7), [1, 2, 3]), "segment"),
    (np.ones((5, 3)), "point"),
    (np.ones((1, 2)), "point"),
])
def test_convex_hull_degenerate_cases(points: np.ndarray, kind: str) -> None:
    hull = convex_hull(points)
    assert hull.kind == kind
    assert hull.contains(points).all()
    assert not hull.contains(points.max(axis=0) + 1.0).any()


def test_tilted_plane_gives_polygon_with_in_plane_loop() -> None:
    rng = np.random.default_rng(3)
    ab = rng.random((20, 2))
    pts = ab @ np.array([[1, 0, 1], [0, 1, 1]], float)
    hull = convex_hull(pts)
    assert hull.kind == "polygon" and hull.triangles.shape[1] == 3
    assert hull.triangles.shape[0] == len(hull.vertices) - 2


def test_strong_convex_hull_contains_each_span() -> None:
    rng = np.random.default_rng(4)
    c = BSplineCurve(rng.random((9, 3)), 3, weights=rng.uniform(0.5, 2, 9))
    hulls = strong_convex_hulls(c)
    basis = c.span_basis
    assert len(hulls) == basis.spans.size == 6
    for hull, lo, w in zip(hulls, basis.low, basis.width):
        assert hull.contains(c.evaluate(np.linspace(lo, lo + w, 25)), tol=1e-9).all()


@given(curves(), st.integers(0, 10**6))
def test_curve_sampler_local_update_equals_full_evaluation(curve: BSplineCurve, seed: int) -> None:
    rng = np.random.default_rng(seed)
    params = np.linspace(*curve.domain, 301)
    sampler = CurveSampler(curve, params)
    np.testing.assert_allclose(sampler.values, curve.evaluate(params), atol=1e-9)
    i = int(rng.integers(curve.control_points.shape[0]))
    before = sampler.values.copy()
    moved = curve.with_point(i, curve.control_points[i] + rng.normal(size=curve.dimension))
    ranges = sampler.update(moved, [i])
    rows = np.concatenate([np.arange(params.size)[r] for r in ranges])
    expected = moved.evaluate(params)
    np.testing.assert_allclose(sampler.values, expected, atol=1e-9 * max(1, np.abs(expected).max()))
    untouched = np.setdiff1d(np.arange(params.size), rows)
    np.testing.assert_array_equal(sampler.values[untouched], before[untouched])
    assert sampler.matches(moved)


def test_curve_sampler_updates_only_the_supported_rows() -> None:
    c = BSplineCurve(np.random.default_rng(5).random((100, 3)), 3)
    sampler = CurveSampler(c, np.linspace(0, 1, 10000))
    ranges = sampler.update(c.with_point(50, [0, 0, 9]), [50])
    rows = np.concatenate([np.arange(10000)[r] for r in ranges])
    assert 0 < rows.size <= 4 * 10000 / 97 + 2
    assert rows.min() > 0 and rows.max() < 9999


def test_surface_sampler_update() -> None:
    rng = np.random.default_rng(6)
    s = BSplineSurface(rng.random((8, 9, 3)), (3, 2), mode=("clamped", "closed"),
                       weights=rng.uniform(0.5, 2, (8, 9)))
    u, v = np.linspace(0, 1, 40), np.linspace(0, 1, 30)
    sampler = SurfaceSampler(s, u, v)
    np.testing.assert_allclose(sampler.values, s.evaluate(u, v), atol=1e-12)
    for index in [(3, 4), (0, 0), (7, 8)]:
        s = s.with_point(index, rng.random(3) * 3)
        sampler.update(s, [index])
        np.testing.assert_allclose(sampler.values, s.evaluate(u, v), atol=1e-12)


@given(curves(modes=("open", "clamped")), st.floats(0.05, 0.95))
def test_knot_insertion_preserves_shape(curve: BSplineCurve, where: float) -> None:
    low, high = curve.domain
    value = low + where * (high - low)
    assume(not (np.count_nonzero(curve.knots == value) >= curve.degree))
    refined = insert_knot(curve, value)
    assert refined.control_points.shape[0] == curve.control_points.shape[0] + 1
    u = np.linspace(low, high, 77)
    expected = curve.evaluate(u)
    np.testing.assert_allclose(refined.evaluate(u), expected, atol=1e-9 * max(1, np.abs(expected).max()))


def test_bezier_segments_reproduce_the_curve() -> None:
    rng = np.random.default_rng(7)
    c = BSplineCurve(rng.random((8, 2)), 3, mode="open", weights=rng.uniform(0.5, 2, 8))
    segments = to_bezier_segments(c)
    breaks, _ = breakpoints(c)
    assert len(segments) == breaks.size - 1
    for (pts, w), a, b in zip(segments, breaks[:-1], breaks[1:]):
        s = np.linspace(0, 1, 11)
        np.testing.assert_allclose(bezier_curve(pts, s, w), c.evaluate(a + s * (b - a)), atol=1e-10)


def test_de_casteljau_levels_and_bernstein() -> None:
    pts = np.array([[0, 0], [1, 2], [3, 3], [4, 0]], float)
    levels = de_casteljau(pts, 0.75)
    assert [lv.shape[0] for lv in levels] == [4, 3, 2, 1]
    np.testing.assert_allclose(levels[1][0], 0.25 * pts[0] + 0.75 * pts[1])
    np.testing.assert_allclose(levels[-1][0], bezier_curve(pts, [0.75])[0])
    u = np.linspace(0, 1, 9)
    b = bernstein(3, u)
    explicit = np.column_stack([(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u**2 * (1 - u), u**3])
    np.testing.assert_allclose(b, explicit, atol=1e-15)


def test_de_boor_levels_end_at_the_curve_point() -> None:
    rng = np.random.default_rng(8)
    c = BSplineCurve(rng.random((7, 3)), 3, weights=rng.uniform(0.5, 2, 7))
    for t in (0.0, 0.3, 0.5, 1.0):
        levels = de_boor(c, t)
        assert [lv.shape[0] for lv in levels] == [4, 3, 2, 1]
        np.testing.assert_allclose(levels[-1][0], c.evaluate([t])[0], atol=1e-13)


def test_sampling_includes_breakpoints_and_meets_tolerance() -> None:
    c = BSplineCurve([[0, 0], [1, 3], [2, -2], [3, 3], [4, 0]], 2, knots=[0, 0, 0, 0.3, 0.3, 1, 1, 1])
    breaks, points = breakpoints(c)
    np.testing.assert_array_equal(breaks, [0, 0.3, 1])
    u = sample_parameters(c, per_span=8)
    assert u.size == 17 and np.all(np.diff(u) > 0) and set(breaks) <= set(u)
    fine = sample_parameters(c, tolerance=1e-4)
    dense = np.linspace(0, 1, 20001)
    pts = c.evaluate(fine)
    # distance of dense curve points to the polyline stays under the tolerance (+ slack)
    idx = np.clip(np.searchsorted(fine, dense) - 1, 0, fine.size - 2)
    a, b = pts[idx], pts[idx + 1]
    q = c.evaluate(dense)
    t = np.clip(np.einsum("ij,ij->i", q - a, b - a) / np.einsum("ij,ij->i", b - a, b - a), 0, 1)
    dist = np.linalg.norm(a + t[:, None] * (b - a) - q, axis=1)
    assert dist.max() < 1.5e-4


def test_torsion_and_frame_of_the_twisted_cubic() -> None:
    # (t, t^2, t^3) as a cubic Bézier: tau = 12 / (36 t^4 + 36 t^2 + 4), kappa from the formula
    pts = [[0, 0, 0], [1 / 3, 0, 0], [2 / 3, 1 / 3, 0], [1, 1, 1]]
    c = BSplineCurve(pts, 3)
    t = np.linspace(0, 1, 21)
    np.testing.assert_allclose(torsion(c, t), 12 / (36 * t**4 + 36 * t**2 + 4), rtol=1e-10)
    cross = np.column_stack([6 * t**2, -6 * t, np.full_like(t, 2)])
    speed = np.sqrt(1 + 4 * t**2 + 9 * t**4)
    np.testing.assert_allclose(curvature(c, t), np.linalg.norm(cross, axis=1) / speed**3, rtol=1e-10)
    tangent, normal, binormal = frenet_frame(c, t)
    np.testing.assert_allclose(np.einsum("ij,ij->i", tangent, normal), 0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(binormal, axis=1), 1, atol=1e-12)


def test_arc_length_of_circle() -> None:
    assert arc_length(circle(2.0)) == pytest.approx(4 * np.pi, rel=1e-12)


def test_interpolation_passes_through_the_points() -> None:
    from core.construct.fitting import chord_length_parameters, interpolate

    t = np.linspace(0, 4 * np.pi, 25)
    pts = np.column_stack([np.cos(t), np.sin(t), 0.2 * t])
    curve = interpolate(pts, 3)
    np.testing.assert_allclose(curve.evaluate(chord_length_parameters(pts)), pts, atol=1e-12)


def test_continuity_at_a_knot_is_p_minus_multiplicity() -> None:
    from core.geometry.knots import continuity_at

    knots = [0, 0, 0, 0, 0.25, 0.5, 0.5, 0.75, 0.75, 0.75, 1, 1, 1, 1]
    assert [continuity_at(knots, 3, v) for v in (0.25, 0.5, 0.75)] == [2, 1, 0]
    # and the curve shows it: the first derivative jumps at the triple knot, not at the double one
    c = BSplineCurve(np.random.default_rng(9).random((10, 2)), 3, knots=knots)
    eps = 1e-9
    d = c.derivatives([0.5 - eps, 0.5, 0.75 - eps, 0.75], 1)[1]
    assert np.linalg.norm(d[0] - d[1]) < 1e-5 and np.linalg.norm(d[2] - d[3]) > 1e-3


def test_signed_curvature_of_a_counter_clockwise_circle_is_positive() -> None:
    from core.analysis.differential import signed_curvature

    u = np.linspace(0, 1, 11)
    np.testing.assert_allclose(signed_curvature(circle(0.5), u), 2.0, atol=1e-10)
    flipped = circle(0.5).with_control_points(circle(0.5).control_points * [1, -1])
    np.testing.assert_allclose(signed_curvature(flipped, u), -2.0, atol=1e-10)


@given(curves(modes=("open", "clamped")), st.floats(0.1, 0.9))
@pytest.mark.slow
def test_removing_an_inserted_knot_gives_the_curve_back(curve: BSplineCurve, where: float) -> None:
    from core.edit.curve_edits import remove_knot

    low, high = curve.domain
    value = low + where * (high - low)
    assume(not (np.count_nonzero(curve.knots == value) >= curve.degree))
    refined = insert_knot(curve, value)
    index = int(np.flatnonzero(refined.knots == value)[-1])
    back = remove_knot(refined, index)
    np.testing.assert_allclose(back.knots, curve.knots, atol=0)
    u = np.linspace(low, high, 101)
    expected = curve.evaluate(u)
    scale = max(1.0, float(np.abs(expected).max()))
    np.testing.assert_allclose(back.evaluate(u), expected, atol=1e-8 * scale)
    if curve.mode == "clamped":
        # every clamped basis function is well represented on the domain: the points come back too
        np.testing.assert_allclose(back.control_points, curve.control_points,
                                   atol=1e-6 * max(1.0, float(np.abs(curve.control_points).max())))


def test_removing_a_needed_knot_keeps_clamped_ends_and_changes_little() -> None:
    from core.edit.curve_edits import remove_knot

    c = BSplineCurve(np.array([[0, 0], [1, 3], [2, -1], [3, 3], [4, -1], [5, 2], [6, 0]], float), 3)
    smaller = remove_knot(c, 5)                                     # the middle knot 0.5
    assert smaller.control_points.shape[0] == 6
    np.testing.assert_allclose(smaller.evaluate([0, 1]), c.evaluate([0, 1]), atol=1e-12)
    u = np.linspace(0, 1, 200)
    assert np.abs(smaller.evaluate(u) - c.evaluate(u)).max() < 1.5
