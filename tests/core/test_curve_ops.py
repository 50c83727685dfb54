"""Curve to curve operations: OCCT's extrema and projection as oracles, exact invariants."""
from __future__ import annotations

import numpy as np
import pytest

from core import (
    BSplineCurve,
    Plane,
    blend,
    closest_point,
    continuity,
    curvature,
    extend,
    intersect,
    join,
    match,
    offset,
)
from core.analysis.arclength import arc_length
from core.construct.compatible import clamped_form
from core.construct.conics import circle, circular_arc
from core.ops import OffsetSelfIntersectionError, SelfBlendError

from .occt_oracle import occt_curve

S = np.linspace(0, 1, 101)
A = BSplineCurve([[0, 0], [1, 1], [2, 0], [3, 1]], 3)
ARC = circular_arc(1.0, 0.0, np.pi / 2, centre=(6, 0))


def test_join_evaluates_as_its_pieces():
    b = circular_arc(1.0, np.pi, 0.0, centre=(4, 1))
    c = BSplineCurve([[6, 0], [5.5, 0.5], [5, 1]], 2)               # given the other way round
    joined, breaks = join([A, b, c], with_parameters=True)
    pieces = [A, b, BSplineCurve(c.control_points[::-1], 2)]
    for k, piece in enumerate(pieces):
        lo, hi = breaks[k], breaks[k + 1]
        np.testing.assert_allclose(joined.evaluate(lo + S * (hi - lo)), clamped_form(piece).evaluate(S), atol=1e-13)


@pytest.mark.parametrize("kind", ["line", "arc", "smooth"])
@pytest.mark.parametrize("end", ["start", "end"])
def test_extend_adds_the_length_and_keeps_the_curve(kind, end):
    longer = extend(A, 0.7, end, kind)
    assert arc_length(longer) == pytest.approx(arc_length(A) + 0.7, abs=1e-9)
    q, _, distance = closest_point(longer, A.evaluate([0.5])[0])
    assert distance < 1e-12


@pytest.mark.parametrize("level", ["G1", "G2", "G3"])
def test_blend_matches_tangent_and_curvature(level):
    bridge = blend(A, "end", ARC, "start", level)
    for a, ea, b, eb in ((A, "end", bridge, "start"), (bridge, "end", ARC, "start")):
        check = continuity(a, ea, b, eb)
        assert check.g0 < 1e-13 and check.g1 < 1e-12
        if level != "G1":
            assert check.g2 < 1e-9
    if level != "G1":
        assert curvature(bridge, [0.0])[0] == pytest.approx(curvature(A, [1.0])[0], abs=1e-9)
        assert curvature(bridge, [1.0])[0] == pytest.approx(1.0, abs=1e-9)
    with pytest.raises(SelfBlendError):
        blend(A, "end", A, "end", level)


def test_match_moves_only_the_end():
    matched = match(A, "end", ARC, "G2", target_end="start")
    check = continuity(matched, "end", ARC, "start")
    assert check.g0 < 1e-13 and check.g1 < 1e-12 and check.g2 < 1e-9
    np.testing.assert_allclose(matched.evaluate([0.0, 0.2]), A.evaluate([0.0, 0.2]), atol=1e-14)


def test_offset_of_a_circle_and_its_error():
    ring = circle(2.0)
    for d in (0.5, -0.7):
        curve, error = offset(ring, d, tolerance=1e-7)
        assert error <= 1e-7
        radial = np.abs(np.linalg.norm(curve.evaluate(np.linspace(0, 1, 4001)), axis=1) - (2.0 - d))
        assert radial.max() <= 1.05 * error + 1e-15
    with pytest.raises(OffsetSelfIntersectionError, match="radius of curvature 2"):
        offset(ring, 2.5)


def test_intersections_match_occt():
    from OCP.GeomAPI import GeomAPI_ExtremaCurveCurve

    rng = np.random.default_rng(9)
    a = BSplineCurve(rng.uniform(-1, 1, (8, 3)) * [1, 1, 0], 3)
    b = BSplineCurve(rng.uniform(-1, 1, (7, 3)) * [1, 1, 0], 3)
    ours = intersect(a, b)
    extrema = GeomAPI_ExtremaCurveCurve(occt_curve(a), occt_curve(b))
    theirs = []
    for i in range(1, extrema.NbExtrema() + 1):
        if extrema.Distance(i) < 1e-9:
            s, t = extrema.Parameters(i)
            theirs.append((s, t))
    assert len(ours) == len(theirs) > 0
    for (s, t, _), (so, to) in zip(ours, sorted(theirs)):
        assert abs(s - so) < 1e-12 and abs(t - to) < 1e-12
    hits = intersect(circle(1.0), Plane.through((0, 0.3, 0), (0, 1, 0)))
    xs = sorted(p[0] for _, p in hits)
    np.testing.assert_allclose(xs, [-np.sqrt(0.91), np.sqrt(0.91)], atol=1e-15)


def test_closest_point_matches_occt():
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
    from OCP.gp import gp_Pnt

    rng = np.random.default_rng(4)
    curve = BSplineCurve(rng.uniform(-1, 1, (9, 3)), 3, weights=rng.uniform(0.7, 1.3, 9))
    for q in rng.uniform(-1, 1, (5, 3)):
        u, _, _ = closest_point(curve, q)
        projection = GeomAPI_ProjectPointOnCurve(gp_Pnt(*q), occt_curve(curve))
        assert abs(u - projection.LowerDistanceParameter()) < 1e-12
