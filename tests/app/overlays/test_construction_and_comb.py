"""The overlays of the selected curve: the construction at t draws core's de Boor / de Casteljau
points (checked against independent evaluations too), the comb's teeth are core's curvature
times the scale, the strong hull holds the active span; each overlay follows edits and drags in
place and adds / removes its actors with its toggle and with its object."""
from __future__ import annotations

import numpy as np
import pytest

from app.overlays.construction_panel import SLIDER_STEPS, ConstructionPanel, overlay_actions
from app.scene.overlays import install_overlays
from core.analysis.differential import curvature
from core.analysis.hull import convex_hull
from core.construct.conics import circle
from core.design.model import CurveObject, Design, SurfaceObject, with_point
from core.geometry.bezier import bezier_curve, de_boor, de_casteljau
from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3
from core.geometry.surface import BSplineSurface
from tests.app.conftest import drag, save_grab, screen_pos


@pytest.fixture
def overlays(window):  # type: ignore[no-untyped-def]
    made = install_overlays(window.doc, window.viewport)
    yield made
    made.close()


def shown_actors(window) -> list:  # type: ignore[no-untyped-def]
    return list(window.plotter.renderer.actors.values())


def selected_curve(window) -> BSplineCurve:  # type: ignore[no-untyped-def]
    return window.doc.object(window.doc.selected_id).curve


def load_curve(window, curve: BSplineCurve) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design((CurveObject("c", curve),)))


def test_construction_draws_the_de_boor_triangle(window, overlays) -> None:  # type: ignore[no-untyped-def]
    construction = overlays.construction
    construction.set_enabled(True)
    construction.set_fraction(0.3)
    curve = selected_curve(window)
    t = curve.domain[0] + 0.3 * (curve.domain[1] - curve.domain[0])
    expected = [pad3(level) for level in de_boor(curve, t)]
    np.testing.assert_allclose(np.asarray(construction.triangle.points), np.vstack(expected), atol=1e-12)
    assert [len(level) for level in construction.levels] == [4, 3, 2, 1]
    levels = np.asarray(construction.triangle.point_data["level"])
    np.testing.assert_array_equal(levels, np.repeat(np.arange(4), [4, 3, 2, 1]))
    # independent references: C(t) from the curve's evaluation, the span's points from the knots
    np.testing.assert_allclose(np.asarray(construction.point.points)[0], pad3(curve.evaluate([t]))[0],
                               atol=1e-12)
    span = int(np.searchsorted(curve.knots, t, side="right")) - 1
    np.testing.assert_allclose(np.asarray(construction.span_points.points),
                               pad3(curve.control_points[span - 3: span + 1]))
    tangent = pad3(curve.derivatives([t], 1)[1])[0]
    np.testing.assert_allclose(construction.tangent, tangent / np.linalg.norm(tangent), atol=1e-12)


def test_construction_of_a_rational_bezier_is_de_casteljau(window, overlays) -> None:  # type: ignore[no-untyped-def]
    pts, w = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0]], [1.0, 3.0, 0.5, 1.0]
    load_curve(window, BSplineCurve(pts, 3, weights=w))
    overlays.construction.set_enabled(True)
    overlays.construction.set_fraction(0.75)
    expected = np.vstack(de_casteljau(pts, 0.75, w))
    np.testing.assert_allclose(np.asarray(overlays.construction.triangle.points), expected, atol=1e-12)
    np.testing.assert_allclose(np.asarray(overlays.construction.point.points)[0],
                               bezier_curve(pts, [0.75], w)[0], atol=1e-12)


def test_construction_follows_a_drag_in_place(window, overlays, qtbot) -> None:  # type: ignore[no-untyped-def]
    construction = overlays.construction
    construction.set_enabled(True)
    construction.set_fraction(0.5)
    actor, before = construction.actors["triangle"], np.asarray(construction.triangle.points).copy()
    count = len(shown_actors(window))
    start = screen_pos(window, window.doc.object(window.doc.selected_id).points3d()[3])
    drag(window, start, start + type(start)(0, 60))
    qtbot.wait(50)
    curve = selected_curve(window)
    assert not np.allclose(curve.control_points[3], [3, 2, 0])     # the drag moved point 3
    t = curve.domain[0] + 0.5 * (curve.domain[1] - curve.domain[0])
    after = np.asarray(construction.triangle.points)
    assert not np.allclose(after, before)
    np.testing.assert_allclose(after, np.vstack([pad3(x) for x in de_boor(curve, t)]), atol=1e-12)
    assert construction.actors["triangle"] is actor and len(shown_actors(window)) == count


