"""The trimmed surface value (core.trim): its rules, area, classification, edges, closest point
and untrim, against exact values (a plane with round holes), scipy's integration of the area
element on a curved surface, and brute force; and the design file's version 3 trims."""
from __future__ import annotations

import json

import numpy as np
import pytest
from scipy import integrate, optimize

from core.construct.conics import circle
from core.design.io import design_from_dict, design_to_dict, dumps, loads
from core.design.model import Design, SurfaceObject, TrimmedSurfaceObject, trimmed_object
from core.errors import DesignFileError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.trim.area import trimmed_area
from core.trim.classify import INSIDE, ON, OUTSIDE, classify
from core.trim.closest import closest_point
from core.trim.edges import edge_curve, loop_edges
from core.trim.model import TrimError, TrimLoop, TrimmedSurface, domain_loop, line_pcurve, oriented_trim

EPS = np.finfo(float).eps


def plane(size: float = 40.0) -> BSplineSurface:
    g = np.meshgrid(np.linspace(0, size, 4), np.linspace(0, size, 4), indexing="ij")
    return BSplineSurface(np.stack([g[0], g[1], np.zeros((4, 4))], -1), (3, 3))


def bump() -> BSplineSurface:
    g = np.meshgrid(np.linspace(0, 3, 4), np.linspace(0, 3, 4), indexing="ij")
    z = np.array([[0, 0, 0, 0], [0, 2, 1, 0], [0, 1, 2, 0], [0, 0, 0, 0]], float)
    return BSplineSurface(np.stack([g[0], g[1], z], -1), (3, 3))


def hole(radius: float, centre: tuple[float, float]) -> TrimLoop:
    return TrimLoop((circle(radius, centre),))


def three_holes() -> TrimmedSurface:
    s = plane()
    return oriented_trim(s, domain_loop(s), [hole(0.1, (0.25, 0.25)), hole(0.12, (0.6, 0.3)), hole(0.15, (0.5, 0.7))])


def test_the_area_of_a_plane_with_round_holes_is_exact_to_rounding() -> None:
    t = three_holes()
    exact = 1600 - 1600 * np.pi * (0.1**2 + 0.12**2 + 0.15**2)       # (40 u)(40 v): areas scale by 1600
    assert trimmed_area(t) == pytest.approx(exact, rel=200 * EPS)


@pytest.mark.slow
def test_the_area_on_a_curved_surface_agrees_with_scipys_double_integral() -> None:
    s = bump()
    t = oriented_trim(s, domain_loop(s), [hole(0.2, (0.5, 0.5))])

    def element(v: float, u: float) -> float:
        d = s.derivatives([u], [v], 1)
        return float(np.linalg.norm(np.cross(d[1, 0, 0, 0], d[0, 1, 0, 0])))

    whole, err_whole = integrate.dblquad(element, 0, 1, 0, 1, epsabs=1e-12, epsrel=1e-12)
    # the disc: polar coordinates about its centre
    def polar(r: float, a: float) -> float:
        return r * element(0.5 + r * np.sin(a), 0.5 + r * np.cos(a))

    disc, err_disc = integrate.dblquad(polar, 0, 2 * np.pi, 0, 0.2, epsabs=1e-12, epsrel=1e-12)
    assert trimmed_area(t) == pytest.approx(whole - disc, rel=1e-9, abs=10 * (err_whole + err_disc))


def test_points_are_classified_as_the_circles_say() -> None:
    t = three_holes()
    rng = np.random.default_rng(1)
    u, v = rng.uniform(0, 1, 4000), rng.uniform(0, 1, 4000)
    out = classify(t, u, v, 1e-9)
    centres = [((0.25, 0.25), 0.1), ((0.6, 0.3), 0.12), ((0.5, 0.7), 0.15)]
    gap = np.min([np.hypot(u - cx, v - cy) - r for (cx, cy), r in centres], axis=0)
    assert np.array_equal(out[gap > 1e-6], np.full(int((gap > 1e-6).sum()), INSIDE))
    assert np.array_equal(out[gap < -1e-6], np.full(int((gap < -1e-6).sum()), OUTSIDE))
    a = np.linspace(0, 2 * np.pi, 13)
    assert (classify(t, 0.6 + 0.12 * np.cos(a), 0.3 + 0.12 * np.sin(a), 1e-9) == ON).all()


