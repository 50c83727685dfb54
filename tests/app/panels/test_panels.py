"""Every panel edit reaches the document and the view; invalid edits are refused and change
nothing."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from tests.app.conftest import save_grab


def _selected(window):  # type: ignore[no-untyped-def]
    return window.doc.selected_object()


def test_degree_spin_changes_the_curve_and_refuses_impossible_degrees(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    view = window.scene.views[window.doc.selected_id]
    before = np.array(view.curve_mesh.points)
    panel.degree.setValue(5)
    curve = _selected(window).curve
    assert curve.degree == 5
    np.testing.assert_allclose(np.array(view.curve_mesh.points), curve.evaluate(view.sample_params), atol=1e-9)
    assert view.curve_mesh.n_points != len(before)         # 2 spans now instead of 4
    assert window.basis_plot.caption.text().startswith("N_i,5(t)")
    assert len(window.basis_plot.lines) == 7
    design = window.doc.design()
    panel.degree.setValue(7)                        # 7 points allow at most degree 6
    assert window.doc.design() == design
    assert panel.degree.value() == 7                 # the refused value stays, beside its reason
    assert "Degree 7 needs at least 8 control points" in panel.error.text() and panel.error.isVisibleTo(panel)
    window.undo.undo()
    assert _selected(window).curve.degree == 3
    assert panel.degree.value() == 3 and not panel.error.isVisibleTo(panel)


def test_mode_knot_buttons_and_knot_table(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    panel.mode.setCurrentText("closed")
    assert _selected(window).curve.mode == "closed"
    panel.mode.setCurrentText("open")
    np.testing.assert_allclose(_selected(window).curve.knots, (np.arange(11) - 3) / 4)
    panel.clamped_button.click()
    assert _selected(window).curve.mode == "clamped"
    # one row per distinct knot (0, 0.25, 0.5, 0.75, 1), each with its multiplicity
    assert panel.knot_table.rowCount() == 5 and panel.knot_table.item(0, 1).text() == "4"
    panel.knot_table.item(2, 0).setText("0.6")         # knots[5] 0.5 -> 0.6 (between 0.25 and 0.75)
    assert _selected(window).curve.knots[5] == 0.6
    design = window.doc.design()
    panel.knot_table.item(2, 0).setText("0.9")         # beyond its neighbour 0.75: refused
    assert window.doc.design() == design
    assert "knots[5]: must stay between its neighbours" in panel.error.text()
    assert panel.knot_table.item(2, 0).text() == "0.6"
    panel.uniform_button.click()
    assert _selected(window).curve.knots[5] == 0.5


def test_knot_ruler_drag_and_double_click_insert(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    ruler = panel.ruler
    ruler.resize(300, ruler.height())
    object_id = window.doc.selected_id
    curve = _selected(window).curve
    x = int(ruler.x_of(0.5))
    y = int(ruler.height() - 16 - 9)
    QTest.mousePress(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(x, y))
    QTest.mouseMove(ruler, QPoint(int(ruler.x_of(0.62)), y))
    QTest.mouseRelease(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       QPoint(int(ruler.x_of(0.62)), y))
    moved = window.doc.object(object_id).curve.knots
    assert 0.58 < moved[5] < 0.66 and window.undo.undoText().startswith("Move knot 0.5 to 0.6")
    window.undo.undo()
    np.testing.assert_array_equal(window.doc.object(object_id).curve.knots, curve.knots)
    u = np.linspace(0, 1, 200)
    QTest.mouseDClick(ruler, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(int(ruler.x_of(0.4)), y))
    inserted = window.doc.object(object_id).curve
    assert inserted.control_points.shape[0] == 8 and inserted.knots.size == 12
    np.testing.assert_allclose(inserted.evaluate(u), curve.evaluate(u), atol=1e-12)   # shape kept
    ruler.remove_requested.emit(5)
    assert window.doc.object(object_id).curve.knots.size == 11


def test_points_table_and_weight_editor(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    object_id = window.doc.selected_id
    panel.table.item(2, 1).setText("4.5")
    assert window.doc.object(object_id).curve.control_points[2, 1] == 4.5
    np.testing.assert_allclose(window.scene.views[object_id].points_mesh.points[2], [2, 4.5, 0])
    design = window.doc.design()
    panel.table.item(2, 3).setText("-2")             # weight must be > 0
    assert window.doc.design() == design
    assert "weights[2]: must be finite and > 0" in panel.error.text()
    assert panel.table.item(2, 3).text() == "1"
    panel.table.item(2, 0).setText("abc")
    assert window.doc.design() == design
    window.doc.select(object_id, 3)
    assert panel.weight.isEnabled()
    panel.weight.spin.setValue(5.0)
    assert window.doc.object(object_id).curve.weights[3] == 5.0
    panel.weight.slider.sliderPressed.emit()
    for position in (10, 20, 30):
        panel.weight.slider.setValue(position)
    assert abs(window.doc.object(object_id).curve.weights[3] - 10 ** 0.3) < 1e-12
    count = window.undo.count()
    window.undo.undo()                                 # one slider drag = one undo step
    assert window.doc.object(object_id).curve.weights[3] == 5.0
    assert panel.weight.spin.value() == 5.0
    assert window.undo.count() == count
    save_grab(window, "weights")


def test_display_toggles_reach_the_view(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    object_id = window.doc.selected_id
    view = window.scene.views[object_id]
    panel.toggles["show_hull"].setChecked(True)
    assert _selected(window).display.show_hull and view.actors["hull"].GetVisibility()
    panel.toggles["show_polygon"].setChecked(False)
    assert not view.actors["polygon"].GetVisibility()
    panel.samples.setValue(8)
    assert view.curve_mesh.n_points == 4 * 8 + 1
    panel.tube.setValue(0.2)
    assert view.actors["tube"].GetVisibility() and not view.actors["curve"].GetVisibility()
    panel.per_point.setChecked(True)
    assert _selected(window).display.radii == (0.2,) * 7
    panel.table.item(3, 4).setText("0.6")
    assert _selected(window).display.radii[3] == 0.6
    save_grab(window, "hull-and-tube")
    while window.undo.canUndo():
        window.undo.undo()
    assert not _selected(window).display.show_hull and view.actors["polygon"].GetVisibility()


def test_objects_panel_add_duplicate_rename_hide_delete(window) -> None:  # type: ignore[no-untyped-def]
    panel = window.objects_panel
    window.add_curve()
    assert len(window.doc.ids()) == 2 and panel.list.count() == 2
    panel.duplicate_selected()
    assert [window.doc.object(i).name for i in window.doc.ids()] == ["seed cubic", "curve", "curve copy"]
    item = panel.list.item(2)
    item.setText("my curve")
    assert window.doc.object(window.doc.ids()[2]).name == "my curve"
    item.setText("curve")                               # duplicate name: refused
    assert window.doc.object(window.doc.ids()[2]).name == "my curve" and panel.list.item(2).text() == "my curve"
    panel.list.item(0).setCheckState(Qt.CheckState.Unchecked)
    first = window.doc.ids()[0]
    assert not window.doc.object(first).display.visible
    assert not window.scene.views[first].actors["curve"].GetVisibility()
    panel.list.setCurrentRow(1)
    panel.delete_selected()
    assert len(window.doc.ids()) == 2 and window.undo.undoText().startswith("Delete")
    while window.undo.canUndo():
        window.undo.undo()
    assert len(window.doc.ids()) == 1 and window.doc.object(first).display.visible


def test_closing_a_curve_closes_its_polygon_in_the_view(window) -> None:  # type: ignore[no-untyped-def]
    view = window.scene.views[window.doc.selected_id]
    open_cells = view.polygon_mesh.lines.size
    window.curve_properties.mode.setCurrentText("closed")
    assert view.polygon_mesh.lines.size == open_cells + 1          # the closing segment P6 -> P0
    points = np.array(view.curve_mesh.points)
    np.testing.assert_allclose(points[0], points[-1], atol=1e-12)   # the drawn curve closes too
