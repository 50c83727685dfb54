"""The view findings, checked on what the view shows (rendered pixels): the colour bar's
title (polish 9), the view behind File › Export (polish 22) and a large curve's line during a
drag (minor 15)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import pyvista as pv
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtGui import QImage
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QLineEdit

from core.design.io import load_design
from tests.app.conftest import EXAMPLES, save_grab
from tests.pixels import rendered, rendered_without


def colour_by(window, mode: str) -> None:  # type: ignore[no-untyped-def]
    """Choose ``mode`` in the Properties panel's Colour box, as a user does."""
    combo = window.surface_properties.color_mode
    assert combo.isVisible()
    combo.setCurrentIndex(combo.findData(mode))
    QApplication.processEvents()


def bar_pixels(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Where the colour bar (strip, labels, title) is drawn: the pixels that change when only the
    bar is hidden."""
    bars = list(window.plotter.scalar_bars.values())
    assert len(bars) == 1
    with_bar = rendered(window)
    bars[0].SetVisibility(False)
    try:
        without = rendered(window)
    finally:
        bars[0].SetVisibility(True)
    return np.abs(with_bar - without).max(axis=-1) > 30


def assert_bar_whole(window, name: str, title_lines: list[str]) -> None:  # type: ignore[no-untyped-def]
    from app.scene.colour_bar import text_width

    bar = next(iter(window.plotter.scalar_bars.values()))
    drawn = bar_pixels(window)
    rows, cols = np.nonzero(drawn)
    height, width = drawn.shape
    if cols.max() >= width - 3:
        save_grab(window, name)
    assert cols.max() < width - 3 and cols.min() > 2, f"texts at the edge: {cols.min()}..{cols.max()}"
    assert rows.min() > 2 and rows.max() < height - 3
    assert bar.GetTitle().split("\n") == title_lines
    dpi = window.plotter.render_window.GetDPI()
    widest = max(text_width(bar.GetTitleTextProperty(), line, dpi) for line in title_lines)
    assert cols.max() - cols.min() + 1 >= 0.95 * widest, "the whole title is drawn"


@pytest.mark.parametrize("size", [(1280, 860), (900, 700)])
def test_the_colour_bar_keeps_its_title_and_labels_inside_the_view_like_paraviews_legend(
        window, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    window.resize(*size)
    window.load_design(load_design(EXAMPLES / "surface-modes.json"))
    QApplication.processEvents()
    name = window.doc.object(window.doc.selected_id).name
    colour_by(window, "gaussian")
    assert_bar_whole(window, f"colour-bar-{size[0]}", ["Gaussian curvature K", name])


def test_a_long_surface_name_is_elided_in_the_colour_bar_title(window) -> None:  # type: ignore[no-untyped-def]
    design = load_design(EXAMPLES / "surface-modes.json")
    long_name = "a surface with a name far too long for the corner of the view it is shown in"
    first = dataclasses.replace(design.objects[0], name=long_name)
    window.load_design(dataclasses.replace(design, objects=(first,) + design.objects[1:]))
    window.resize(900, 700)
    QApplication.processEvents()
    colour_by(window, "mean")
    bar = next(iter(window.plotter.scalar_bars.values()))
    rendered(window)
    heading, shown = bar.GetTitle().split("\n")
    assert heading == "Mean curvature H"
    assert shown.endswith("...") and long_name.startswith(shown[:-3]) and len(shown) > 10
    assert_bar_whole(window, "colour-bar-long-name", [heading, shown])


def open_through_the_dialog(window, qtbot, path) -> None:  # type: ignore[no-untyped-def]
    """File › Open, the path typed into the dialog's name field, Enter."""
    from PyQt6.QtCore import QTimer

    def answer() -> None:
        dialog = visible_file_dialog()
        edit = dialog.findChild(QLineEdit)
        edit.setText(str(path))
        QTest.keyClick(edit, Qt.Key.Key_Return)

    QTimer.singleShot(300, answer)
    window.table.action("file.open").trigger()


def visible_file_dialog():  # type: ignore[no-untyped-def]
    from PyQt6.QtWidgets import QFileDialog

    return next((w for w in QApplication.topLevelWidgets() if isinstance(w, QFileDialog) and w.isVisible()), None)


def screen_image() -> np.ndarray:
    """The whole X screen as a person sees it, (rows, columns, rgb)."""
    image = QApplication.primaryScreen().grabWindow(0).toImage().convertToFormat(QImage.Format.Format_RGB888)
    data = np.frombuffer(image.constBits().asstring(image.sizeInBytes()), np.uint8)
    return data.reshape(image.height(), image.bytesPerLine())[:, :image.width() * 3].reshape(
        image.height(), image.width(), 3).astype(int)


def design_pixels(image: np.ndarray, rect) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Strongly coloured pixels (the tubes' blue and red; not the grey grid) inside ``rect``."""
    part = image[rect.top():rect.bottom() + 1, rect.left():rect.right() + 1]
    return (part.max(axis=-1) - part.min(axis=-1)) > 80


@pytest.mark.parametrize("example", ["tubes", "polynomial-wiggle"])
def test_the_export_dialog_opens_beside_the_view_so_an_opened_design_stays_in_sight(
        window, qtbot, tmp_path, example: str) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtCore import QRect, QTimer

    open_through_the_dialog(window, qtbot, EXAMPLES / f"{example}.json")
    names = [obj.name for obj in load_design(EXAMPLES / f"{example}.json").objects]
    qtbot.waitUntil(lambda: [window.doc.object(i).name for i in window.doc.ids()] == names)
    QTest.qWait(200)
    view = window.plotter
    view_rect = QRect(view.mapToGlobal(view.rect().topLeft()), view.size())
    before = design_pixels(screen_image(), view_rect).sum()
    assert before > 2000, "the opened design is drawn"
    seen: dict[str, object] = {}
    target = tmp_path / "out.svg"

    def look_and_answer() -> None:
        dialog = visible_file_dialog()
        seen["dialog"] = dialog
        if dialog is None:
            return
        QTest.qWait(200)
        covered = dialog.frameGeometry().intersected(view_rect)
        shown = design_pixels(screen_image(), view_rect)
        local = covered.translated(-view_rect.topLeft())
        shown[max(local.top(), 0):local.bottom() + 1, max(local.left(), 0):local.right() + 1] = False
        seen["share"] = shown.sum() / before
        edit = dialog.findChild(QLineEdit)
        edit.setText(str(target))
        QTest.keyClick(edit, Qt.Key.Key_Return)

    QTimer.singleShot(400, look_and_answer)
    window.table.action("file.export").trigger()
    assert seen["dialog"] is not None
    assert seen["share"] >= 0.6, f"only {seen['share']:.0%} of the design is in sight beside the dialog"
    qtbot.waitUntil(target.exists)                                   # and the dialog still exports
    assert target.read_text().lstrip().startswith("<")


def test_a_large_curve_s_line_runs_unbroken_through_its_knots_during_a_drag(window) -> None:  # type: ignore[no-untyped-def]
    """Minor 15: a curve of more samples than a drag frame draws shows a subset of them; the
    pieces between its knots share their end samples, so the line is one piece through every
    knot marker, as drawn in the middle of a mouse drag."""
    from scipy.ndimage import binary_dilation, label

    from app.scene.screen_detail import LINES_ABOVE
    from core.design.model import CurveDisplay, CurveObject, Design
    from core.geometry.curve import BSplineCurve
    from core.geometry.points import pad3
    from tests.app.conftest import screen_pos

    t = np.linspace(0, 20 * np.pi, 3000)
    points = np.column_stack([t, 3 * np.sin(t), 0 * t])
    window.load_design(Design((CurveObject("long", BSplineCurve(points, 3), CurveDisplay(samples_per_span=10)),)))
    window.set_view("top")
    middle = screen_pos(window, points[1500])
    ratio = window.plotter.devicePixelRatioF()
    height = window.plotter.renderer.GetSize()[1]
    window.viewport.zoom_at(middle.x() * ratio, height - middle.y() * ratio, 30)      # wheel notches at the point
    rendered(window)
    view = window.scene.views[window.doc.selected_id]
    assert view.sample_count > LINES_ABOVE
    start = screen_pos(window, points[1500])
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    try:
        for k in range(1, 6):
            QTest.mouseMove(window.plotter, start + QPoint(0, -12 * k))
        assert window.dragger.drag is not None and view._detail.moving
        assert len(view.sample_points) < view.sample_count, "the drag frame draws a subset"
        curve = window.doc.object(window.doc.selected_id).curve
        knots = view._sampler.params[::view._per_span]
        drawn_knots = np.isin(knots, view.sample_params)
        knot_px = display_pixels(window, pad3(curve.evaluate(knots)))
        height, width = rendered(window).shape[:2]
        in_view = (knot_px[:, 0] > 2) & (knot_px[:, 0] < width - 3) & (knot_px[:, 1] > 2) & (knot_px[:, 1] < height - 3)
        assert in_view.sum() >= 10 and drawn_knots[in_view].all(), "every knot in view is a vertex of the line"
        others = [a for key, a in view.actors.items() if key != "curve"] + [window.hover_actor]
        alone = rendered_without(window, others + list(window.view_control.ground.actors.values()))
        curve_pixels = np.abs(alone - np.array(pv.Color(view.obj.display.color).int_rgb)).max(axis=-1) < 60
        parts = label(binary_dilation(curve_pixels, iterations=1), structure=np.ones((3, 3)))[1]
        if parts != 1:
            save_grab(window, "large-curve-drag")
        assert parts == 1, f"the line is drawn in {parts} pieces"
        rows, cols = np.nonzero(curve_pixels)
        for x, y in knot_px[in_view]:
            assert np.hypot(cols - x, rows - y).min() <= 1.5, f"a knot at ({x:.0f}, {y:.0f}) off the line"
    finally:
        QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                           start + QPoint(0, -60))


def display_pixels(window, points: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(column, row) in the rendered image of world points (n, 3)."""
    from app.scene.projection import world_to_display

    xy = world_to_display(window.plotter.renderer, points)
    return np.column_stack([xy[:, 0], window.plotter.renderer.GetSize()[1] - 1 - xy[:, 1]])
