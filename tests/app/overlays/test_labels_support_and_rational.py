"""The second half of the mathematics overlays: breakpoint labels equal core's multiplicities
and continuity, the local support highlights exactly where the point's basis function is
non-zero (scipy's B-spline basis as the oracle), and the curvature graph plots core's curvature;
each follows edits and drags and adds / removes its actors with its toggle."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from app.scene.overlays import install_overlays
from core.design.model import CurveObject, Design, SurfaceObject, with_point
from core.geometry.curve import BSplineCurve
from core.geometry.knots import continuity_at, multiplicity
from core.geometry.points import pad3
from core.geometry.sampling import span_samples
from core.geometry.surface import BSplineSurface
from tests.app.conftest import save_grab


@pytest.fixture
def overlays(window):  # type: ignore[no-untyped-def]
    made = install_overlays(window.doc, window.viewport)
    yield made
    made.close()


def load(window, obj) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design((obj,)))


def wavy(n: int = 8) -> np.ndarray:
    k = np.arange(float(n))
    return np.column_stack([k, np.sin(k) * 2, np.cos(k)])


def basis_function(knots: np.ndarray, degree: int, f: int, t: np.ndarray) -> np.ndarray:
    """N_f,p(t) from scipy (its basis element on t_f .. t_{f+p+1}), zero outside."""
    element = BSpline.basis_element(knots[f: f + degree + 2], extrapolate=False)
    return np.nan_to_num(element(t), nan=0.0)


# ------------------------------------------------------------------ knots and continuity
def test_knot_labels_state_core_multiplicity_and_continuity(window, overlays) -> None:  # type: ignore[no-untyped-def]
    knots = [0, 0, 0, 0, 1, 2, 2, 3, 3, 3, 4, 4, 4, 4]          # s = 1, 2, 3 inside, degree 3
    curve = BSplineCurve(wavy(10), 3, knots=knots)
    load(window, CurveObject("c", curve))
    labels = overlays.knot_labels
    labels.set_enabled(True)
    np.testing.assert_array_equal(labels.params, [0, 1, 2, 3, 4])
    inner = []
    for t in (1.0, 2.0, 3.0):
        s, k = multiplicity(knots, t), continuity_at(knots, 3, t)
        inner.append(f"t={t:g} ×{s} C{'⁻' if k < 0 else ''}{'⁰¹²³'[abs(k)]}")
    assert labels.labels == ["t=0 ×4 end", *inner, "t=4 ×4 end"]
    assert labels.labels[1:4] == ["t=1 ×1 C²", "t=2 ×2 C¹", "t=3 ×3 C⁰"]
    np.testing.assert_allclose(np.asarray(labels.mesh.points), pad3(curve.evaluate(labels.params)))
    assert list(labels.mesh.point_data["label"])[1:4] == ["t=1 x1 C2", "t=2 x2 C1", "t=3 x3 C0"]
    assert labels.actors["labels"] in window.plotter.renderer.actors.values()


def test_knot_labels_follow_a_drag_and_a_knot_edit(window, overlays) -> None:  # type: ignore[no-untyped-def]
    labels = overlays.knot_labels
    labels.set_enabled(True)
    actor = labels.actors["labels"]
    object_id = window.doc.selected_id
    obj = window.doc.object(object_id)
    window.doc.set_object(object_id, with_point(obj, 3, [1.5, 7.0, 0.0]))
    moved = window.doc.object(object_id).curve
    np.testing.assert_allclose(np.asarray(labels.mesh.points), pad3(moved.evaluate(labels.params)))
    knots = moved.knots.copy()
    knots[5] = knots[4]                                        # a double knot: C^(p-2) there
    window.doc.set_object(object_id, CurveObject(obj.name, moved.with_knots(knots), obj.display))
    value = knots[4]
    label = labels.labels[list(labels.params).index(value)]
    assert label.endswith(f"×2 C{'⁰¹²³'[continuity_at(knots, 3, value)]}")
    assert labels.actors["labels"] is actor                    # the same actor, new texts
    labels.set_enabled(False)
    assert not labels.actors and actor not in window.plotter.renderer.actors.values()


def test_knot_labels_paint_their_texts_once_and_a_drag_moves_only_their_boxes(window, overlays) -> None:  # type: ignore[no-untyped-def]
    """The texts are painted once into one texture (VTK's label mapper rasterised them in
    every frame); each box is its text's extent plus the margin, drawn from the text's corner
    less the margin, in whole pixels; a drag moves the boxes and leaves the texture as it was."""
    from vtkmodules.vtkRenderingCore import vtkTextProperty, vtkTextRenderer

    from app.scene.overlays.knot_labels import FONT_SIZE, MARGIN

    load(window, CurveObject("c", BSplineCurve(wavy(8), 3)))
    labels = overlays.knot_labels
    labels.set_enabled(True)
    window.plotter.render()
    atlas = labels.atlas
    prop = vtkTextProperty()
    prop.SetFontSize(FONT_SIZE)
    prop.SetFontFamilyToArial()
    prop.SetBold(True)
    for text, size in zip(labels.mesh.point_data["label"], atlas.sizes):
        box = [0, 0, 0, 0]
        vtkTextRenderer.GetInstance().GetBoundingBox(prop, str(text), box, window.plotter.render_window.GetDPI())
        assert tuple(size) == (box[1] - box[0] + 1 + 2 * MARGIN, box[3] - box[2] + 1 + 2 * MARGIN)
    corners = np.asarray(atlas.mesh.points)[::4, :2]
    assert np.all(corners == np.round(corners))
    texture_time = atlas.texture.GetInput().GetMTime()
    object_id = window.doc.selected_id
    obj = window.doc.object(object_id)
    window.doc.set_object(object_id, with_point(obj, 3, [1.5, 7.0, 0.0]))
    window.plotter.render()
    assert not np.allclose(np.asarray(atlas.mesh.points)[::4, :2], corners)
    assert atlas.texture.GetInput().GetMTime() == texture_time


def test_closed_curve_labels_its_seam_once_with_continuity(window, overlays) -> None:  # type: ignore[no-untyped-def]
    curve = BSplineCurve(wavy(7), 3, mode="closed")
    load(window, CurveObject("c", curve))
    overlays.knot_labels.set_enabled(True)
    lo, hi = curve.domain
    params = overlays.knot_labels.params
    assert params[0] == lo and hi not in params and params.size == 7
    assert all(label.endswith("×1 C²") for label in overlays.knot_labels.labels)


def test_a_long_curve_labels_its_ends_its_multiple_knots_and_evenly_spaced_others(window, overlays) -> None:  # type: ignore[no-untyped-def]
    from app.scene.overlays.knot_labels import MAX_LABELS

    t = np.linspace(0, 20 * np.pi, 400)
    curve = BSplineCurve(np.column_stack([t, np.sin(t), 0 * t]), 3)
    knots = curve.knots.copy()
    knots[200] = knots[201]                                    # one double knot among 397 breakpoints
    curve = curve.with_knots(knots)
    load(window, CurveObject("long", curve))
    labels = overlays.knot_labels
    labels.set_enabled(True)
    assert labels.params.size == MAX_LABELS
    assert labels.params[0] == curve.domain[0] and labels.params[-1] == curve.domain[1]
    assert knots[201] in labels.params
    for value, text in zip(labels.params[1:-1], labels.labels[1:-1]):
        assert text.startswith(f"t={value:.4g} ×{multiplicity(knots, value)} ")
    breaks = np.unique(knots[3:-3])
    gaps = np.diff(np.searchsorted(breaks, labels.params))     # spread along the curve, not bunched
    assert gaps.max() <= np.ceil(breaks.size / (MAX_LABELS - 1)) + 1


# ------------------------------------------------------------------ local support
@pytest.mark.parametrize("mode", ["clamped", "closed", "open"])
@pytest.mark.parametrize("index", [0, 1, 4, 7])
def test_local_support_is_where_the_basis_function_is_positive(window, overlays, mode, index) -> None:  # type: ignore[no-untyped-def]
    from app.scene.overlays.local_support import PER_SPAN

    curve = BSplineCurve(wavy(8), 3, mode=mode)
    load(window, CurveObject("c", curve))
    support = overlays.local_support
    support.set_enabled(True)
    assert not support.actors                                   # no point selected: nothing drawn
    window.doc.select(window.doc.selected_id, index)
    assert support.actors
    samples = span_samples(curve.direction, PER_SPAN)
    functions = [index, index + 8] if mode == "closed" and index < 3 else [index]
    positive = sum(basis_function(curve.knots, 3, f, samples) for f in functions) > 0
    highlighted = np.zeros(samples.size, bool)
    ends = np.zeros(samples.size, bool)
    for lo, hi in support.intervals:
        highlighted |= (samples >= lo) & (samples <= hi)
        ends |= (samples == lo) | (samples == hi)
    assert np.all(highlighted[positive])                        # every sample the point moves is drawn
    assert not np.any(highlighted & ~positive & ~ends)          # and no other, but the pieces' ends
    drawn = np.asarray(support.mesh.points)
    expected = np.vstack([pad3(curve.evaluate(samples[(samples >= lo) & (samples <= hi)]))
                          for lo, hi in support.intervals])
    np.testing.assert_allclose(drawn, expected, atol=1e-12)


def test_local_support_follows_a_drag_and_the_selection(window, overlays) -> None:  # type: ignore[no-untyped-def]
    support = overlays.local_support
    support.set_enabled(True)
    object_id = window.doc.selected_id
    window.doc.select(object_id, 3)
    first = list(support.intervals)
    window.doc.set_object(object_id, with_point(window.doc.object(object_id), 3, [0.0, 9.0, 0.0]))
    curve = window.doc.object(object_id).curve
    lo, hi = first[0]
    t = np.asarray(support.mesh.points)
    np.testing.assert_allclose(t[[0, -1]], pad3(curve.evaluate([lo, hi])), atol=1e-12)
    window.doc.select(object_id, 0)
    assert support.intervals[0][0] == curve.domain[0] and support.intervals != first
    window.doc.select(object_id, None)
    assert not support.actors


def test_surface_support_outlines_the_patch_rectangle(window, overlays) -> None:  # type: ignore[no-untyped-def]
    u, v = np.meshgrid(np.arange(6.0), np.arange(5.0), indexing="ij")
    surface = BSplineSurface(np.stack([u, v, np.sin(u) * np.cos(v)], axis=-1), (3, 2))
    load(window, SurfaceObject("s", surface))
    support = overlays.local_support
    support.set_enabled(True)
    window.doc.select(window.doc.selected_id, (2, 1))
    (iu, iv), = support.rectangles
    tu, tv = surface.knots
    (ulo, uhi), (vlo, vhi) = surface.domain
    assert iu == (max(tu[2], ulo), min(tu[6], uhi)) and iv == (max(tv[1], vlo), min(tv[4], vhi))
    # the patch is where N_2,3(u) N_1,2(v) > 0: its outline's corners are the surface there
    drawn = np.asarray(support.mesh.points)
    corners = surface.evaluate([iu[0], iu[1]], [iv[0], iv[1]])
    for corner in corners.reshape(-1, 3):
        assert np.min(np.linalg.norm(drawn - corner, axis=1)) < 1e-12
    inside = (iu[0] + iu[1]) / 2, (iv[0] + iv[1]) / 2
    assert basis_function(tu, 3, 2, np.array([inside[0]]))[0] > 0
    assert basis_function(tv, 2, 1, np.array([inside[1]]))[0] > 0
    assert basis_function(tu, 3, 2, np.array([iu[1] + 1e-9]))[0] == 0


# ------------------------------------------------------------------ curvature graph
def test_curvature_graph_plots_core_curvature_and_follows_edits_not_point_selection(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from app.overlays.curvature_plot import CurvaturePlot
    from core.analysis.differential import curvature, signed_curvature
    from core.construct.conics import circle

    plot = CurvaturePlot(window.doc)
    qtbot.addWidget(plot)
    curve = window.doc.object(window.doc.selected_id).curve
    t, kappa = plot.graph.getData()
    # the seven-point cubic lies in the XY plane: its curvature is plotted signed
    np.testing.assert_allclose(kappa, signed_curvature(curve, t), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(np.abs(kappa), curvature(curve, t), rtol=1e-12, atol=1e-15)
    assert kappa.min() < 0 < kappa.max()                        # it turns both ways
    assert set(np.unique(curve.knots)) <= set(t)                # every breakpoint is a sample
    assert t[0] == curve.domain[0] and t[-1] == curve.domain[1] and np.all(np.diff(t) > 0)
    marks_x, _ = plot.knot_marks.getData()
    np.testing.assert_array_equal(np.unique(marks_x), np.unique(curve.knots))
    object_id = window.doc.selected_id
    window.doc.set_object(object_id, with_point(window.doc.object(object_id), 2, [2.0, -5.0, 0.0]))
    qtbot.waitUntil(lambda: not plot._pending)
    moved = window.doc.object(object_id).curve
    np.testing.assert_allclose(plot.graph.getData()[1], signed_curvature(moved, t), rtol=1e-12, atol=1e-15)
    shown = plot.graph.getData()[1].copy()
    calls: list[int] = []
    plot.refresh = lambda: calls.append(1)                     # type: ignore[method-assign]
    window.doc.select(object_id, 4)                             # a point only: the graph stays
    qtbot.wait(10)
    assert not calls and np.array_equal(plot.graph.getData()[1], shown)
    del plot.refresh
    load(window, CurveObject("circle", circle(2.0)))           # rational: κ = 1/r everywhere
    qtbot.waitUntil(lambda: plot.kappa.size > 0 and abs(plot.kappa[0] - 0.5) < 1e-9)
    np.testing.assert_allclose(plot.kappa, 0.5, rtol=1e-9)
    qtbot.waitUntil(lambda: "length 12.566" in plot.caption.text())           # 2 pi r, once edits pause
    plot.set_shown(False)                                       # hidden: an edit only marks it stale
    load(window, CurveObject("wavy", BSplineCurve(wavy(6), 3)))
    qtbot.wait(10)
    np.testing.assert_allclose(plot.kappa, 0.5, rtol=1e-9)
    plot.set_shown(True)
    qtbot.waitUntil(lambda: not np.allclose(plot.kappa, 0.5))
    np.testing.assert_allclose(plot.kappa, curvature(window.doc.object(window.doc.selected_id).curve, plot.t),
                               rtol=1e-12, atol=1e-15)


def test_curvature_graph_redraws_a_drag_every_few_frames_and_ends_on_its_last_step(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """30 drag steps 10 ms apart (a 100 Hz mouse) redraw the graph at most once per
    ``min_interval_s`` (every step before: 8-10 ms of each frame on a long curve), and the graph
    left on the screen is the curvature of the curve after the last step."""
    import time

    from app.overlays.curvature_plot import CurvaturePlot
    from core.analysis.differential import signed_curvature

    plot = CurvaturePlot(window.doc)
    qtbot.addWidget(plot)
    plot.show()
    qtbot.waitUntil(lambda: not plot._pending)
    redraws: list[float] = []
    real = plot.refresh

    def counted() -> None:
        redraws.append(time.perf_counter())
        real()

    plot.refresh = counted                                      # type: ignore[method-assign]
    object_id = window.doc.selected_id
    began = time.perf_counter()
    for step in range(30):
        obj = window.doc.object(object_id)
        window.doc.set_object(object_id, with_point(obj, 3, [2.0, 1.0 + 0.1 * step, 0.0]))
        qtbot.wait(10)
    qtbot.waitUntil(lambda: not plot._pending)
    elapsed = time.perf_counter() - began
    assert 1 <= len(redraws) <= elapsed / plot.min_interval_s + 2
    assert np.all(np.diff(redraws) >= plot.min_interval_s - 0.005)
    last = window.doc.object(object_id).curve
    t, shown = plot.graph.getData()
    np.testing.assert_allclose(shown, signed_curvature(last, t), rtol=1e-12, atol=1e-15)


def test_curvature_graph_is_empty_for_a_surface(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from app.overlays.curvature_plot import CurvaturePlot

    plot = CurvaturePlot(window.doc)
    qtbot.addWidget(plot)
    u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    load(window, SurfaceObject("s", BSplineSurface(np.stack([u, v, u * v], axis=-1), 2)))
    qtbot.waitUntil(lambda: plot.kappa.size == 0)
    assert plot.caption.text() == "Curvature: select a curve"


def test_window_wiring_of_the_second_half(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from tests.app.conftest import menu_actions

    ui = window.overlay_ui
    texts = {a.text() for a in menu_actions(window, "View")}
    assert {"Knots and continuity", "Local support", "Rational view (homogeneous)", "Curvature graph"} <= texts
    assert set(menu_actions(window, "View")) >= {ui.actions["knot_labels"], ui.actions["local_support"]}
    assert window.tabifiedDockWidgets(ui.curvature_dock) == [window.basis_plot.parentWidget()]
    assert not ui.curvature_plot.shown                          # behind the basis functions at start
    ui.actions["knot_labels"].setChecked(True)
    assert ui.overlays.knot_labels.actors
    window.doc.select(window.doc.selected_id, 2)
    ui.actions["local_support"].setChecked(True)
    assert ui.overlays.local_support.actors
    ui.actions["rational_view"].setChecked(True)
    assert ui.overlays.rational_view.actors
    ui.curvature_dock.raise_()
    qtbot.waitUntil(lambda: ui.curvature_plot.shown and ui.curvature_plot.kappa.size > 0)
    assert save_grab(window, "knots-support-curvature").exists()
    ui.actions["knot_labels"].setChecked(False)
    assert not ui.overlays.knot_labels.actors


# ------------------------------------------------------------------ rational view
@pytest.mark.parametrize("example", ["rational-circle.json", "weight-five.json", "rational-cubic-bezier.json"])
def test_rational_view_projects_the_homogeneous_bspline_onto_the_curve(window, overlays, example) -> None:  # type: ignore[no-untyped-def]
    from core.design.io import load_design
    from core.design.resources import resource

    window.load_design(load_design(resource("examples") / example))
    view = overlays.rational_view
    view.set_enabled(True)
    shown = 0
    for object_id in window.doc.ids():
        window.doc.select(object_id)
        curve = window.doc.object(object_id).curve
        if not view.actors:                                    # only planar curves are shown
            assert np.any(pad3(curve.control_points)[:, 2] != 0)
            continue
        # C^w is the plain B-spline of (w x, w y, w): scipy on the stored (wrapped) points
        w = curve.wrapped_weights
        homogeneous = np.column_stack([curve.wrapped_control_points[:, :2] * w[:, None], w])
        oracle = BSpline(curve.knots, homogeneous, curve.degree)(view.params)
        lifted = np.asarray(view.meshes["lifted"].points)
        np.testing.assert_allclose(lifted, oracle, atol=1e-12)
        # its central projection onto w = 1 is the rational curve
        np.testing.assert_allclose(lifted[:, :2] / lifted[:, 2:], curve.evaluate(view.params)[:, :2], atol=1e-12)
        image = np.asarray(view.meshes["image"].points)
        np.testing.assert_allclose(image[:, 2], 1.0)
        cone = np.asarray(view.meshes["cone"].points)
        np.testing.assert_array_equal(cone[0], [0, 0, 0])
        assert cone.shape[0] == image.shape[0] + 1                  # small curves: every sample on the rim
        np.testing.assert_allclose(cone[1:, :2] / cone[1:, 2:], image[:, :2], atol=1e-12)   # rays through both
        assert np.all(np.linalg.norm(cone[1:], axis=1) >= np.linalg.norm(lifted, axis=1) - 1e-12)
        shown += 1
    assert shown > 0


def test_rational_view_of_a_long_curve_draws_evenly_spaced_rays_through_its_weighted_points(window, overlays) -> None:  # type: ignore[no-untyped-def]
    """A 600-point curve gets MOST_RAYS rays, the first and last point among them,
    each from the apex (the origin of homogeneous space) through a weighted point (w x, w y, w)."""
    from app.scene.overlays.rational_view import MOST_RAYS

    t = np.linspace(0, 12 * np.pi, 600)
    weights = 1.0 + 0.5 * np.cos(t) ** 2
    curve = BSplineCurve(np.column_stack([t, np.sin(t), 0 * t]), 3, weights=weights)
    load(window, CurveObject("long", curve))
    view = overlays.rational_view
    view.set_enabled(True)
    rays = np.asarray(view.meshes["rays"].points)
    np.testing.assert_array_equal(rays[0], [0, 0, 0])
    ends = rays[1:]
    assert len(ends) == MOST_RAYS
    weighted = np.column_stack([curve.control_points[:, :2] * weights[:, None], weights])
    image = weighted / weighted[:, 2:]
    through = [int(np.argmin(np.linalg.norm(np.cross(weighted, e), axis=1))) for e in ends]
    assert through[0] == 0 and through[-1] == len(weights) - 1
    assert np.all(np.diff(through) > 0) and np.diff(through).max() <= np.ceil(600 / (MOST_RAYS - 1))
    for end, i in zip(ends, through):
        np.testing.assert_allclose(np.cross(end, weighted[i]), 0, atol=1e-9)      # on the ray through P^w_i
        assert np.linalg.norm(end) >= max(np.linalg.norm(weighted[i]), np.linalg.norm(image[i])) - 1e-12


def test_rational_view_thins_its_cone_while_the_user_interacts_and_draws_it_whole_after(window, overlays,
                                                                                        qtbot) -> None:  # type: ignore[no-untyped-def]
    """While a gesture lasts the translucent fan has CONE_RIM_MOVING rim points (its
    long thin triangles cost llvmpipe by their number); the still frame after it CONE_RIM again,
    on the curve's samples either way."""
    from app.scene.overlays.rational_view import CONE_RIM, CONE_RIM_MOVING

    t = np.linspace(0, 12 * np.pi, 600)
    curve = BSplineCurve(np.column_stack([t, np.sin(t), 0 * t]), 3, weights=1.0 + 0.5 * np.cos(t) ** 2)
    load(window, CurveObject("long", curve))
    view = overlays.rational_view
    view.set_enabled(True)
    quality = window.dragger.quality

    def rim() -> np.ndarray:
        cone = np.asarray(view.meshes["cone"].points)[1:]
        return cone[:, :2] / cone[:, 2:]                         # where the rays meet w = 1

    image = np.asarray(view.meshes["image"].points)[:, :2]
    still = rim()
    assert CONE_RIM_MOVING < len(still) <= CONE_RIM + 1
    quality.begin_interaction()
    moving = rim()
    assert len(moving) <= CONE_RIM_MOVING + 1
    for points in (still, moving):                               # every rim point on the image curve
        assert np.min(np.linalg.norm(points[:, None] - image[None], axis=2), axis=1).max() < 1e-9
    quality.end_interaction(at_once=True)
    qtbot.waitUntil(lambda: quality.full, timeout=5000)
    np.testing.assert_allclose(rim(), still)


