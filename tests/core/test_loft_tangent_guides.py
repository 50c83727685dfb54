"""Loft options (core.construct.loft_tangent, loft_guides):

* ``start`` / ``end`` = a surface the section lies on: the loft leaves it tangentially -- the
  cross derivative ``S_v`` along the section has no component along the surface's normal:
  exactly (1e-12) on a plane and on a cylinder's edge circle, and within a stated tolerance on a
  free-form bicubic (sine of the angle <= 2e-3 with 5 control points, falling like h^3 as the
  section is refined), where a free loft leaves at a steep angle; the loft still passes through
  every section (1e-12); a section off the surface is refused, naming the end.
* guide curves: the Gordon surface of the sections and the guides passes through every section
  and every guide (1e-12), also a guide that bulges away from the plain loft (which misses it),
  with the loft's side curves added where no guide runs; a guide that misses a section, or that
  crosses the sections at other guide parameters than the rest, is refused, naming it."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface, CurveNetworkError, loft, revolve
from core.construct.loft_ends import EndConditionError
from core.construct.loft_guides import loft_guided
from core.construct.loft_tangent import end_tangency
from core.construct.surface_fitting import interpolate_along
from core.geometry.basis import basis_functions
from core.ops.insertion import refine_knots

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

S = np.linspace(0, 1, 41)


def bicubic() -> BSplineSurface:
    x, y = np.meshgrid(np.linspace(0, 3, 5), np.linspace(0, 2, 5), indexing="ij")
    return BSplineSurface(np.dstack([x, y, 0.4 * np.sin(1.3 * x) * np.cos(y) + 0.1 * x * y]), 3)


def iso(surface: BSplineSurface, value: float, axis: int) -> BSplineCurve:
    """The isoparametric curve ``u = value`` (axis 0) or ``v = value`` (axis 1): an exact B-spline."""
    n = basis_functions(surface.knots[axis], surface.degree[axis], [value]).toarray()[0]
    net = surface.control_net
    points = np.einsum("ijk,i->jk", net, n) if axis == 0 else np.einsum("ijk,j->ik", net, n)
    return BSplineCurve(points, surface.degree[1 - axis], knots=surface.knots[1 - axis])


def normal_component(loft_surface: BSplineSurface, at: float, normals: np.ndarray) -> np.ndarray:
    sv = loft_surface.derivatives(S, [at], 1)[0, 1][:, 0]
    return np.abs(np.sum(sv * normals, axis=1)) / np.linalg.norm(sv, axis=1)


def test_leaving_a_plane_tangentially_is_exact() -> None:
    base = BSplineSurface(np.array([[[-1, -1, 0], [-1, 4, 0]], [[5, -1, 0], [5, 4, 0]]], float), (1, 1))
    first = BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 1, 0], [4, 3, 0]], 3)
    second = BSplineCurve([[0.5, 0, 1], [1, 2.5, 1.5], [3.4, 1, 1], [4, 3.5, 1.2]], 3)
    surface, v = loft([first, second], 3, start=base, with_parameters=True)
    np.testing.assert_allclose(surface.evaluate(S, [0])[:, 0], first.evaluate(S), atol=1e-12)
    np.testing.assert_allclose(surface.evaluate(S, [1])[:, 0], second.evaluate(S), atol=1e-12)
    assert np.max(normal_component(surface, 0.0, np.array([[0, 0, 1.0]]))) < 1e-12
    assert end_tangency(surface, "start", base) < 1e-12
    straight_up = second.with_point(2, [3, 1, 1])                       # this row leaves along the normal
    with pytest.raises(EndConditionError, match=r"start: row 2 runs along the surface's normal"):
        loft([first, straight_up], 3, start=base)


def test_leaving_a_cylinder_from_its_edge_circle_is_exact_and_the_end_may_arrive_on_one() -> None:
    r = 1.0
    cylinder = revolve(BSplineCurve(np.array([[r, 0, -2.0], [r, 0, 0.0]]), 1), (0, 0, 0), (0, 0, 1))
    edge = BSplineCurve(cylinder.control_net[-1], 2, knots=cylinder.knots[1], weights=cylinder.weights[-1])
    wider = BSplineCurve(edge.control_points * [1.6, 1.6, 0] + [0, 0, 1.5], 2, knots=edge.knots, weights=edge.weights)
    top = BSplineCurve(edge.control_points * [1.2, 1.2, 0] + [0, 0, 3.0], 2, knots=edge.knots, weights=edge.weights)
    surface = loft([edge, wider, top], 2, start=cylinder)
    points = surface.evaluate(S, [0])[:, 0]
    radial = points * [1, 1, 0] / np.linalg.norm(points * [1, 1, 0], axis=1)[:, None]     # the cylinder's normal
    assert np.max(normal_component(surface, 0.0, radial)) < 1e-12
    assert end_tangency(surface, "start", cylinder) < 1e-12
    assert end_tangency(loft([edge, wider, top], 2), "start", cylinder) > 0.3                 # free: it flares out
    upper = revolve(BSplineCurve(np.array([[1.2 * r, 0, 3.0], [1.2 * r, 0, 5.0]]), 1), (0, 0, 0), (0, 0, 1))
    arriving = loft([edge, wider, top], 2, end=upper)
    assert end_tangency(arriving, "end", upper) < 1e-12
    np.testing.assert_allclose(arriving.evaluate(S, [1])[:, 0], top.evaluate(S), atol=1e-12)


def test_leaving_a_free_form_surface_is_tangent_within_the_stated_tolerance_and_converges() -> None:
    base = bicubic()
    section = iso(base, 0.35, 1)
    above = [BSplineCurve(section.control_points + shift, 3, knots=section.knots)
             for shift in ([0.3, -0.5, 1.2], [0.5, -1.2, 2.0])]
    errors = []
    for refined in (section, refine_knots(section, [0.125, 0.375, 0.625, 0.875])):
        surface = loft([refined, *above], 3, start=base)
        np.testing.assert_allclose(surface.evaluate(S, [0])[:, 0], section.evaluate(S), atol=1e-12)
        errors.append(end_tangency(surface, "start", base, samples=81))
    assert errors[0] < 2e-3 and errors[1] < errors[0] / 4              # about h^3: 1.6e-3 -> 1.9e-4
    assert end_tangency(loft([section, *above], 3), "start", base) > 0.5


def test_a_section_off_the_surface_is_refused() -> None:
    base = bicubic()
    section = iso(base, 0.35, 1)
    lifted = BSplineCurve(section.control_points + [0, 0, 0.01], 3, knots=section.knots)
    with pytest.raises(EndConditionError, match=r"start: the section must lie on the surface"):
        loft([lifted, BSplineCurve(section.control_points + [0, 0, 1], 3, knots=section.knots)], 3, start=base)


# --------------------------------------------------------------------------- guides: a Gordon surface
def network() -> tuple[list[BSplineCurve], list[float]]:
    base = bicubic()
    vs = [0.0, 0.3, 0.7, 1.0]
    return [iso(base, v, 1) for v in vs], vs


def bulging_guide(u: float, vs: list[float], bulge: float) -> BSplineCurve:
    """A guide through the sections' points at ``u`` (at the guide parameters ``vs``) that
    bulges by ``bulge`` in z halfway between them."""
    base = bicubic()
    at = np.array(sorted(vs + [0.5 * (a + b) for a, b in zip(vs[:-1], vs[1:])]))
    points = base.evaluate([u], at)[0] + np.outer(np.isin(at, vs) == 0, [0, 0, bulge])
    control, knots = interpolate_along(points, 0, 3, at)
    return BSplineCurve(control, 3, knots=knots)


def test_a_guided_loft_passes_through_its_sections_and_guides() -> None:
    sections, vs = network()
    guides = [bulging_guide(0.6, vs, 0.15), iso(bicubic(), 0.25, 0)]
    surface, notes = loft_guided(sections, guides)
    assert notes[0].startswith("a Gordon surface") and len(notes) == 3           # both sides added
    for v, c in zip(vs, sections):
        np.testing.assert_allclose(surface.evaluate(S, [v])[:, 0], c.evaluate(S), atol=1e-12)
    for u, g in zip((0.6, 0.25), guides):
        np.testing.assert_allclose(surface.evaluate([u], S)[0], g.evaluate(S), atol=1e-12)
    plain = loft(sections, 3, parameterization=np.array(vs))
    assert np.max(np.abs(plain.evaluate([0.6], S)[0] - guides[0].evaluate(S))) > 0.05      # it misses the guide
    sides, notes = loft_guided(sections, [iso(bicubic(), 0.0, 0), iso(bicubic(), 1.0, 0), guides[0]])
    assert len(notes) == 1                                                        # guides on both sides
    np.testing.assert_allclose(sides.evaluate([0.6], S)[0], guides[0].evaluate(S), atol=1e-12)


def test_guides_that_break_gordons_rule_are_refused_by_name() -> None:
    sections, vs = network()
    short = iso(bicubic(), 0.5, 0)
    cut = BSplineCurve(short.evaluate(np.linspace(0, 0.5, 4)), 3)                   # stops before the last sections
    with pytest.raises(CurveNetworkError, match=r"guides\[1\] and sections\[\d\]"):
        loft_guided(sections, [iso(bicubic(), 0.2, 0), cut])
    points = bicubic().evaluate([0.5], vs)[0]                                      # through the crossings, but at
    control, knots = interpolate_along(points, 0, 3, np.array([0.0, 0.45, 0.7, 1.0]))  # other guide parameters
    other = BSplineCurve(control, 3, knots=knots)
    with pytest.raises(CurveNetworkError, match=r"guides\[1\]: must cross the sections at the same guide parameters"):
        loft_guided(sections, [iso(bicubic(), 0.2, 0), other])


def test_a_closed_section_leaves_a_plane_tangentially() -> None:
    """Closed (periodic) sections: their Greville points wrap into the domain, the wrapped basis
    folds onto the user's points."""
    base = BSplineSurface(np.array([[[-3, -3, 0], [-3, 3, 0]], [[3, -3, 0], [3, 3, 0]]], float), (1, 1))
    t = np.linspace(0, 2 * np.pi, 7)[:-1]
    ring = BSplineCurve(np.c_[np.cos(t), np.sin(t), 0 * t], 3, mode="closed")
    top = BSplineCurve(np.c_[1.5 * np.cos(t) + 0.2, 1.5 * np.sin(t), 0 * t + 1], 3, mode="closed")
    surface = loft([ring, top], 2, start=base)
    assert end_tangency(surface, "start", base) < 1e-12
    np.testing.assert_allclose(surface.evaluate(S, [0])[:, 0], ring.evaluate(S), atol=1e-12)
