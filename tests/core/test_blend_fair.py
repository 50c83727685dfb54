"""Fair G2 / G3 blends (Rhino's BlendCrv): 20 random pairs of cubics about 1.4 apart, in the
plane and in space, give bridges without a cusp, without a tangent turning back and without a
curvature spike over 25 times what the ends ask for (their curvature, or 1 / gap when they are
nearly straight); the plain choice of the free end derivatives folded 18 of 20 G3 bridges into
a Z. Continuity is checked by reparameterisation-invariant quantities computed here from the
derivatives: the unit tangent, the curvature vector K and its arc-length rate dK/ds."""
from __future__ import annotations

import numpy as np
import pytest

from core.analysis.differential import curvature
from core.geometry.curve import BSplineCurve
from core.ops import blend
from core.ops.blend_fair import SPIKE_FACTOR, fold_warning
from core.ops.blending_curves import end_derivatives

EPS = np.finfo(float).eps


def _rotation(angle: float) -> np.ndarray:
    return np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]])


def random_pairs(seed: int, count: int = 20, dim: int = 2) -> list[tuple[BSplineCurve, BSplineCurve]]:
    """Pairs of five-point cubics: A ends at the origin heading roughly along +x, B starts about
    1.4 away, heading on roughly along +x; each turns by up to 0.6 rad per leg."""
    rng = np.random.default_rng(seed)

    def walk(direction: np.ndarray) -> np.ndarray:
        angle = np.arctan2(direction[1], direction[0])
        points = [np.zeros(2)]
        for _ in range(4):
            angle += rng.uniform(-0.6, 0.6)
            points.append(points[-1] + rng.uniform(0.4, 1.0) * np.array([np.cos(angle), np.sin(angle)]))
        return np.array(points)

    pairs = []
    for _ in range(count):
        back = walk(np.array([-1.0, 0.0]) @ _rotation(rng.uniform(-0.8, 0.8)))[::-1]
        a = back - back[-1]
        b = walk(np.array([1.0, 0.0]) @ _rotation(rng.uniform(-0.8, 0.8)))
        b = b + 1.4 * np.array([np.cos(rng.uniform(-0.5, 0.5)), np.sin(rng.uniform(-0.5, 0.5))])
        if dim == 3:
            a = np.column_stack([a, rng.normal(size=len(a)) * 0.2])
            a[:, 2] -= a[-1, 2]
            b = np.column_stack([b, rng.normal(size=len(b)) * 0.2])
            b[:, 2] -= b[0, 2]
        pairs.append((BSplineCurve(a, 3), BSplineCurve(b, 3)))
    return pairs


def invariants(d: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Unit tangent, curvature vector and its arc-length derivative from d[0..3] at a point."""
    d1, d2, d3 = d[1], d[2], d[3]
    a, b = d1 @ d1, d1 @ d2
    b_dot = d2 @ d2 + d1 @ d3
    k = (a * d2 - b * d1) / a ** 2
    k_dot = (b * d2 + a * d3 - b_dot * d1) / a ** 2 - 4 * b * (a * d2 - b * d1) / a ** 3
    return d1 / np.sqrt(a), k, k_dot / np.sqrt(a)


def fold(bridge: BSplineCurve, a: BSplineCurve, b: BSplineCurve) -> tuple[float, float, float]:
    """(least speed over mean speed, least cosine between neighbouring tangents, largest
    curvature over max(end curvatures, 1 / gap)) on 4001 samples."""
    t = np.linspace(0.0, 1.0, 4001)
    d1 = bridge.derivatives(t, 1)[1]
    speed = np.linalg.norm(d1, axis=1)
    tangent = d1 / speed[:, None]
    gap = float(np.linalg.norm(bridge.control_points[-1] - bridge.control_points[0]))
    reference = max(curvature(a, [1.0])[0], curvature(b, [0.0])[0], 1.0 / gap)
    return (float(speed.min() / speed.mean()), float(np.min(np.sum(tangent[1:] * tangent[:-1], axis=1))),
            float(curvature(bridge, t).max() / reference))


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("level", ["G2", "G3"])
def test_twenty_random_blends_are_fair(level: str, dim: int) -> None:
    for a, b in random_pairs(35 + dim, 20, dim):
        bridge = blend(a, "end", b, "start", level)
        slowest, turn, spike = fold(bridge, a, b)
        assert slowest > 0.02, "a cusp"
        assert turn > 0.99, "the tangent turns back"
        assert spike <= SPIKE_FACTOR
        assert fold_warning(bridge.control_points, (curvature(a, [1.0])[0], curvature(b, [0.0])[0])) == ""


@pytest.mark.parametrize("level", ["G2", "G3"])
def test_fair_blends_keep_their_continuity_exactly(level: str) -> None:
    k = int(level[1])
    for a, b in random_pairs(7, 6, 3):
        bridge = blend(a, "end", b, "start", level)
        n = bridge.degree
        assert n == 2 * k + 1
        for curve, end, other, other_end in ((a, "end", bridge, "start"), (bridge, "end", b, "start")):
            da = end_derivatives(curve, end, 3, leaving=False)
            db = end_derivatives(other, other_end, 3, leaving=True)
            ta, ka, ja = invariants(da)
            tb, kb, jb = invariants(db)
            size = float(np.abs(bridge.control_points).max())
            # rounding: the j-th end derivative of a degree-n Bezier carries n!/(n-j)! times the
            # points' rounding (eps * size); relative to the invariants' own magnitudes
            np.testing.assert_allclose(db[0], da[0], rtol=0, atol=8 * EPS * size)
            np.testing.assert_allclose(tb, ta, rtol=0, atol=64 * n * EPS * size / np.linalg.norm(da[1]) * n)
            scale_k = max(np.linalg.norm(ka), 1.0)
            np.testing.assert_allclose(kb, ka, rtol=0, atol=1e3 * n ** 2 * EPS * size * scale_k)
            if k == 3:
                scale_j = max(np.linalg.norm(ja), 1.0)
                np.testing.assert_allclose(jb, ja, rtol=0, atol=1e4 * n ** 3 * EPS * size * scale_j)


def test_bulge_scales_the_fair_legs_and_keeps_g3() -> None:
    a, b = random_pairs(3, 1)[0]
    fair = blend(a, "end", b, "start", "G3")
    wide = blend(a, "end", b, "start", "G3", bulge=1.5)
    leg = np.linalg.norm(fair.control_points[1] - fair.control_points[0])
    assert np.linalg.norm(wide.control_points[1] - wide.control_points[0]) == pytest.approx(1.5 * leg, rel=1e-12)
    assert np.linalg.norm(wide.control_points[-1] - wide.control_points[-2]) == pytest.approx(
        1.5 * np.linalg.norm(fair.control_points[-1] - fair.control_points[-2]), rel=1e-12)
    assert fold(wide, a, b)[0] > 0.02


def test_a_folding_bridge_is_named() -> None:
    a, b = random_pairs(3, 1)[0]
    folded = blend(a, "end", b, "start", "G1", bulge=8.0)      # legs of 8/3 the gap: a loop
    kappas = (curvature(a, [1.0])[0], curvature(b, [0.0])[0])
    assert fold_warning(folded.control_points, kappas) != ""
    assert fold_warning(blend(a, "end", b, "start", "G1").control_points, kappas) == ""