def test_rational_view_follows_a_weight_edit_and_skips_space_curves(window, overlays) -> None:  # type: ignore[no-untyped-def]
    view = overlays.rational_view
    view.set_enabled(True)
    object_id = window.doc.selected_id
    obj = window.doc.object(object_id)
    weights = np.ones(obj.curve.control_points.shape[0])
    weights[3] = 4.0
    window.doc.set_object(object_id, CurveObject(obj.name, obj.curve.with_weights(weights), obj.display))
    polygon = np.asarray(view.meshes["polygon"].points)
    np.testing.assert_allclose(polygon[3], [4 * obj.curve.control_points[3, 0], 4 * obj.curve.control_points[3, 1], 4])
    t = np.linspace(0, 20 * np.pi, 1000)                       # a long curve: the cone's rim is thinned
    load(window, CurveObject("long", BSplineCurve(np.column_stack([t, np.sin(t)]), 3)))
    cone = np.asarray(view.meshes["cone"].points)
    from app.scene.overlays.rational_view import CONE_RIM
    assert cone.shape[0] <= CONE_RIM + 2
    np.testing.assert_allclose(cone[-1], np.asarray(view.meshes["image"].points)[-1])      # ends at the end
    load(window, CurveObject("space", BSplineCurve(wavy(6), 3)))
    assert not view.actors


