"""Through the paths a person takes: the QActions of the menus, keys into focused fields, the
mouse on the view — with the document and the scene checked to agree after each gesture.

(File › New failed for every user while the tests called ``files.new()`` directly.)
"""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, QPointF, Qt
from PyQt6.QtGui import QWheelEvent
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from core.design.io import load_design
from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve
from tests.app.conftest import EXAMPLES, assert_agree, close_modals, drag, menu_actions, screen_pos


def _action(window, menu: str, text: str):  # type: ignore[no-untyped-def]
    """The action a user finds under ``menu`` ("&Surface/In v") by its text."""
    return next(a for a in menu_actions(window, menu.replace("&", "")) if a.text() == text)


def _type_into(widget, text: str) -> None:  # type: ignore[no-untyped-def]
    """Click into a field, select what is there and type ``text`` then Enter, as a user does."""
    QTest.mouseClick(widget.lineEdit() if hasattr(widget, "lineEdit") else widget, Qt.MouseButton.LeftButton)
    widget.setFocus()
    QTest.keyClick(widget, Qt.Key.Key_A, Qt.KeyboardModifier.ControlModifier)
    QTest.keyClicks(widget, text)
    QTest.keyClick(widget, Qt.Key.Key_Return)


def test_file_new_from_the_menu_and_its_shortcut(window) -> None:  # type: ignore[no-untyped-def]
    window.add_curve()
    _action(window, "&File", "&New").trigger()
    assert len(window.doc.ids()) == 1 and window.undo.count() == 0
    assert_agree(window)
    assert window.windowTitle().startswith("untitled")
    window.add_curve()
    window.activateWindow()
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_N, Qt.KeyboardModifier.ControlModifier)
    assert len(window.doc.ids()) == 1 and window.undo.count() == 0
    assert_agree(window)
    start = screen_pos(window, window.doc.object(window.doc.ids()[0]).points3d()[2])
    drag(window, start, start + QPoint(0, -40))               # the new design is editable
    assert window.undo.count() == 1
    assert_agree(window)


@pytest.mark.parametrize("design", ["seven-point-cubic.json", "surface-modes.json"])
def test_every_menu_action_keeps_document_and_scene_in_agreement(window, qtbot, design: str) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / design))
    timer = close_modals(qtbot)
    try:
        for title in ("File", "Edit", "Add", "View", "Help"):
            for action in menu_actions(window, title):
                if action.text() in ("&Quit",) or not action.isEnabled():
                    continue
                window.doc.select(window.doc.ids()[0] if window.doc.ids() else None, None)
                action.trigger()
                qtbot.wait(5)
                assert_agree(window)
        while window.undo.canUndo():                        # and everything undoes cleanly
            window.undo.undo()
            assert_agree(window)
    finally:
        timer.stop()


