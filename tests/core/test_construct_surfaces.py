"""Surfaces from curves: OpenCASCADE's revolve as oracle, exact invariants for the rest."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, coons, extrude, gordon, loft, revolve, ruled, sweep
from core.construct.compatible import clamped_form
from core.construct.conics import circle
from core.ops import (
    AxisCrossingError,
    CurveNetworkError,
    IncompatibleCurvesError,
    RailCuspError,
    ZeroLengthCurveError,
    insert_knot,
    reduce_degree,
    remove_knot,
)

from .occt_oracle import occt_curve

S = np.linspace(0, 1, 41)
PROFILE = BSplineCurve([[1, 0, 0], [2, 0, 1], [1.5, 0, 2], [0.8, 0.3, 3]], 3)


def _radius(points, origin, axis):
    rel = points - origin
    return np.linalg.norm(rel - np.multiply.outer(rel @ axis, axis), axis=-1)


@pytest.mark.parametrize("angle", [2 * np.pi, 2.0, -1.0, np.pi / 2])
def test_revolve_matches_occt_and_keeps_the_radius(angle):
    from OCP.BRep import BRep_Tool
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeRevol
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    origin, axis = np.array([0.1, -0.2, 0.0]), np.array([0.0, 0.3, 1.0]) / np.hypot(0.3, 1.0)
    surface = revolve(PROFILE, origin, axis, angle)
    points = surface.evaluate(S, S)
    want = np.broadcast_to(_radius(PROFILE.evaluate(S), origin, axis)[:, None], points.shape[:2])
    np.testing.assert_allclose(_radius(points, origin, axis), want, atol=1e-12)
    turn = axis * np.sign(angle)                 # OCCT turns positively about its axis
    edge = BRepBuilderAPI_MakeEdge(occt_curve(PROFILE)).Edge()
    shape = BRepPrimAPI_MakeRevol(edge, gp_Ax1(gp_Pnt(*origin), gp_Dir(*turn)), abs(angle)).Shape()
    occ = BRep_Tool.Surface_s(TopoDS.Face(TopExp_Explorer(shape, TopAbs_FACE).Current()))
    start = PROFILE.evaluate(S) - origin
    x = start - np.outer(start @ axis, axis)
    for i, u in enumerate(S[::5]):
        for j in range(S[::5].size):
            p = points[5 * i, 5 * j] - origin
            r = p - (p @ axis) * axis
            phi = np.arctan2(np.cross(x[5 * i], r) @ turn, x[5 * i] @ r) % (2 * np.pi)
            if j == 8 and abs(angle) == 2 * np.pi:
                phi = 2 * np.pi
            q = occ.Value(float(phi), float(u))
            np.testing.assert_allclose(points[5 * i, 5 * j], [q.X(), q.Y(), q.Z()], atol=1e-12)


def test_revolve_refuses_a_profile_across_the_axis():
    with pytest.raises(AxisCrossingError, match="crosses the axis"):
        revolve(BSplineCurve([[-1, 0, 0], [1, 0, 1], [2, 0, 2]], 2))


def test_extrude_and_ruled_are_exact():
    a = BSplineCurve([[0, 0], [1, 2], [3, 1]], 2)
    b = BSplineCurve([[0, 0, 2], [1, 1, 2], [2, 2, 2], [3, 0, 2], [4, 1, 2]], 3, mode="open")
    e = extrude(a, [0, 0, 2])
    np.testing.assert_allclose(e.evaluate(S, [0.5])[:, 0], np.c_[a.evaluate(S), np.ones(S.size)], atol=1e-14)
    r = ruled(a, b)
    np.testing.assert_allclose(r.evaluate(S, [0])[:, 0, :2], a.evaluate(S), atol=1e-13)
    np.testing.assert_allclose(r.evaluate(S, [1])[:, 0], clamped_form(b).evaluate(S), atol=1e-13)


@pytest.mark.parametrize("closed", [False, True])
def test_loft_passes_through_incompatible_sections(closed):
    rng = np.random.default_rng(5)
    sections = [BSplineCurve(rng.random((4 + k, 3)) + [0, 0, k], 2 + k % 2, weights=rng.uniform(0.8, 1.2, 4 + k))
                for k in range(5)]
    surface, v = loft(sections, 3, closed=closed, with_parameters=True)
    for section, vk in zip(sections, v):
        np.testing.assert_allclose(surface.evaluate(S, [vk])[:, 0], section.evaluate(S), atol=1e-12)


def test_loft_refuses_closed_with_open_and_zero_length():
    with pytest.raises(IncompatibleCurvesError, match=r"curves\[1\]"):
        loft([PROFILE, BSplineCurve(np.eye(3) * 2, 2, mode="closed")])
    with pytest.raises(ZeroLengthCurveError, match=r"curves\[1\]"):
        loft([PROFILE, BSplineCurve(np.ones((4, 3)), 3)])


def test_coons_and_gordon_boundaries_equal_their_curves():
    c0 = BSplineCurve([[0, 0, 0], [1, 0, 0.5], [2, 0, 0], [3, 0, 0.2]], 3)
    c1 = BSplineCurve([[0, 3, 0], [1.5, 3.2, 1], [3, 3, 0]], 2)
    d0 = BSplineCurve([[0, 0, 0], [0.2, 1, 0.3], [0, 2, -0.3], [0, 3, 0]], 3)
    d1 = BSplineCurve([[3, 0, 0.2], [3, 1.5, 1], [3, 3, 0]], 2)
    s = coons(c0, c1, d0, d1)
    for got, want in ((s.evaluate(S, [0])[:, 0], c0), (s.evaluate(S, [1])[:, 0], c1),
                      (s.evaluate([0], S)[0], d0), (s.evaluate([1], S)[0], d1)):
        np.testing.assert_allclose(got, want.evaluate(S), atol=1e-12)
    with pytest.raises(CurveNetworkError, match="c1 and d1"):
        coons(c0, c1.with_point(2, [3, 3.5, 0]), d0, d1)
    g = gordon([c0, c1], [d0, d1])
    np.testing.assert_allclose(g.evaluate(S, S), s.evaluate(S, S), atol=1e-12)


def test_sweep_translation_is_exact_and_rmf_tube_keeps_its_radius():
    rail = BSplineCurve([[0, 0, 0], [1, 0, 0.5], [2, 1, 1], [3, 1, 0]], 3)
    ring = circle(0.2)
    surface, error = sweep(ring, rail, "translation")
    assert error == 0.0
    np.testing.assert_allclose(surface.evaluate([0.3], S)[0] - surface.evaluate([0.3], [0])[0, 0],
                               rail.evaluate(S) - rail.evaluate([0])[0], atol=1e-13)
    tangent = rail.derivatives([0.0], 1)[1][0]
    n1 = np.cross(tangent, [0, 0, 1.0])
    n1 /= np.linalg.norm(n1)
    n2 = np.cross(tangent / np.linalg.norm(tangent), n1)
    pts = ring.control_points[:, :1] * n1 + ring.control_points[:, 1:] * n2
    profile = BSplineCurve(pts, 2, knots=ring.knots, weights=ring.weights)
    tube, error = sweep(profile, rail, "rotation_minimizing", tolerance=1e-6)
    assert error <= 1e-6
    t = np.linspace(0, 1, 17)
    points = tube.evaluate(S, t)
    centres = rail.evaluate(t)
    np.testing.assert_allclose(np.linalg.norm(points - centres[None], axis=2), 0.2, atol=2e-6)
    with pytest.raises(RailCuspError):
        sweep(profile, BSplineCurve([[0, 0, 0], [1, 0, 0], [0, 0, 0.0001], [0, 1, 0]], 1))


def test_surface_knot_work_along_v():
    rng = np.random.default_rng(2)
    surface = loft([BSplineCurve(rng.random((5, 3)) + [0, 0, k], 3) for k in range(5)], 3)
    inserted = insert_knot(surface, 0.37, times=2, axis=1)
    assert np.count_nonzero(inserted.knots[1] == 0.37) == 2 and inserted.control_net.shape[1] == 7
    np.testing.assert_allclose(inserted.evaluate(S, S), surface.evaluate(S, S), atol=1e-13)
    back, deviation = remove_knot(inserted, 0.37, times=2, axis=1)
    assert deviation < 1e-12 and back.control_net.shape == surface.control_net.shape
    lower, deviation = reduce_degree(surface, None, axis=1)
    assert lower.degree == (3, 2) and deviation > 0