def test_a_loop_must_close_run_the_right_way_not_cross_and_stay_in_the_domain() -> None:
    s = plane()
    with pytest.raises(TrimError, match=r"curves\[0\]: must end where curves\[1\] starts"):
        TrimLoop((line_pcurve((0, 0), (1, 0)), line_pcurve((1, 0.5), (0, 0))))
    with pytest.raises(TrimError, match="inner\\[0\\]: must run clockwise"):
        TrimmedSurface(s, domain_loop(s), (hole(0.1, (0.5, 0.5)),))
    with pytest.raises(TrimError, match="outer: must run counter-clockwise"):
        TrimmedSurface(s, domain_loop(s).reversed())
    with pytest.raises(TrimError, match="must not cross"):
        oriented_trim(s, domain_loop(s), [hole(0.2, (0.5, 0.5)), hole(0.2, (0.6, 0.5))])
    with pytest.raises(TrimError, match="must lie in the surface's domain"):
        oriented_trim(s, domain_loop(s), [hole(0.2, (0.95, 0.5))])
    with pytest.raises(TrimError, match="2-D BSplineCurve"):
        TrimLoop((BSplineCurve([[0, 0, 0], [1, 0, 0], [0, 1, 0]], 1),))


def test_the_trim_follows_control_point_edits_and_a_new_domain() -> None:
    t = three_holes()
    obj = trimmed_object(SurfaceObject("plate", t.surface), t)
    moved = obj.with_points([(1, 1)], [[10, 10, 5]])
    assert isinstance(moved, TrimmedSurfaceObject) and moved.inner == obj.inner
    s = t.surface
    stretched = BSplineSurface(s.control_net, s.degree, knots=(np.repeat([0.0, 2.0], 4), np.repeat([1.0, 4.0], 4)))
    mapped = obj.with_geometry(stretched)
    assert mapped.surface.domain == ((0.0, 2.0), (1.0, 4.0))
    # the same face: same area, a hole centre at the same 3-D point
    assert trimmed_area(mapped.trimmed) == pytest.approx(trimmed_area(t), rel=1e-12)
    old, new = obj.inner[0].curves[0], mapped.inner[0].curves[0]
    np.testing.assert_allclose(new.control_points, old.control_points * [2, 3] + [0, 1], rtol=0, atol=4 * EPS)
    uv_old, uv_new = old.evaluate([0.3]), new.evaluate([0.3])
    np.testing.assert_allclose(stretched.evaluate(uv_new[:, 0], uv_new[:, 1]), s.evaluate(uv_old[:, 0], uv_old[:, 1]),
                               atol=1e-12)


def test_untrim_one_hole_or_all() -> None:
    t = three_holes()
    one = t.without_inner(1)
    assert len(one.inner) == 2 and one.inner[0] is t.inner[0] and one.inner[1] is t.inner[2]
    assert trimmed_area(t.without_inner()) == pytest.approx(1600, rel=100 * EPS)
    with pytest.raises(TrimError, match="no hole 5"):
        t.without_inner(5)