def test_typing_a_degree_applies_once_on_enter(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    object_id = window.doc.selected_id
    _type_into(panel.degree, "10")                 # 7 points: degree 10 is refused, nothing else applied
    assert window.doc.object(object_id).curve.degree == 3 and window.undo.count() == 0
    assert panel.degree.value() == 10 and "Degree 10 needs at least 11" in panel.error.text()
    eleven = Design((CurveObject("eleven", BSplineCurve(np.column_stack([np.arange(11.0), np.sin(np.arange(11))]),
                                                        3)),))
    window.load_design(eleven)
    _type_into(panel.degree, "10")
    assert window.doc.object(window.doc.selected_id).curve.degree == 10
    assert window.undo.count() == 1 and window.undo.undoText() == "Degree 10"
    assert not panel.error.isVisibleTo(panel)
    assert_agree(window)


def test_ctrl_z_in_a_focused_field_is_the_documents_undo(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    object_id = window.doc.selected_id
    _type_into(panel.degree, "4")
    assert window.doc.object(object_id).curve.degree == 4 and window.undo.count() == 1
    assert panel.degree.hasFocus()
    QTest.keyClick(panel.degree, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert window.doc.object(object_id).curve.degree == 3
    assert window.undo.count() == 1 and window.undo.canRedo()          # history kept, redo possible
    QTest.keyClick(panel.degree, Qt.Key.Key_Y, Qt.KeyboardModifier.ControlModifier)
    assert window.doc.object(object_id).curve.degree == 4
    assert panel.degree.value() == 4


def test_enter_in_the_weight_field_keeps_an_exact_weight(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "rational-circle.json"))
    object_id = window.doc.selected_id
    weights = np.array(window.doc.object(object_id).curve.weights)
    odd = int(np.flatnonzero(weights != 1)[0])
    window.doc.select(object_id, odd)
    spin = window.curve_properties.weight.spin
    QTest.mouseClick(spin.lineEdit(), Qt.MouseButton.LeftButton)
    spin.setFocus()
    QTest.keyClick(spin, Qt.Key.Key_Return)
    spin.clearFocus()
    assert window.doc.object(object_id).curve.weights[odd] == weights[odd]      # bit for bit
    assert window.undo.count() == 0 and not window.isWindowModified()
    assert spin.text() == repr(float(weights[odd]))


def test_a_table_cell_committed_unchanged_makes_no_command(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "rational-circle.json"))
    table = window.curve_properties.table
    object_id = window.doc.selected_id
    before = window.doc.object(object_id)
    item = table.item(1, 3)
    table.setCurrentItem(item)
    table.editItem(item)
    editor = QApplication.focusWidget()
    assert editor is not None and editor.text() == repr(float(before.curve.weights[1]))   # the exact value
    QTest.keyClick(editor, Qt.Key.Key_Return)
    QApplication.processEvents()
    assert window.doc.object(object_id) == before and window.undo.count() == 0
    QApplication.processEvents()                               # the editor closes
    table.editItem(item)
    editor = QApplication.focusWidget()
    editor.setText("0.5")
    QTest.keyClick(editor, Qt.Key.Key_Return)
    QApplication.processEvents()
    assert window.doc.object(object_id).curve.weights[1] == 0.5 and window.undo.count() == 1


def test_the_wheel_changes_a_field_only_when_it_has_the_focus(window) -> None:  # type: ignore[no-untyped-def]
    spin = window.curve_properties.samples
    window.plotter.setFocus()
    value = spin.value()

    def wheel() -> None:
        centre = QPointF(spin.width() / 2, spin.height() / 2)
        event = QWheelEvent(centre, spin.mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt.MouseButton.NoButton,
                            Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase, False)
        QApplication.sendEvent(spin, event)

    wheel()
    assert spin.value() == value and window.undo.count() == 0
    spin.setFocus()
    wheel()
    assert spin.value() == value + 1 and window.undo.count() == 1


def test_shift_click_selects_several_points_and_they_drag_together(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.selected_id
    before = window.doc.object(object_id).curve.control_points.copy()
    shift = Qt.KeyboardModifier.ShiftModifier
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     screen_pos(window, before[1]))
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, shift, screen_pos(window, before[4]))
    assert window.doc.selected_points == (1, 4)
    assert window.scene.views[object_id].selected_mesh.n_points == 2
    assert sorted({i.row() for i in window.curve_properties.table.selectedIndexes()}) == [1, 4]
    QTest.qWait(QApplication.doubleClickInterval() + 50)        # a new press, not a double click
    start = screen_pos(window, before[4])
    drag(window, start, start + QPoint(0, -50))
    after = window.doc.object(object_id).curve.control_points
    offset = after - before
    assert offset[1, 1] > 0.2 and np.allclose(offset[1], offset[4])
    assert np.all(offset[[0, 2, 3, 5, 6]] == 0)
    assert window.undo.count() == 1 and window.undo.undoText() == "Move 2 points"
    assert_agree(window)
    window.curve_properties.weight.spin.setValue(2.5)          # the weight field acts on all of them
    assert list(window.doc.object(object_id).curve.weights[[1, 4]]) == [2.5, 2.5]
    window.edits.delete_selected_points()
    assert window.doc.object(object_id).curve.control_points.shape[0] == 5
    assert_agree(window)


