"""The panel findings, checked on what a person sees at the default 1280×860 window:
widths and visibility of labels and fields, grabs of the knot ruler and the basis plot, the
dialog a bad file opens. Each test goes through the user's path (menu actions, mouse, keys)."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QStyle, QStyleOptionSlider


def pump(qtbot, ms: int = 30) -> None:  # type: ignore[no-untyped-def]
    qtbot.wait(ms)


def handle_rect(slider):  # type: ignore[no-untyped-def]
    """Where the slider's handle is drawn now (the style's own geometry)."""
    option = QStyleOptionSlider()
    slider.initStyleOption(option)
    style = slider.style()
    return style.subControlRect(QStyle.ComplexControl.CC_Slider, option, QStyle.SubControl.SC_SliderHandle, slider)


def fits(label) -> bool:  # type: ignore[no-untyped-def]
    """A one-line label shows its whole text."""
    return label.width() >= label.fontMetrics().horizontalAdvance(label.text())


# ---------------------------------------------------------------- minor 8: Construction at t
def test_construction_slider_handle_stays_under_the_cursor_fixed_width_value_qt(window, qtbot) -> None:
    """Dragging the slider's handle: the handle stays under the mouse at every step, because the
    value label beside it keeps one width (the widest value it can show), whatever it says."""
    window.table.action("view.construction").trigger()
    panel = window.overlay_ui.panel
    qtbot.waitUntil(panel.slider.isVisible)
    pump(qtbot)
    slider, label = panel.slider, panel.value_label
    start = handle_rect(slider).center()
    geometry, widths, texts = slider.geometry(), set(), set()
    QTest.mousePress(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for x in (start.x() - 120, start.x() - 7, 1, start.x() + 3, start.x() + 90, slider.width() - 1):
        pos = QPoint(max(1, min(slider.width() - 1, x)), start.y())
        QTest.mouseMove(slider, pos)
        pump(qtbot, 10)
        assert slider.geometry() == geometry                     # the slider did not move or resize
        assert handle_rect(slider).adjusted(-2, 0, 2, 0).contains(pos), (pos, handle_rect(slider))
        assert label.isVisible() and fits(label), label.text()
        widths.add(label.width())
        texts.add(label.text())
    QTest.mouseRelease(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, pos)
    assert len(texts) >= 4 and len({len(t) for t in texts}) >= 2    # it showed values of different lengths
    assert widths == {label.width()}


def test_construction_fields_and_blending_text_fit_default_window_qt_scroll_area(window, qtbot) -> None:
    """At 1280×860 with the matrix of an open cubic shown: no comb field is squashed below its
    size hint and the blending text has its full wrapped height (a scroll area takes the rest)."""
    assert (window.width(), window.height()) == (1280, 860)
    window.curve_properties.mode.setCurrentText("open")          # uniform spans: the matrix is shown
    window.table.action("view.construction").trigger()
    panel = window.overlay_ui.panel
    qtbot.waitUntil(panel.blending.isVisible)
    pump(qtbot, 60)
    assert panel.blending.blend is not None
    for field in (panel.scale, panel.density, panel.play_button):
        assert field.isVisible()
        assert field.width() >= field.sizeHint().width() and field.height() >= field.minimumSizeHint().height()
    text = panel.blending
    assert text.height() >= text.heightForWidth(text.width())        # every wrapped line has its room
    assert text.width() <= panel.scroller.viewport().width()           # no line runs off to the right
    panel.scroller.ensureWidgetVisible(text, 0, 0)                     # and the user can scroll to it
    pump(qtbot)
    shown = text.visibleRegion().boundingRect()
    assert shown.height() >= min(text.height(), panel.scroller.viewport().height()) - 1


# ---------------------------------------------------------------- minor 16: knot ruler and table
def blue_runs(image, x: int) -> list[tuple[int, int]]:  # type: ignore[no-untyped-def]
    """(top, bottom) of the runs of knot-dot blue (#1f4e79) down the pixel column ``x``."""
    runs, top = [], None
    for y in range(image.height()):
        c = image.pixelColor(x, y)
        blue = abs(c.red() - 0x1f) < 40 and abs(c.green() - 0x4e) < 40 and abs(c.blue() - 0x79) < 40
        if blue and top is None:
            top = y
        if not blue and top is not None:
            runs.append((top, y - 1))
            top = None
    if top is not None:
        runs.append((top, image.height() - 1))
    return runs


def dark_pixels(image, left: int, top: int, width: int, height: int) -> int:  # type: ignore[no-untyped-def]
    return sum(image.pixelColor(x, y).lightness() < 140
               for x in range(max(left, 0), min(left + width, image.width()))
               for y in range(max(top, 0), min(top + height, image.height())))


def set_degree(window, qtbot, degree: int) -> None:  # type: ignore[no-untyped-def]
    field = window.curve_properties.degree
    field.setFocus()
    field.selectAll()
    QTest.keyClicks(field, str(degree))
    QTest.keyClick(field, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: window.doc.selected_object().curve.degree == degree)


def test_knot_ruler_draws_whole_stacks_and_writes_multiplicity_beside_tall_ones_rhino_style(window, qtbot) -> None:
    """A clamped degree-6 curve has 7 knots at each end: the ruler draws a stack that fits
    (every dot whole, none cut at the top) and "×7" beside it; a cubic's 4-stack has no label."""
    ruler = window.curve_properties.ruler
    pump(qtbot)
    image = ruler.grab().toImage()
    x0 = int(round(ruler.x_of(0.0)))
    cubic = blue_runs(image, x0)
    assert len(cubic) == 4 and dark_pixels(image, x0 + 6, 0, 26, ruler.height() - 18) == 0
    set_degree(window, qtbot, 6)
    assert list(window.doc.selected_object().curve.knots[:7]) == [0.0] * 7
    pump(qtbot)
    image = ruler.grab().toImage()
    for x in (int(round(ruler.x_of(0.0))), int(round(ruler.x_of(1.0)))):
        runs = blue_runs(image, x)
        assert 3 <= len(runs) <= 5, runs                                 # a stack that fits, not 7 dots
        assert runs[0][0] >= 1                                           # the top dot is not cut off
        assert all(bottom - top >= 6 for top, bottom in runs), runs      # every dot drawn whole
    x0, x1 = int(round(ruler.x_of(0.0))), int(round(ruler.x_of(1.0)))
    assert dark_pixels(image, x0 + 6, 0, 26, ruler.height() - 18) > 15     # "×7" beside the left stack
    assert dark_pixels(image, x1 - 32, 0, 26, ruler.height() - 18) > 15    # and inwards of the right one


def test_knot_table_shows_every_row_of_six_distinct_knots(window, qtbot) -> None:
    """The knot table (one row per distinct knot) has room for six rows: the cubic's five, and
    six after a double-click on the ruler inserts a knot, are all in view without scrolling."""
    table, ruler = window.curve_properties.knot_table, window.curve_properties.ruler

    def all_rows_shown(rows: int) -> bool:
        last = table.visualRect(table.model().index(rows - 1, 0))
        return table.rowCount() == rows and last.top() >= 0 and last.bottom() < table.viewport().height()

    pump(qtbot)
    assert all_rows_shown(5)
    QTest.mouseDClick(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                      QPoint(int(round(ruler.x_of(0.6))), ruler.height() // 2))
    qtbot.waitUntil(lambda: table.rowCount() == 6)
    pump(qtbot)
    assert all_rows_shown(6) and not table.verticalScrollBar().isVisible()


# ---------------------------------------------------------------- polish 4: the weight field
def test_weight_field_shows_ten_significant_digits_whole(window, qtbot) -> None:
    """Typed into the Weight field (a point selected), 0.7071067812 and 0.001234567891 show whole:
    the line edit inside the spin box is wider than the text it holds."""
    window.doc.select(window.doc.ids()[0], 2)
    spin = window.curve_properties.weight.spin
    qtbot.waitUntil(spin.isEnabled)
    for text in ("0.7071067812", "0.001234567891"):
        spin.setFocus()
        spin.selectAll()
        QTest.keyClicks(spin, text)
        QTest.keyClick(spin, Qt.Key.Key_Return)
        qtbot.waitUntil(lambda t=text: window.doc.selected_object().curve.weights[2] == float(t))
        pump(qtbot)
        edit = spin.lineEdit()
        assert edit.text() == text and spin.isVisible()
        shown = edit.contentsRect().width() - 4              # QLineEdit's horizontal text margin
        assert edit.fontMetrics().horizontalAdvance(text) <= shown, (text, shown)


# ---------------------------------------------------------------- polish 8: refusals, dock width
def test_refusal_shows_in_reserved_room_tables_stay_put(window, qtbot) -> None:
    """A refused degree (typed: 9 on seven points) shows its reason in red without moving the
    control point table; typing an accepted degree hides it, and the table stays put again."""
    panel = window.curve_properties
    pump(qtbot)
    where = panel.table.mapTo(window, QPoint(0, 0))
    set_degree_text = "9"
    field = panel.degree
    field.setFocus()
    field.selectAll()
    QTest.keyClicks(field, set_degree_text)
    QTest.keyClick(field, Qt.Key.Key_Return)
    qtbot.waitUntil(panel.error.isVisible)
    pump(qtbot)
    error = panel.error
    assert "needs at least 10 control points" in error.text()
    assert error.height() >= error.heightForWidth(error.width())          # the whole reason in view
    assert panel.table.mapTo(window, QPoint(0, 0)) == where
    set_degree(window, qtbot, 2)
    pump(qtbot)
    assert not error.isVisible() and panel.table.mapTo(window, QPoint(0, 0)) == where


def test_properties_dock_keeps_one_width_between_curve_and_surface(window, qtbot) -> None:
    """Clicking a curve, then a surface (a 6×6 net: wider row labels), then the curve again in
    the Objects list leaves the Properties dock at one width."""
    from app.model.commands import AddObject
    from core.design.model import SurfaceObject
    from core.geometry.surface import BSplineSurface

    grid = np.stack(np.meshgrid(np.arange(6.0), np.arange(6.0), indexing="ij"), axis=-1)
    net = np.concatenate([grid, np.sin(grid[..., :1])], axis=-1)
    surface = SurfaceObject(name="net 6x6", surface=BSplineSurface(net, 3))
    window.undo.push(AddObject(window.doc, surface, "Add surface"))
    listing = window.objects_panel.list
    pump(qtbot)
    widths = set()
    for row in (0, 1, 0, 1):
        rect = listing.visualItemRect(listing.item(row))
        QTest.mouseClick(listing.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, rect.center())
        qtbot.waitUntil(lambda r=row: window.doc.selected_id == window.doc.ids()[r])
        pump(qtbot, 60)
        shown = window.properties.current()
        assert shown.isVisible() and (shown is window.surface_properties) == (row == 1)
        widths.add((window.properties_dock.width(), window.properties.viewport().width()))
    assert len(widths) == 1, widths


# ---------------------------------------------------------------- polish 14: basis of a multi-selection
def test_basis_plot_highlights_every_selected_point_current_strongest_blender_style(window, qtbot) -> None:
    """Ctrl+clicking rows 1 then 4 of the point table: the plot draws N_1 bold too (dark pixels
    over its support [0, 0.25], where N_4 is zero) beside the current point's, and the caption
    says one more is selected."""
    from PyQt6.QtCore import QPointF

    table, plot = window.curve_properties.table, window.basis_plot

    def click_row(row: int, modifier) -> None:  # type: ignore[no-untyped-def]
        rect = table.visualRect(table.model().index(row, 0))
        QTest.mouseClick(table.viewport(), Qt.MouseButton.LeftButton, modifier, rect.center())

    def dark_over(low: float, high: float) -> int:
        view = plot.plot.getPlotItem().getViewBox()
        left = plot.plot.mapFromScene(view.mapViewToScene(QPointF(low, 1.0)))
        right = plot.plot.mapFromScene(view.mapViewToScene(QPointF(high, 0.0)))
        image = plot.plot.grab().toImage()
        return dark_pixels(image, left.x(), left.y(), right.x() - left.x(), right.y() - left.y())

    click_row(4, Qt.KeyboardModifier.NoModifier)
    qtbot.waitUntil(lambda: list(window.doc.selected_points) == [4])
    pump(qtbot, 60)
    alone = dark_over(0.02, 0.23)
    click_row(1, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitUntil(lambda: sorted(window.doc.selected_points) == [1, 4])
    click_row(4, Qt.KeyboardModifier.ControlModifier)     # off and on again: 4 is the current point
    qtbot.waitUntil(lambda: list(window.doc.selected_points) == [1])
    click_row(4, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitUntil(lambda: sorted(window.doc.selected_points) == [1, 4])
    current = window.doc.selected_point
    assert current == 4
    pump(qtbot, 60)
    both = dark_over(0.02, 0.23)
    assert both > alone + 100, (alone, both)
    assert plot.caption.isVisible() and f"point {current} highlighted" in plot.caption.text()
    assert "1 more selected" in plot.caption.text()


# ---------------------------------------------------------------- polish 3: errors name the object
def test_open_bad_file_names_the_object_in_the_visible_error(window, qtbot, tmp_path, monkeypatch) -> None:
    """File › Open of a file whose second curve 'wave' has a negative weight: the dialog and the
    notice name the object in words ("Object 2 'wave', weight of control point 6"), not only its JSON path."""
    import json

    from PyQt6.QtWidgets import QApplication, QMessageBox

    from tests.app.conftest import EXAMPLES, notice

    raw = json.loads((EXAMPLES / "seven-point-cubic.json").read_text())
    wave = dict(raw["objects"][0], name="wave", weights=[1, 1, 1, 1, 1, -1, 1])
    raw["objects"].append(wave)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(raw))
    monkeypatch.setattr("app.files.controller.QFileDialog.getOpenFileName", lambda *a, **k: (str(path), ""))
    window.table.action("file.open").trigger()
    boxes: list = []
    qtbot.waitUntil(lambda: bool(boxes.extend(w for w in QApplication.topLevelWidgets()
                                              if isinstance(w, QMessageBox) and w.isVisible()) or boxes))
    box = boxes[0]
    assert "Object 2 'wave', weight of control point 6" in box.text(), box.text()
    assert "Object 2 'wave', weight of control point 6" in notice(window)
    box.close()
