"""Rebuild to a point count and degree (Rhino's Rebuild): exact when the new spline space holds
the old one (nested uniform knots, a Bézier patch), ends kept, closed stays closed, and the
deviation agrees with a brute-force nearest-sample search (scipy's cKDTree) on a dense sampling
of the new curve, within that sampling's spacing."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.ops.rebuild import RebuildError, _samples, rebuild_curve, rebuild_surface

EPS = np.finfo(float).eps
RNG = np.random.default_rng(35)


def test_nested_knots_rebuild_exactly() -> None:
    curve = BSplineCurve(RNG.normal(size=(6, 3)), 3)                  # spans at 1/3, 2/3
    rebuilt = rebuild_curve(curve, 9, 3)                              # spans at k/6: the old space inside
    size = float(np.abs(curve.control_points).max())
    t = np.linspace(0, 1, 101)
    # least squares by QR on a well-conditioned collocation matrix: a few hundred eps of the size
    np.testing.assert_allclose(rebuilt.geometry.evaluate(t), curve.evaluate(t), rtol=0, atol=500 * EPS * size)
    assert rebuilt.deviation <= 500 * EPS * size
    np.testing.assert_array_equal(rebuilt.geometry.control_points[[0, -1]], curve.control_points[[0, -1]])


def test_the_deviation_agrees_with_a_dense_brute_force_search() -> None:
    curve = BSplineCurve(RNG.normal(size=(9, 2)), 3)
    rebuilt = rebuild_curve(curve, 6, 2)
    new = rebuilt.geometry
    dense = new.evaluate(np.linspace(0, 1, 200_001))
    spacing = float(np.linalg.norm(np.diff(dense, axis=0), axis=1).max())
    t = _samples(curve.direction, 6)
    between = np.sort(np.concatenate([t, 0.5 * (t[1:] + t[:-1])]))
    brute = cKDTree(dense).query(curve.evaluate(between))[0]
    assert rebuilt.deviation <= brute.max() + 1e-12
    assert brute.max() - rebuilt.deviation <= spacing
    assert curve.domain[0] <= rebuilt.where <= curve.domain[1]
    assert rebuilt.deviation > 0.01                                   # a real change, measured


def test_closed_stays_closed_and_open_becomes_clamped_with_its_ends() -> None:
    ring = BSplineCurve(RNG.normal(size=(8, 3)), 3, mode="closed")
    rebuilt = rebuild_curve(ring, 12, 3).geometry
    assert rebuilt.mode == "closed" and rebuilt.control_points.shape[0] == 12
    opened = BSplineCurve(RNG.normal(size=(7, 2)), 3, mode="open")
    again = rebuild_curve(opened, 10, 4).geometry
    assert again.mode == "clamped" and again.degree == 4
    np.testing.assert_allclose(again.evaluate([0.0, 1.0]), opened.evaluate(list(opened.domain)), atol=1e-14)


def test_a_bezier_patch_rebuilds_exactly_and_a_coarser_one_reports_its_deviation() -> None:
    patch = BSplineSurface(RNG.normal(size=(4, 4, 3)), (3, 3))
    finer = rebuild_surface(patch, (7, 6), (3, 3))
    size = float(np.abs(patch.control_net).max())
    u = np.linspace(0, 1, 17)
    np.testing.assert_allclose(finer.geometry.evaluate(u, u), patch.evaluate(u, u), rtol=0, atol=500 * EPS * size)
    assert finer.deviation <= 500 * EPS * size
    wavy = BSplineSurface(RNG.normal(size=(8, 7, 3)), (3, 3))
    coarse = rebuild_surface(wavy, (4, 4), (2, 2))
    grid_u, grid_v = np.linspace(0, 1, 61), np.linspace(0, 1, 61)
    measured = np.linalg.norm(wavy.evaluate(grid_u, grid_v) - coarse.geometry.evaluate(grid_u, grid_v), axis=-1).max()
    assert coarse.deviation >= 0.9 * measured and coarse.geometry.control_net.shape == (4, 4, 3)


@pytest.mark.parametrize(("count", "degree", "words"), [(3, 3, "points: degree 3 needs from 4"),
                                                       (5, 0, "degree: must be a whole number"),
                                                       (5, 11, "degree: must be a whole number")])
def test_impossible_requests_are_refused_naming_the_field(count: int, degree: int, words: str) -> None:
    curve = BSplineCurve(RNG.normal(size=(6, 3)), 3)
    with pytest.raises(RebuildError, match=words):
        rebuild_curve(curve, count, degree)