def test_construction_follows_the_degree(window, overlays) -> None:  # type: ignore[no-untyped-def]
    overlays.construction.set_enabled(True)
    object_id = window.doc.selected_id
    obj = window.doc.object(object_id)
    window.doc.set_object(object_id, obj.with_geometry(obj.curve.with_degree(5)))
    assert overlays.construction.triangle.n_points == 6 * 7 // 2


@pytest.mark.parametrize("name", ["construction", "comb", "strong_hull"])
def test_actors_come_and_go_with_toggle_object_and_selection(window, overlays, name) -> None:  # type: ignore[no-untyped-def]
    overlay = getattr(overlays, name)
    before = len(shown_actors(window))
    overlay.set_enabled(True)
    added = list(overlay.actors.values())
    assert added and all(a in shown_actors(window) for a in added)
    overlay.set_enabled(False)
    assert not overlay.actors and len(shown_actors(window)) == before
    overlay.set_enabled(True)
    window.doc.remove_object(window.doc.selected_id)             # its object goes: so do its actors
    assert not overlay.actors and overlay.target is None
    surface = SurfaceObject("s", BSplineSurface(np.random.default_rng(1).normal(size=(4, 4, 3)), 3))
    window.doc.select(window.doc.insert_object(surface))          # a surface: nothing to draw
    assert not overlay.actors
    curve_id = window.doc.insert_object(CurveObject("c", BSplineCurve(np.eye(3) * [1, 2, 3], 2)))
    window.doc.select(curve_id)
    assert overlay.actors and overlay.target == curve_id


def test_comb_teeth_are_curvature_times_scale(window, overlays) -> None:  # type: ignore[no-untyped-def]
    comb = overlays.comb
    comb.set_density(9)
    comb.set_scale(0.7)
    comb.set_enabled(True)
    curve = selected_curve(window)
    base, tips = comb.teeth()
    np.testing.assert_allclose(base, pad3(curve.evaluate(comb.params)), atol=1e-12)
    lengths = np.linalg.norm(tips - base, axis=1)
    np.testing.assert_allclose(lengths, 0.7 * curvature(curve, comb.params), rtol=1e-9, atol=1e-12)
    tangents = pad3(curve.derivatives(comb.params, 1)[1])
    np.testing.assert_allclose(np.einsum("ij,ij->i", tips - base, tangents), 0, atol=1e-9)
    spans = np.unique(curve.knots).size - 1
    assert comb.params.size == 9 * spans + 1


def test_comb_of_a_circle_points_outwards(window, overlays) -> None:  # type: ignore[no-untyped-def]
    load_curve(window, circle(2.0))
    overlays.comb.set_scale(1.5)
    overlays.comb.set_enabled(True)
    _, tips = overlays.comb.teeth()
    # curvature 1/2 everywhere: every tip lies 1.5 / 2 outside the circle of radius 2
    np.testing.assert_allclose(np.linalg.norm(tips[:, :2], axis=1), 2.0 + 1.5 / 2.0, rtol=1e-9)
    overlays.comb.fit_scale()
    base, tips = overlays.comb.teeth()
    assert np.linalg.norm(tips - base, axis=1).max() == pytest.approx(0.2 * np.hypot(4, 4))


def test_comb_follows_an_edit(window, overlays) -> None:  # type: ignore[no-untyped-def]
    comb = overlays.comb
    comb.set_enabled(True)
    fitted = comb.scale
    object_id = window.doc.selected_id
    window.doc.set_object(object_id, with_point(window.doc.object(object_id), 2, [2, -4, 0]))
    curve = selected_curve(window)
    base, tips = comb.teeth()
    assert comb.scale == fitted                                  # fitted once, not on every edit
    np.testing.assert_allclose(np.linalg.norm(tips - base, axis=1), fitted * curvature(curve, comb.params),
                               rtol=1e-9, atol=1e-12)


def test_strong_hull_active_span_holds_the_construction_point(window, overlays) -> None:  # type: ignore[no-untyped-def]
    overlays.strong_hull.set_enabled(True)
    overlays.construction.set_enabled(True)
    curve = selected_curve(window)
    for fraction in (0.1, 0.45, 0.9):
        overlays.construction.set_fraction(fraction)           # the hull follows the construction
        hull = overlays.strong_hull
        assert hull.fraction == fraction and hull.span_count == 4
        span_points = pad3(curve.control_points[hull.active_span - 3: hull.active_span + 1])
        np.testing.assert_allclose(np.asarray(overlays.construction.span_points.points), span_points)
        drawn = np.asarray(hull.active_mesh.points)
        assert convex_hull(span_points).contains(drawn).all()
        c = np.asarray(overlays.construction.point.points)
        assert convex_hull(drawn).contains(c).all()


