"""The scene findings, checked on what the view shows (rendered pixels): the direction
marker (polish 16), framing of the examples (polish 26), the surface's lines in 2-D mode
(polish 27), knot labels (polish 11) and the rational view's legend (polish 13)."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv

from core.design.io import load_design
from core.geometry.points import pad3
from tests.app.conftest import EXAMPLES, save_grab, screen_pos
from tests.pixels import band_steps, rendered, rendered_alone, rendered_without


def coloured(image: np.ndarray, color: str, tolerance: int = 40) -> np.ndarray:
    rgb = np.array(pv.Color(color).int_rgb)
    return np.abs(image - rgb).max(axis=-1) <= tolerance


def centroid(mask: np.ndarray) -> np.ndarray:
    rows, cols = np.nonzero(mask)
    return np.array([cols.mean(), rows.mean()])


def test_reverse_moves_the_direction_cone_to_the_other_end_like_rhinos_dir(window) -> None:  # type: ignore[no-untyped-def]
    obj = window.doc.object(window.doc.selected_id)
    color = obj.display.color
    start, end = (screen_pos(window, obj.curve.evaluate([t])[0]) for t in obj.curve.domain)
    actor = window.scene.views[window.doc.selected_id].actors["direction"]
    before = coloured(rendered(window), color)
    window.table.action("curve.reverse").trigger()
    after = coloured(rendered(window), color)
    gone, came = before & ~after, after & ~before
    assert gone.sum() > 30 and came.sum() > 30, "the cone is drawn, and moves"
    at_start, at_end = centroid(gone), centroid(came)
    assert np.hypot(at_start[0] - start.x(), at_start[1] - start.y()) < 60
    assert np.hypot(at_end[0] - end.x(), at_end[1] - end.y()) < 60
    assert at_start[0] > start.x() and at_end[0] < end.x(), "each cone points into the curve it starts"
    assert window.scene.views[window.doc.selected_id].actors["direction"] is actor   # updated in place


def shown_without(window, actors) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """The view rendered as it is, and with ``actors`` hidden."""
    return rendered(window), rendered_without(window, actors)


def display_pixels(window, points: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(column, row) in the rendered image of world points."""
    from app.scene.projection import world_to_display
    from core.geometry.points import pad3

    xy = world_to_display(window.plotter.renderer, pad3(np.atleast_2d(points)))
    return np.column_stack([xy[:, 0], window.plotter.renderer.GetSize()[1] - 1 - xy[:, 1]])


@pytest.mark.parametrize("view", ["top", "iso"])
def test_knot_labels_sit_beside_the_curve_inside_the_view_like_rhinos_annotations(window, view: str) -> None:  # type: ignore[no-untyped-def]
    from scipy.ndimage import binary_dilation, label

    window.set_view(view)
    window.table.action("view.knot_labels").trigger()
    overlay = window.overlay_ui.overlays.knot_labels
    assert overlay.actors and len(overlay.labels) == 5
    with_labels, without = shown_without(window, overlay.actors.values())
    text = np.abs(with_labels - without).max(axis=-1) > 60           # the dark blue letters
    height, width = text.shape
    rows, cols = np.nonzero(text)
    if cols.min() < 2 or cols.max() > width - 3:
        save_grab(window, f"knot-labels-{view}")
    assert cols.min() >= 2 and rows.min() >= 2 and cols.max() <= width - 3 and rows.max() <= height - 3, \
        "a label is cut by the view's edge"
    assert label(binary_dilation(text, iterations=3))[1] == len(overlay.labels), "every label drawn, apart"
    obj = window.doc.object(window.doc.selected_id)
    yy, xx = np.mgrid[0:height, 0:width]
    for what, points in (("control point", obj.curve.control_points), ("knot", obj.curve.evaluate(overlay.params))):
        for x, y in display_pixels(window, points):
            near = (xx - x) ** 2 + (yy - y) ** 2 <= 7 ** 2
            assert not (text & near).any(), f"a label covers a {what} at ({x:.0f}, {y:.0f})"
    # each label is next to its knot: its letters' nearest pixel within 40 px
    for x, y in display_pixels(window, obj.curve.evaluate(overlay.params)):
        assert np.hypot(cols - x, rows - y).min() < 40