# ------------------------------------------------------------------ blending matrix
def test_blending_matrix_of_the_construction_span(window, overlays, qtbot) -> None:  # type: ignore[no-untyped-def]
    from app.overlays.construction_panel import ConstructionPanel
    from core.analysis.blending import uniform_cubic_span

    panel = ConstructionPanel(overlays)
    qtbot.addWidget(panel)
    view = panel.blending
    overlays.construction.set_enabled(True)
    overlays.construction.set_fraction(0.05)                    # clamped end: not uniform
    qtbot.waitUntil(lambda: not view._pending)
    assert view.blend is None and "not uniform" in view.text()
    load(window, CurveObject("open", BSplineCurve(wavy(8), 3, mode="open")))
    overlays.construction.set_fraction(0.63)
    qtbot.waitUntil(lambda: not view._pending)
    curve = window.doc.object(window.doc.selected_id).curve
    t = overlays.construction.parameter(curve)
    expected = uniform_cubic_span(curve, t)
    assert view.blend is not None and expected is not None and 0 < view.blend.u < 1
    np.testing.assert_array_equal(view.blend.blending, expected.blending)
    np.testing.assert_allclose(view.blend.point, curve.evaluate([t])[0], atol=1e-12)
    assert "1&nbsp;" in view.text() and "C(t)" in view.text()
    object_id = window.doc.selected_id
    window.doc.set_object(object_id, with_point(window.doc.object(object_id), 4, [4.0, 5.0, 0.0]))
    qtbot.waitUntil(lambda: not view._pending)
    moved = window.doc.object(object_id).curve
    np.testing.assert_allclose(view.blend.point, moved.evaluate([t])[0], atol=1e-12)