def test_shift_drag_on_empty_space_selects_a_rectangle(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.selected_id
    pts = window.doc.object(object_id).curve.control_points
    corners = [screen_pos(window, pts[k]) for k in (2, 3, 4)]
    top_left = QPoint(min(c.x() for c in corners) - 25, min(c.y() for c in corners) - 25)
    bottom_right = QPoint(max(c.x() for c in corners) + 25, max(c.y() for c in corners) + 25)
    camera = window.plotter.camera_position
    drag(window, top_left, bottom_right, modifier=Qt.KeyboardModifier.ShiftModifier)
    inside = [k for k in range(len(pts)) if top_left.x() <= screen_pos(window, pts[k]).x() <= bottom_right.x()
              and top_left.y() <= screen_pos(window, pts[k]).y() <= bottom_right.y()]
    assert set(window.doc.selected_points) == set(inside) and {2, 3, 4} <= set(inside)
    assert window.plotter.camera_position == camera and window.undo.count() == 0


def test_ctrl_snaps_a_dragged_point_to_the_grid(window) -> None:  # type: ignore[no-untyped-def]
    from app.interaction.rubber_band import snap_step

    object_id = window.doc.selected_id
    obj = window.doc.object(object_id)
    step = snap_step(obj.points3d())
    start = screen_pos(window, obj.curve.control_points[3])
    drag(window, start, start + QPoint(13, -37), modifier=Qt.KeyboardModifier.ControlModifier)
    moved = window.doc.object(object_id).curve.control_points[3]
    assert not np.allclose(moved, obj.curve.control_points[3])
    np.testing.assert_allclose(moved / step, np.round(moved / step), atol=1e-9)


def test_colour_bar_goes_with_its_surface_and_design(window) -> None:  # type: ignore[no-untyped-def]
    window.edits.add_object("Rational sphere")
    window.surface_properties.color_mode.setCurrentIndex(window.surface_properties.color_mode.findData("gaussian"))
    assert len(window.plotter.scalar_bars) == 1
    assert_agree(window)
    window.files.open_path(EXAMPLES / "seven-point-cubic.json")
    assert len(window.plotter.scalar_bars) == 0
    assert_agree(window)


def test_hover_marker_goes_when_its_object_is_hidden_and_fit_ignores_hidden_objects(window) -> None:  # type: ignore[no-untyped-def]
    from dataclasses import replace

    from app.model.commands import ReplaceObject

    object_id = window.doc.selected_id
    QTest.mouseMove(window.plotter, screen_pos(window, window.doc.object(object_id).curve.control_points[5]))
    assert window.hover_actor.GetVisibility()
    obj = window.doc.object(object_id)
    window.undo.push(ReplaceObject(window.doc, object_id, obj, replace(obj, display=replace(obj.display,
                                                                                          visible=False)), "Hide"))
    assert not window.hover_actor.GetVisibility()
    assert window.scene.visible_points() is None
    assert_agree(window)


def test_status_line_follows_knot_edits_and_names_knots_by_value(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.selected_id
    window.doc.select(object_id, 3)
    QApplication.processEvents()
    before = window.hover_label.text()
    assert "t*=0.5" in before
    window.curve_properties.ruler.insert_requested.emit(0.3)
    QApplication.processEvents()
    assert window.undo.undoText() == "Insert knot 0.3"
    assert window.hover_label.text() != before and "t*=" in window.hover_label.text()
    knots = window.doc.object(object_id).curve.knots
    index = int(np.flatnonzero(knots == 0.3)[0])
    window.curve_properties.ruler.remove_requested.emit(index)
    assert window.undo.undoText() == "Remove knot 0.3"


def test_a_refusal_clears_when_a_later_edit_succeeds(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    _type_into(panel.degree, "9")
    assert panel.error.isVisibleTo(panel)
    window.add_curve()                              # any later change of the document
    window.doc.select(window.doc.ids()[0], None)
    assert not panel.error.isVisibleTo(panel)


def test_about_names_the_version(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from app.help import version

    assert version()
    timer = close_modals(qtbot)
    try:
        _action(window, "&Help", "&About Knotwork").trigger()
    finally:
        timer.stop()


def test_status_line_shows_the_length_of_the_selected_curve(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """The length comes a moment after the curve is shown (it is measured once the curve holds
    still): the circle's 2 pi, as the visible label reads it."""
    from core.analysis.arclength import arc_length

    window.load_design(load_design(EXAMPLES / "rational-circle.json"))
    curve = window.doc.selected_object().curve
    qtbot.waitUntil(lambda: f"length {arc_length(curve):.6g}" in window.hover_label.text(), timeout=3000)


def test_import_adds_the_objects_of_an_exported_file_as_one_undo_step(window, tmp_path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "design.3dm"
    assert window.exchange.export_path(out)
    before = [window.doc.object(i) for i in window.doc.ids()]
    assert window.exchange.import_path(out) == len(before)
    after = [window.doc.object(i) for i in window.doc.ids()]
    assert len(after) == 2 * len(before)
    assert [o.curve for o in after[len(before):]] == [o.curve for o in before]
    assert len({o.name for o in after}) == len(after)                    # names kept unique
    assert_agree(window)
    window.undo.undo()                                                   # one step takes it all back
    assert [window.doc.object(i) for i in window.doc.ids()] == before
    assert window.exchange.import_path(tmp_path / "missing.3dm") == 0    # refused: nothing changes
    assert [window.doc.object(i) for i in window.doc.ids()] == before


def test_knot_ruler_double_click_near_a_knot_raises_its_multiplicity(window) -> None:  # type: ignore[no-untyped-def]
    ruler = window.curve_properties.ruler
    ruler.resize(300, ruler.height())
    object_id = window.doc.selected_id
    y = int(ruler.height() - 16 - 9)
    QTest.mouseDClick(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                      QPoint(int(ruler.x_of(0.5)) + 3, y))                 # 3 px beside the knot 0.5
    knots = window.doc.object(object_id).curve.knots
    assert np.count_nonzero(knots == 0.5) == 2 and window.undo.undoText() == "Insert knot 0.5"


def test_ctrl_drag_on_the_knot_ruler_snaps_to_round_steps(window) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtCore import QEvent
    from PyQt6.QtGui import QMouseEvent

    ruler = window.curve_properties.ruler
    ruler.resize(300, ruler.height())
    object_id = window.doc.selected_id
    y = int(ruler.height() - 16 - 9)
    start, end = QPoint(int(ruler.x_of(0.5)), y), QPoint(int(ruler.x_of(0.633)), y)
    QTest.mousePress(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.ControlModifier, start)
    QApplication.sendEvent(ruler, QMouseEvent(QEvent.Type.MouseMove, QPointF(end), ruler.mapToGlobal(QPointF(end)),
                                              Qt.MouseButton.NoButton, Qt.MouseButton.LeftButton,
                                              Qt.KeyboardModifier.ControlModifier))
    assert ruler._drag_value is not None                         # the value is shown while dragging
    QTest.mouseRelease(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.ControlModifier, end)
    knots = window.doc.object(object_id).curve.knots
    assert 0.65 in knots and 0.5 not in knots                    # 0.633 rounded to a 1/20 step


def test_right_click_on_the_curve_offers_operations_at_the_clicked_point(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.selected_id
    curve = window.doc.object(object_id).curve
    point = curve.evaluate([0.4])[0]
    QTest.mouseClick(window.plotter, Qt.MouseButton.RightButton, Qt.KeyboardModifier.NoModifier,
                     screen_pos(window, point))
    menu = window.view_events.context_menu.menu
    assert menu.isVisible()
    split = next(a for a in menu.actions() if a.text().startswith("Split at t = "))
    t = float(split.text().split("= ")[1])
    assert abs(t - 0.4) < 0.02                                       # the parameter under the mouse
    menu.close()
    split.trigger()
    name = window.doc.object(object_id).name
    assert len(window.doc.ids()) == 2 and window.undo.undoText() == f"Split {name} at {t:.6g}"
    left, right = (window.doc.object(i).curve for i in window.doc.ids())
    assert left.domain[1] == right.domain[0] == pytest.approx(t, abs=1e-4)      # t as shown, to 4 digits
    cut = left.domain[1]
    np.testing.assert_allclose(left.evaluate([cut])[0], curve.evaluate([cut])[0], atol=1e-12)
    assert_agree(window)
    window.undo.undo()                                               # one step
    assert len(window.doc.ids()) == 1 and window.doc.object(object_id).curve == curve
    QTest.mouseClick(window.plotter, Qt.MouseButton.RightButton, Qt.KeyboardModifier.NoModifier, QPoint(3, 3))
    assert not window.view_events.context_menu.open_at(3, 3, QPoint())    # empty space: no menu


def test_removing_a_knot_that_is_not_removable_previews_the_new_curve_while_asking(window) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtCore import QTimer
    from PyQt6.QtWidgets import QMessageBox

    object_id = window.doc.selected_id
    before = window.doc.object(object_id)
    index = int(np.flatnonzero(before.curve.knots == 0.5)[0])
    seen: dict[str, object] = {}
    window.curve_properties.ruler.remove_requested.emit(index)     # above the menu's tolerance 1e-3: refused
    assert "refused" in window.curve_properties.error.text() and window.curve_properties.error.isVisible()
    assert window.doc.object(object_id) == before
    window.operations.tolerance = 10.0                             # Curve › Set Tolerance… (as the menu's)

    def answer(button: QMessageBox.StandardButton) -> None:
        box = QApplication.activeModalWidget()
        if not isinstance(box, QMessageBox):
            QTimer.singleShot(20, lambda: answer(button))
            return
        seen["preview"] = window.doc.preview
        seen["actor"] = window.scene.preview.actor is not None
        box.button(button).click()

    QTimer.singleShot(20, lambda: answer(QMessageBox.StandardButton.Cancel))
    window.curve_properties.ruler.remove_requested.emit(index)
    assert seen["actor"] and seen["preview"] is not None
    assert seen["preview"].curve.control_points.shape[0] == 6                  # the proposed curve
    assert window.doc.object(object_id) == before and window.undo.count() == 0  # declined: unchanged
    assert window.doc.preview is None and window.scene.preview.actor is None    # and the preview is gone
    QTimer.singleShot(20, lambda: answer(QMessageBox.StandardButton.Yes))
    window.curve_properties.ruler.remove_requested.emit(index)
    assert window.doc.object(object_id).curve.control_points.shape[0] == 6
    assert window.undo.undoText() == "Remove knot 0.5" and window.scene.preview.actor is None
    assert_agree(window)


def test_the_surface_menu_elevates_splits_and_reverses_along_one_direction(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    object_id = window.doc.selected_id
    before = window.doc.object(object_id).surface
    grid = np.linspace(0, 1, 9)
    _action(window, "&Surface/In v", "&Elevate Degree").trigger()
    elevated = window.doc.object(object_id).surface
    assert elevated.degree == (before.degree[0], before.degree[1] + 1)
    np.testing.assert_allclose(elevated.evaluate(grid, grid), before.evaluate(grid, grid), atol=1e-12)
    window.operations.split(0, 0.4)
    first, second = (window.doc.object(i).surface for i in window.doc.ids())
    np.testing.assert_allclose(first.evaluate([0.4], grid), second.evaluate([0.4], grid), atol=1e-12)
    assert_agree(window)
    window.undo.undo()                                           # the split is one step
    assert window.doc.ids() == [object_id]
    _action(window, "&Surface/In u", "Re&verse").trigger()
    flipped = window.doc.object(object_id).surface
    np.testing.assert_allclose(flipped.evaluate(grid, grid), elevated.evaluate(grid[::-1], grid), atol=1e-12)


def test_continuity_at_repeated_knots_is_told_on_the_ruler_and_the_status_line(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "repeated-middle-knot.json"))
    window.doc.select(window.doc.ids()[1], None)                 # "middle knot x3"
    QApplication.processEvents()
    obj = window.doc.selected_object()
    curve = obj.curve
    values, counts = np.unique(curve.knots, return_counts=True)
    low, high = curve.domain
    inner = [(v, s) for v, s in zip(values, counts) if low < v < high and s >= 2]
    assert inner                                                 # the example repeats its middle knot
    value, s = inner[0]
    expected = (float(value), int(s), curve.degree - int(s))
    assert expected in window.curve_properties.ruler.continuity
    from core.geometry.knots import continuity_text
    assert f"{continuity_text(curve.degree - int(s))} at t={value:.4g}" in window.hover_label.text()