def drawn_points(actor, mesh) -> np.ndarray:  # type: ignore[no-untyped-def]
    """A mesh's points where VTK draws them: through the actor's matrix (its user matrix)."""
    matrix = np.array([[actor.GetMatrix().GetElement(i, j) for j in range(4)] for i in range(4)])
    points = np.asarray(mesh.points)
    return points @ matrix[:3, :3].T + matrix[:3, 3]


@pytest.mark.parametrize("view", ["top", "front", "iso"])
def test_the_rational_view_stands_its_cone_off_the_curve_s_plane_with_a_legend_like_the_nurbs_book_fig_4_1(
        window, view: str) -> None:  # type: ignore[no-untyped-def]
    from scipy.interpolate import BSpline

    from core.design.io import load_design

    window.load_design(load_design(EXAMPLES / "weight-five.json"))
    weighted = next(i for i in window.doc.ids() if np.any(window.doc.object(i).curve.weights != 1))
    window.doc.select(weighted)
    window.set_view(view)
    window.table.action("view.rational_view").trigger()
    overlay = window.overlay_ui.overlays.rational_view
    curve = window.doc.object(weighted).curve
    rendered(window)
    # what is drawn: the cone's apex off the curve's plane, the image at w = 1 on the curve itself,
    # each point of C^w on the ray from the apex through C(t), w(t) of the way (scipy's B-spline of the weights)
    apex = drawn_points(overlay.actors["cone"], overlay.meshes["cone"])[0]
    size = np.ptp(curve.control_points[:, :2], axis=0).max()
    assert abs(apex[2]) >= 0.25 * size, "the apex is off the curve's plane"
    image = drawn_points(overlay.actors["image"], overlay.meshes["image"])
    np.testing.assert_allclose(image, pad3(curve.evaluate(overlay.params)), atol=1e-9)
    w = BSpline(curve.knots, curve.wrapped_weights, curve.degree)(overlay.params)
    lifted = drawn_points(overlay.actors["lifted"], overlay.meshes["lifted"])
    np.testing.assert_allclose(lifted, apex + w[:, None] * (image - apex), atol=1e-9)
    # seen in this view the apex stands apart from the curve, and the rays meet there
    apex_px = display_pixels(window, apex)[0]
    curve_px = display_pixels(window, image)
    height, width = rendered(window).shape[:2]
    assert np.hypot(*(curve_px - apex_px).T).min() > 0.1 * height, "the cone does not collapse onto the curve"
    parts = [overlay.actors[name] for name in ("cone", "rays", "lifted", "polygon", "image")]
    with_cone, without = shown_without(window, parts)
    changed = np.abs(with_cone - without).max(axis=-1) > 8
    yy, xx = np.mgrid[0:height, 0:width]
    assert (changed & ((xx - apex_px[0]) ** 2 + (yy - apex_px[1]) ** 2 <= 6 ** 2)).any(), "the rays reach the apex"
    # the legend: each line drawn whole inside the view, and saying what the lines mean
    texts = overlay.legend.texts
    assert any("w = 1" in t for t in texts) and any("apex" in t for t in texts) and any("C^w" in t for t in texts)
    with_legend, without = shown_without(window, [overlay.actors["legend"]])
    legend = np.abs(with_legend - without).max(axis=-1) > 60
    rows, cols = np.nonzero(legend)
    assert rows.size > 500 and cols.min() >= 2 and rows.min() >= 2 and cols.max() <= width - 3
    lines = np.unique(rows // 17).size                               # 17-pixel lines, top down
    assert lines >= len(texts) - 1


def drawing_share(window, name: str) -> float:  # type: ignore[no-untyped-def]
    """How much of the view's limiting axis the drawing spans; asserts nothing of it is cut."""
    from scipy.ndimage import binary_opening

    image = rendered(window)
    chroma = image.max(axis=-1) - image.min(axis=-1)
    # the objects' shaded colours and the black control points, without the thin axis and net
    # lines (opened away) and the grey grid
    drawn = binary_opening((chroma > 60) | (image.max(axis=-1) < 70), structure=np.ones((5, 5), bool))
    rows, cols = np.nonzero(drawn)
    height, width = drawn.shape
    if cols.min() == 0 or rows.min() == 0 or cols.max() == width - 1 or rows.max() == height - 1:
        save_grab(window, name)
    assert cols.min() > 0 and rows.min() > 0 and cols.max() < width - 1 and rows.max() < height - 1, "nothing cut"
    return max((cols.max() - cols.min() + 1) / width, (rows.max() - rows.min() + 1) / height)


@pytest.mark.parametrize("example", ["tubes", "surface-modes"])
def test_examples_open_and_fit_framed_to_what_is_drawn_like_blenders_view_all(window, example: str) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtWidgets import QApplication

    window.files.open_path(EXAMPLES / f"{example}.json")          # what File › Open does with the chosen file
    QApplication.processEvents()
    opened = drawing_share(window, f"framed-{example}-open")
    assert opened >= 0.85, f"the drawing fills {opened:.0%} of the view as it opens"
    window.table.action("view.iso").trigger()
    window.plotter.camera.Zoom(0.5)                                   # half size, then View › Fit All (F)
    window.table.action("view.fit").trigger()
    QApplication.processEvents()
    fitted = drawing_share(window, f"framed-{example}-fit")
    assert fitted >= 0.85, f"the drawing fills {fitted:.0%} of the view after Fit"


def margins(window) -> tuple[float, float, float, float]:  # type: ignore[no-untyped-def]
    """The drawing's left, right, top and bottom margins as shares of the view's width / height."""
    from scipy.ndimage import binary_opening

    image = rendered(window)
    chroma = image.max(axis=-1) - image.min(axis=-1)
    drawn = binary_opening((chroma > 60) | (image.max(axis=-1) < 70), structure=np.ones((5, 5), bool))
    rows, cols = np.nonzero(drawn)
    height, width = drawn.shape
    return (cols.min() / width, (width - 1 - cols.max()) / width,
            rows.min() / height, (height - 1 - rows.max()) / height)


def test_a_view_resized_after_a_file_opens_keeps_the_drawing_whole_and_centred(window) -> None:  # type: ignore[no-untyped-def]
    """Docks that grow after a file opens (a surface's panel, wider fonts or another DPI on
    another machine) leave a narrower view: until the camera is moved, the fit follows the view's
    shape, so nothing is cut and the margins stay even, whatever the docks' widths."""
    from PyQt6.QtCore import Qt
    from PyQt6.QtWidgets import QApplication

    window.files.open_path(EXAMPLES / "surface-modes.json")
    QApplication.processEvents()
    before = window.plotter.renderer.GetSize()
    dock = window.properties_dock
    window.resizeDocks([dock], [dock.width() + 220], Qt.Orientation.Horizontal)
    QApplication.processEvents()
    assert window.plotter.renderer.GetSize()[0] < before[0] - 100, "the view got narrower"
    share = drawing_share(window, "framed-after-resize")
    assert share >= 0.85, f"the drawing fills {share:.0%} of the narrower view"
    left, right, top, bottom = margins(window)
    limiting = min(left + right, top + bottom)
    assert abs(left - right) <= 0.03 + 0.5 * limiting and abs(top - bottom) <= 0.03 + 0.5 * limiting
    window.plotter.camera.Azimuth(20)                 # the user's own camera is kept on a resize
    moved = window.plotter.camera.GetPosition()
    window.resizeDocks([dock], [dock.width() - 120], Qt.Orientation.Horizontal)
    QApplication.processEvents()
    window.plotter.render()
    assert window.plotter.camera.GetPosition() == moved


def surfaces_for_the_top_view():  # type: ignore[no-untyped-def]
    """Seen from above: a dish (its net under the surface), a bump (its net over it) and a
    surface of degree 1 across (its net in the surface), each with isolines at its knots."""
    from core.design.model import Design, SurfaceDisplay, SurfaceObject
    from core.geometry.surface import BSplineSurface

    u, v = np.meshgrid(np.linspace(0, 6, 7), np.linspace(0, 4, 5), indexing="ij")
    bump = 2.0 * np.sin(np.pi * u / 6) * np.sin(np.pi * v / 4)
    display = SurfaceDisplay(show_isolines=True, color="#8fb0d0")
    shapes = {"dish": (np.stack([u, v, -bump], axis=-1), (3, 3)),
              "bump": (np.stack([u + 7, v, bump], axis=-1), (3, 3)),
              "folded": (np.stack([u, v + 5, 0.8 * np.cos(np.pi * v)], axis=-1), (3, 1))}
    return Design(tuple(SurfaceObject(name, BSplineSurface(net, degrees), display)
                        for name, (net, degrees) in shapes.items()))


def shown_along(window, actor, polylines: list[np.ndarray], apart=()) -> float:  # type: ignore[no-untyped-def]
    """Share of the points along ``polylines`` (world, (m, 3) each; their inner 60 %) where the
    rendered view shows ``actor``: the pixel, or one beside it, changes when it is hidden (the
    actors ``apart`` hidden throughout: points and lines in the same place would stand in for it)."""
    for other in apart:
        other.SetVisibility(False)
    try:
        with_it, without = shown_without(window, [actor])
    finally:
        for other in apart:
            other.SetVisibility(True)
    changed = np.abs(with_it - without).max(axis=-1) > 12
    height, width = changed.shape
    hits = []
    for line in polylines:
        ends = display_pixels(window, line)
        lengths = np.r_[0, np.cumsum(np.hypot(*np.diff(ends, axis=0).T))]
        for s in np.linspace(0.2, 0.8, 40) * lengths[-1]:
            x, y = (np.interp(s, lengths, ends[:, k]) for k in (0, 1))
            c, r = int(round(x)), int(round(y))
            if 1 <= c < width - 1 and 1 <= r < height - 1:
                hits.append(changed[r - 1:r + 2, c - 1:c + 2].any())
    return float(np.mean(hits))


def test_in_2d_mode_nets_are_drawn_over_their_surfaces_and_isolines_whole_like_rhinos_top_view(window) -> None:  # type: ignore[no-untyped-def]
    from core.geometry.sampling import breakpoint_parameters

    window.load_design(surfaces_for_the_top_view())
    window.table.action("view.two_d").trigger()
    rendered(window)
    for object_id in window.doc.ids():
        view, surface = window.scene.views[object_id], window.doc.object(object_id).surface
        net = surface.control_net
        segments = [np.array([net[i, j], net[i + 1, j]]) for i in range(net.shape[0] - 1) for j in range(net.shape[1])]
        segments += [np.array([net[i, j], net[i, j + 1]]) for i in range(net.shape[0]) for j in range(net.shape[1] - 1)]
        net_shown = shown_along(window, view.actors["net"], segments, apart=[view.actors["isolines"]])
        du, dv = surface.directions
        u, v = (np.linspace(*surface.domain[k], 60) for k in (0, 1))
        isolines = [surface.evaluate(u, [t])[:, 0] for t in breakpoint_parameters(dv)[1:-1]]
        isolines += [surface.evaluate([t], v)[0] for t in breakpoint_parameters(du)[1:-1]]
        apart = [view.actors[k] for k in ("net", "points")]
        isolines_shown = shown_along(window, view.actors["isolines"], isolines, apart=apart)
        name = window.doc.object(object_id).name
        if min(net_shown, isolines_shown) < 0.97:
            save_grab(window, f"top-view-lines-{name}")
        assert net_shown >= 0.97, f"{name}: the net is drawn along {net_shown:.0%} of its length"
        assert isolines_shown >= 0.97, f"{name}: the isolines along {isolines_shown:.0%}"
    window.table.action("view.two_d").trigger()                 # back in 3-D: every actor at its own depth
    rendered(window)
    dish = window.scene.views[window.doc.ids()[0]]
    assert vtk_reference_pair(dish.actors["net"].GetMapper().GetRelativeCoincidentTopologyLineOffsetParameters) \
        == (0.0, 0.0)
    assert vtk_reference_pair(dish.actors["surface"].GetMapper().GetRelativeCoincidentTopologyPolygonOffsetParameters) \
        == (0.0, 0.0)


def vtk_reference_pair(getter) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    import vtk

    a, b = vtk.reference(0.0), vtk.reference(0.0)
    getter(a, b)
    return float(a), float(b)


def test_knot_labels_keep_their_offsets_through_a_drag_and_are_placed_again_after_it(window, qtbot,
                                                                                     monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """While the user drags, each label follows its breakpoint at the offset it was
    placed at (placing them again was 10 ms a frame); the still frame after the drag places them
    afresh for the curve's new shape."""
    from app.scene.overlays import knot_labels as module

    window.set_view("top")
    window.table.action("view.knot_labels").trigger()
    overlay, quality = window.overlay_ui.overlays.knot_labels, window.dragger.quality
    window.plotter.render()
    placings = []
    real = module.place_labels
    monkeypatch.setattr(module, "place_labels", lambda *a, **k: placings.append(1) or real(*a, **k))

    def offsets() -> np.ndarray:
        return display_pixels(window, np.asarray(overlay.placed.points)) - display_pixels(
            window, np.asarray(overlay.mesh.points))

    before = offsets()
    quality.begin_interaction()
    object_id = window.doc.selected_id
    obj = window.doc.object(object_id)
    for step in range(1, 4):                                  # a drag of point 3, frame by frame
        moved = obj.curve.control_points[3] + [0.0, 0.4 * step, 0.0]
        window.doc.set_object(object_id, obj.with_points([3], np.asarray(moved)[None]))
        window.plotter.render()
        np.testing.assert_allclose(offsets(), before, atol=0.05)
    anchors = display_pixels(window, window.doc.object(object_id).curve.evaluate(overlay.params))
    np.testing.assert_allclose(display_pixels(window, np.asarray(overlay.mesh.points)), anchors, atol=0.05)
    assert placings == []
    quality.end_interaction(at_once=True)
    qtbot.waitUntil(lambda: quality.full, timeout=5000)
    window.plotter.render()
    assert placings                                           # placed again for the new shape


def test_the_curve_is_a_smooth_band_without_beads_at_its_samples(window) -> None:  # type: ignore[no-untyped-def]
    """The curve's mesh had a vertex cell at each of its 129 samples (``pv.PolyData(points)`` makes
    them), drawn as 5-pixel squares: a bead every few pixels (its top edge jumped by 2 px or more
    in 18-44 % of the level columns). A polyline is its line cell only now (meshes.polyline): the
    band's edge is smooth, its thickness even, and it is as wide as the line width."""
    view = window.scene.views[window.doc.selected_id]
    mask = coloured(rendered_alone(window, [view.actors["curve"]]), view.obj.display.color, tolerance=70)
    left, right = (screen_pos(window, view.obj.curve.evaluate([t])[0]).x() for t in (0.1, 0.9))
    steps, thickness = band_steps(mask, left, right)
    assert steps < 0.1, f"the band's edge steps in {steps:.0%} of the columns"
    assert np.median(thickness) >= 3 and np.percentile(thickness, 95) - np.percentile(thickness, 5) <= 3


def test_the_rational_views_curved_lines_have_no_beads_either(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """The rational view's image of the curve (C(t) in its plane, 2 px) had the same squares: on
    the weight-five example they poked out as red dots all along the grey curve, the line 5 px
    thick where it ran level. Now it is as thick as it is wide."""
    from app.scene.overlays.rational_view import IMAGE_COLOR

    window.load_design(load_design(EXAMPLES / "weight-five.json"))
    window.set_view("top")
    window.overlay_ui.show("rational_view")
    overlay = window.overlay_ui.overlays.rational_view
    qtbot.waitUntil(lambda: "image" in overlay.actors, timeout=5000)
    curve = window.doc.object(window.doc.selected_id).curve
    mask = coloured(rendered_alone(window, [overlay.actors["image"]]), IMAGE_COLOR, tolerance=70)
    left, right = (screen_pos(window, curve.evaluate([t])[0]).x() for t in (0.1, 0.9))
    _, thickness = band_steps(mask, left, right)
    assert 2 <= np.median(thickness) <= 3, f"the line is {np.median(thickness)} px thick where it runs level"
