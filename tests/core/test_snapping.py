"""Snapping: grid, curve ends / midpoints / knots / control points, nearest point on a curve."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, arc_length
from core.analysis.measure import curve_piece_length
from core.construct.conics import circle
from core.geometry.snapping import SnapError, curve_targets, grid_snap, nearest_on_curve, snap


def test_grid_snap_rounds_to_the_nearest_node() -> None:
    assert grid_snap([0.26, -0.74, 1.1], 0.5).tolist() == [0.5, -0.5, 1.0]
    assert grid_snap([1.26, 0.0], 0.5, origin=[0.1, 0, 0]).tolist() == pytest.approx([1.1, 0.0, 0.0])
    with pytest.raises(SnapError, match="step"):
        grid_snap([0, 0, 0], 0.0)


def test_the_nearest_point_on_a_circle_is_the_radial_foot() -> None:
    c = circle(2.0, (1.0, 1.0))
    for angle in np.linspace(0.1, 6.2, 13):
        query = np.array([1 + 3.5 * np.cos(angle), 1 + 3.5 * np.sin(angle), 0.0])
        t, point, d = nearest_on_curve(c, query)
        assert np.allclose(point, [1 + 2 * np.cos(angle), 1 + 2 * np.sin(angle), 0], atol=1e-10)
        assert d == pytest.approx(1.5, abs=1e-10)


def test_nearest_point_is_a_foot_of_the_perpendicular_and_beats_dense_samples() -> None:
    rng = np.random.default_rng(8)
    c = BSplineCurve(rng.normal(size=(10, 3)), 3, weights=rng.uniform(0.5, 2, 10), mode="closed")
    dense = c.evaluate(np.linspace(*c.domain, 20001))
    for q in rng.normal(size=(10, 3)) * 2:
        t, point, d = nearest_on_curve(c, q)
        assert d <= np.linalg.norm(dense - q, axis=1).min() + 1e-12
        assert abs(c.derivatives([t], 1)[1, 0] @ (point - q)) < 1e-9 * max(1.0, d)


def test_curve_targets_ends_midpoint_by_length_and_knots() -> None:
    c = BSplineCurve([[0, 0, 0], [1, 3, 0], [2, 0, 0], [5, 1, 0], [6, 0, 0]], 3)   # knots 0, 0.5, 1
    targets = {s.kind: [] for s in curve_targets(c, ["end", "mid", "knot", "control"])}
    for s in curve_targets(c, ["end", "mid", "knot", "control"]):
        targets[s.kind].append(s)
    assert [s.parameter for s in targets["end"]] == [0.0, 1.0]
    mid = targets["mid"][0]
    assert curve_piece_length(c, 0.0, mid.parameter) == pytest.approx(0.5 * arc_length(c), rel=1e-11)
    assert [s.parameter for s in targets["knot"]] == [0.5]
    assert np.allclose(targets["knot"][0].point, c.evaluate([0.5])[0])
    assert len(targets["control"]) == 5


def test_snap_priority_and_tolerance() -> None:
    c = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], 3)
    hit = snap([4.05, 0.02, 0], 0.1, curves=[c])
    assert hit.kind == "end" and np.allclose(hit.point, [4, 0, 0]) and hit.source == 0
    assert snap([0.03, 0.0, 0], 0.1, curves=[c], kinds=["origin"]).kind == "origin"
    on = c.evaluate([0.3])[0]
    near = snap([on[0], on[1] + 0.05, 0], 0.1, curves=[c], kinds=["nearest", "end", "grid"], grid_step=1.0)
    assert near.kind == "nearest" and abs(near.parameter - 0.3) < 0.05
    far = snap([10.2, 9.9, 0], 0.1, curves=[c], kinds=["nearest", "end", "grid"], grid_step=1.0)
    assert far.kind == "grid" and far.point.tolist() == [10, 10, 0]
    assert snap([10.2, 9.9, 0], 0.1, curves=[c], kinds=["nearest", "end"]) is None
    pts = snap([2, 2.01, 1], 0.1, points=[[2, 2, 1], [5, 5, 5]], kinds=["points"])
    assert pts.kind == "points" and pts.point.tolist() == [2, 2, 1]
    # a caller's own distance (say pixels): here only x counts
    only_x = lambda q, cands: np.abs(cands[:, 0] - q[0])                          # noqa: E731
    assert snap([3.9, 7.0, 0], 0.2, curves=[c], kinds=["end"], distance=only_x).kind == "end"
    with pytest.raises(SnapError, match="unknown"):
        snap([0, 0, 0], 0.1, kinds=["vertex"])