def test_panel_slider_play_and_actions(window, overlays, qtbot) -> None:  # type: ignore[no-untyped-def]
    actions = overlay_actions(overlays, window)
    panel = ConstructionPanel(overlays, actions["construction"])
    qtbot.addWidget(panel)
    actions["construction"].setChecked(True)
    assert overlays.construction.enabled and overlays.construction.actors
    panel.slider.setValue(SLIDER_STEPS // 4)
    assert overlays.construction.fraction == 0.25
    assert panel.value_label.text() == "t = 0.25"
    panel.play_button.click()
    qtbot.waitUntil(lambda: overlays.construction.fraction > 0.3, timeout=20_000)  # a wait, not a speed test
    panel.play_button.click()
    assert not panel.timer.isActive()
    panel.scale.setValue(2.5)
    panel.density.setValue(5)
    assert (overlays.comb.scale, overlays.comb.density) == (2.5, 5)
    actions["comb"].setChecked(True)
    actions["strong_hull"].setChecked(True)
    assert overlays.comb.actors and overlays.strong_hull.actors
    assert save_grab(window, "overlays").exists()
    actions["construction"].setChecked(False)
    assert not overlays.construction.actors


def test_comb_fits_its_scale_when_first_shown(window, overlays, qtbot) -> None:  # type: ignore[no-untyped-def]
    load_curve(window, circle(2.0))
    panel = ConstructionPanel(overlays)
    qtbot.addWidget(panel)
    overlays.comb.set_enabled(True)
    base, tips = overlays.comb.teeth()
    # radius 2: curvature 1/2; the longest tooth is a fifth of the control points' diagonal
    assert overlays.comb.scale == pytest.approx(0.2 * np.hypot(4, 4) * 2)
    assert panel.scale.value() == pytest.approx(overlays.comb.scale, abs=1e-4)
    np.testing.assert_allclose(np.linalg.norm(tips - base, axis=1), 0.2 * np.hypot(4, 4), rtol=1e-9)


def test_basis_plot_line_follows_the_parameter(window, overlays) -> None:  # type: ignore[no-untyped-def]
    from app.overlays.parameter_line import ParameterLine

    marker = ParameterLine(window.basis_plot, overlays.construction)
    assert not marker.line.isVisible()
    overlays.construction.set_enabled(True)
    overlays.construction.set_fraction(0.4)
    lo, hi = selected_curve(window).domain
    assert marker.line.isVisible() and marker.line.value() == pytest.approx(lo + 0.4 * (hi - lo))
    overlays.construction.set_enabled(False)
    assert not marker.line.isVisible()


def test_window_wiring_menus_dock_and_examples(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from core.design.resources import resource
    from tests.app.conftest import menu_actions

    ui = window.overlay_ui
    open_example = window.examples.open_example
    if True:
        view_texts = [a.text() for a in menu_actions(window, "View")]
        assert {"Construction at t", "Curvature comb", "Strong convex hull"} <= set(view_texts)
        assert menu_actions(window, "Help")[0] is window.table.action("help.examples")
        assert not ui.dock.isVisible()
        ui.actions["construction"].trigger()
        assert ui.dock.isVisible() and ui.overlays.construction.actors
        assert open_example(resource("examples") / "de-casteljau-075.json")
        assert window.files.path is None                   # an untitled copy, not the shipped file
        assert ui.overlays.construction.fraction == 0.75
        curve = selected_curve(window)
        np.testing.assert_allclose(np.asarray(ui.overlays.construction.triangle.points),
                                   np.vstack(de_casteljau(curve.control_points, 0.75)), atol=1e-12)
        assert open_example(resource("examples") / "polynomial-wiggle.json")
        assert ui.actions["comb"].isChecked() and ui.overlays.comb.actors
        base, tips = ui.overlays.comb.teeth()
        assert np.linalg.norm(tips - base, axis=1).max() > 0            # the polynomial is selected


@pytest.mark.parametrize("mode", ["clamped", "closed"])
def test_strong_hull_updates_only_what_a_drag_moves_and_agrees_with_core(window, overlays, mode) -> None:  # type: ignore[no-untyped-def]
    from core.analysis.hull import strong_convex_hulls

    pts = np.column_stack([np.arange(9.0), np.sin(np.arange(9.0)) * 2, np.cos(np.arange(9.0))])
    load_curve(window, BSplineCurve(pts, 3, mode=mode))
    hull = overlays.strong_hull
    hull.set_enabled(True)
    object_id = window.doc.selected_id
    for index, xyz in ((0, [0, 3, 1]), (4, [4, -3, 2]), (8, [8, 1, -2])):
        window.doc.set_object(object_id, with_point(window.doc.object(object_id), index, xyz))
        curve = selected_curve(window)
        expected = strong_convex_hulls(curve)
        mesh = hull.hulls_mesh
        triangles = np.asarray(mesh.faces).reshape(-1, 4)[:, 1:]
        drawn = np.asarray(mesh.points)[triangles]                       # (t, 3, 3) corners
        np.testing.assert_allclose(drawn, np.vstack([pad3(h.vertices)[h.triangles] for h in expected]))
        assert mesh.n_lines == sum(h.kind == "segment" for h in expected)


def test_a_drag_recomputes_only_the_hulls_of_the_spans_it_moves(window, overlays, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import app.scene.overlays.strong_hull as module

    pts = np.column_stack([np.arange(12.0), np.sin(np.arange(12.0)), np.zeros(12)])
    load_curve(window, BSplineCurve(pts, 3))
    overlays.strong_hull.set_enabled(True)
    calls: list[int] = []
    monkeypatch.setattr(module, "convex_hull", lambda p: calls.append(len(p)) or convex_hull(p))
    object_id = window.doc.selected_id
    window.doc.set_object(object_id, with_point(window.doc.object(object_id), 6, [6, 3, 0]))
    assert len(calls) == 4 + 1                      # the p + 1 spans point 6 supports, and the active span
    calls.clear()
    window.doc.select(object_id, 2)                 # a new selected point: nothing moved
    assert len(calls) == 0
    window.doc.set_object(object_id, with_point(window.doc.object(object_id), 0, [0, 2, 0]))
    assert len(calls) == 1                          # point 0 supports one span, not the active one


def test_comb_of_a_long_curve_keeps_its_teeth_bounded(window, overlays, qtbot) -> None:  # type: ignore[no-untyped-def]
    from app.scene.overlays.comb import MAX_TEETH, MAX_TEETH_MOVING, curvature_vectors

    t = np.linspace(0, 20 * np.pi, 1000)
    load_curve(window, BSplineCurve(np.column_stack([t, np.sin(t), 0 * t]), 3))
    overlays.comb.set_density(16)
    overlays.comb.set_enabled(True)
    spans = 997
    assert overlays.comb.params.size == (MAX_TEETH // spans) * spans + 1 <= MAX_TEETH + 1
    # Fewer teeth while the user interacts (level of detail), all of them after
    quality = window.dragger.quality
    quality.begin_interaction()
    comb = overlays.comb
    assert comb.params.size == max(1, MAX_TEETH_MOVING // spans) * spans + 1 <= MAX_TEETH_MOVING + 1
    base, tips = comb.teeth()
    curve = window.doc.object(window.doc.selected_id).curve
    points, kvec = curvature_vectors(curve, comb.params)
    np.testing.assert_allclose(base, points, atol=1e-12)
    np.testing.assert_allclose(tips, points - comb.scale * kvec, atol=1e-9)
    quality.end_interaction(at_once=True)
    qtbot.waitUntil(lambda: quality.full, timeout=5000)
    assert comb.params.size == (MAX_TEETH // spans) * spans + 1


@pytest.mark.parametrize("example", ["closed-cubic.json", "weight-five.json", "rational-circle.json",
                                     "degree-6-interior-knots.json", "rational-cubic-bezier.json"])
def test_construction_point_is_the_curve_point_on_every_kind_of_curve(window, overlays, example) -> None:  # type: ignore[no-untyped-def]
    from core.design.io import load_design
    from core.design.resources import resource

    window.load_design(load_design(resource("examples") / example))
    construction = overlays.construction
    construction.set_enabled(True)
    for object_id in window.doc.ids():
        window.doc.select(object_id)
        curve = selected_curve(window)
        for fraction in (0.0, 0.37, 0.5, 1.0):
            construction.set_fraction(fraction)
            t = construction.parameter(curve)
            c = np.asarray(construction.point.points)[0]
            np.testing.assert_allclose(c, pad3(curve.evaluate([t]))[0], atol=1e-12)
            assert len(construction.levels) == curve.degree + 1


def test_strong_hull_of_collinear_spans_is_segments(window, overlays) -> None:  # type: ignore[no-untyped-def]
    load_curve(window, BSplineCurve(np.column_stack([np.arange(5.0), 2 * np.arange(5.0)]), 2))
    overlays.strong_hull.set_enabled(True)
    mesh = overlays.strong_hull.hulls_mesh
    assert mesh.n_lines == 3 and mesh.faces.size == 0
    ends = np.asarray(mesh.points)[np.asarray(mesh.lines).reshape(-1, 3)[:, 1:]]
    np.testing.assert_allclose(ends[:, :, 0], [[0, 2], [1, 3], [2, 4]])        # each span's end points