def test_edges_lie_on_the_surface_and_a_duplicated_edge_within_its_tolerance() -> None:
    s = bump()
    t = oriented_trim(s, domain_loop(s), [hole(0.2, (0.5, 0.5))])
    edges = loop_edges(t)
    assert len(edges) == 5
    uv = edges[-1].uv
    np.testing.assert_allclose(edges[-1].points, np.array([s.evaluate([a], [b])[0, 0] for a, b in uv]), atol=1e-12)
    curve = edge_curve(t, 1, 0, 1e-5)
    dense = np.linspace(*t.inner[0].curves[0].domain, 400)
    exact = np.array([s.evaluate([a], [b])[0, 0] for a, b in t.inner[0].curves[0].evaluate(dense)])
    grid = np.linspace(0, 1, 4001)
    fitted = curve.evaluate(grid)
    worst = 0.0
    for q in exact:                      # each exact point's distance to the fitted curve (bounded search)
        k = int(np.argmin(np.linalg.norm(fitted - q, axis=1)))
        lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, 4000)]
        best = optimize.minimize_scalar(lambda x, q=q: float(np.linalg.norm(curve.evaluate([x])[0] - q)),
                                        bounds=(lo, hi), method="bounded", options={"xatol": 1e-12})
        worst = max(worst, float(best.fun))
    assert worst <= 1e-5


def test_the_closest_point_avoids_the_hole() -> None:
    s = plane(1.0)
    t = oriented_trim(s, domain_loop(s), [hole(0.2, (0.5, 0.5))])
    above_hole = closest_point(t, [0.5, 0.5, 1.0])
    assert above_hole.on_boundary and above_hole.distance == pytest.approx(np.hypot(1.0, 0.2), rel=1e-3)
    above_face = closest_point(t, [0.1, 0.2, 0.5])
    assert not above_face.on_boundary and above_face.point == pytest.approx([0.1, 0.2, 0.0], abs=1e-12)


def test_trims_travel_in_design_files_version_3_and_version_2_files_load_unchanged() -> None:
    t = three_holes()
    design = Design((trimmed_object(SurfaceObject("plate", t.surface), t),))
    text = dumps(design)
    data = json.loads(text)
    assert data["version"] == 3 and len(data["objects"][0]["trim"]["inner"]) == 3
    again = loads(text)
    assert dumps(again) == text and trimmed_area(again.objects[0].trimmed) == pytest.approx(trimmed_area(t))
    plain = design_to_dict(Design((SurfaceObject("plain", t.surface),)))
    assert plain["version"] == 2 and design_from_dict(plain).objects[0] == SurfaceObject("plain", t.surface)


def test_a_broken_trim_in_a_file_is_named_by_its_place() -> None:
    t = three_holes()
    data = json.loads(dumps(Design((trimmed_object(SurfaceObject("plate", t.surface), t),))))
    data["objects"][0]["trim"]["inner"][1][0]["weights"][2] = -1
    with pytest.raises(DesignFileError) as bad:
        design_from_dict(data)
    assert any(e.startswith("objects[0].trim.inner[1][0].weights") for e in bad.value.errors), bad.value.errors
    data = json.loads(dumps(Design((trimmed_object(SurfaceObject("plate", t.surface), t),))))
    data["objects"][0]["trim"]["inner"][0] = data["objects"][0]["trim"]["inner"][0][::-1]
    pts = data["objects"][0]["trim"]["inner"][2][0]["control_points"]
    data["objects"][0]["trim"]["inner"][2][0]["control_points"] = pts[::-1]
    with pytest.raises(DesignFileError) as bad:
        design_from_dict(data)
    assert any("trim.inner[2]: must run clockwise" in e for e in bad.value.errors), bad.value.errors


@pytest.mark.parametrize("mode", ["closed", "clamped", "open"])
def test_a_reversed_pcurve_is_the_same_curve_run_backwards(mode: str) -> None:
    from core.construct.fitting import interpolate
    from core.trim.model import reverse_curve

    a = np.linspace(0, 2 * np.pi, 13)[:-1]
    points = np.column_stack([np.cos(a), 0.7 * np.sin(a) + 0.1 * np.cos(3 * a)])
    curve = interpolate(points, 3, closed=True) if mode == "closed" else BSplineCurve(points, 3, mode=mode)
    back = reverse_curve(curve)
    lo, hi = curve.domain
    t = np.linspace(lo, hi, 97)
    assert back.domain == pytest.approx(curve.domain, abs=4 * EPS)
    np.testing.assert_allclose(back.evaluate(lo + hi - t), curve.evaluate(t), rtol=0, atol=16 * EPS)
