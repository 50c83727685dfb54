"""A 2-D curve (drawn in the Top view) moved or rotated out of its plane becomes 3-D and is
drawn where it is, through Edit › Transform; its z column says why it cannot be typed into
while it is 2-D, and the Properties say that the curve is 2-D."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3
from tests.app.conftest import save_grab

pytestmark = pytest.mark.gui


def _planar(window) -> int:  # type: ignore[no-untyped-def]
    points = np.array([[0.0, 0.0], [1.0, 2.0], [2.5, -1.0], [4.0, 1.5], [5.0, 0.0]])
    window.load_design(Design((CurveObject("flat", BSplineCurve(points, 3)),)))
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    return object_id


def _type_fields(window, mode: str, values: list[str]) -> None:  # type: ignore[no-untyped-def]
    window.table.action(f"edit.transform.{mode.lower()}").trigger()
    QApplication.processEvents()
    for k, text in enumerate(values):
        field = QApplication.focusWidget()
        field.selectAll()
        QTest.keyClicks(field, text)
        if k + 1 < len(values):
            QTest.keyClick(field, Qt.Key.Key_Tab)


def _drawn(window, object_id: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    view = window.scene.views[object_id]
    return np.asarray(view.curve_mesh.points)


def _expected(window, object_id: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    view = window.scene.views[object_id]
    return pad3(window.doc.object(object_id).curve.evaluate(view.sample_params))


def test_move_up_out_of_the_plane_makes_the_curve_3d_and_draws_it_there(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = _planar(window)
    _type_fields(window, "Move", ["0", "0", "1.5"])
    QTest.mouseClick(window.transform_tool.panel.apply_button, Qt.MouseButton.LeftButton)
    curve = window.doc.object(object_id).curve
    assert curve.dimension == 3
    np.testing.assert_array_equal(curve.control_points[:, 2], 1.5)
    drawn = _drawn(window, object_id)
    np.testing.assert_allclose(drawn, _expected(window, object_id), atol=1e-12)
    np.testing.assert_allclose(drawn[:, 2], 1.5, atol=1e-12)
    np.testing.assert_allclose(np.asarray(window.scene.views[object_id].points_mesh.points)[:, 2], 1.5)
    # the z column is editable now
    table = window.curve_properties.table
    assert table.points.flags(table.points.index(0, 2)) & Qt.ItemFlag.ItemIsEditable
    window.set_view("iso")
    save_grab(window, "planar-moved-up")
    window.undo.undo()
    assert window.doc.object(object_id).curve.dimension == 2
    np.testing.assert_allclose(_drawn(window, object_id), _expected(window, object_id), atol=1e-12)
    window.undo.redo()
    np.testing.assert_allclose(_drawn(window, object_id)[:, 2], 1.5, atol=1e-12)


def test_rotate_about_x_makes_the_curve_3d(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _planar(window)
    window.transform_tool.panel.pivot.setCurrentText("Origin")
    _type_fields(window, "Rotate", ["90"])
    panel = window.transform_tool.panel
    for name, text in (("axis x", "1"), ("axis y", "0"), ("axis z", "0")):
        panel.fields[name].setText(text)
    QTest.mouseClick(panel.apply_button, Qt.MouseButton.LeftButton)
    curve = window.doc.object(object_id).curve
    assert curve.dimension == 3
    drawn = _drawn(window, object_id)
    np.testing.assert_allclose(drawn, _expected(window, object_id), atol=1e-12)
    assert np.ptp(drawn[:, 2]) > 1.0            # y went into z


def test_the_z_column_of_a_2d_curve_says_why_it_cannot_be_edited(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    _planar(window)
    props = window.curve_properties
    table = props.table
    window.properties_dock.show()
    qtbot.waitUntil(table.isVisible)
    # m7: the panel says the curve is 2-D
    assert "2-D" in props.points_box.title()
    cell = table.item(1, 2)
    table.scrollTo(cell.index())
    rect = table.visualRect(cell.index())
    viewport = table.viewport()
    QTest.mouseClick(viewport, Qt.MouseButton.LeftButton, pos=rect.center())
    QTest.mouseDClick(viewport, Qt.MouseButton.LeftButton, pos=rect.center())
    qtbot.waitUntil(lambda: "2-D" in props.error.text())
    assert "Transform" in props.error.text()
    assert table.points.data(cell.index(), Qt.ItemDataRole.ToolTipRole).startswith("z: this curve is 2-D")
    assert table.points.headerData(2, Qt.Orientation.Horizontal, Qt.ItemDataRole.ToolTipRole)
    # F2 on the same cell says it too (and no editor opens)
    props.error.clear()
    table.setFocus()
    QTest.keyClick(table, Qt.Key.Key_F2)
    assert "2-D" in props.error.text()
    assert table.state() != table.State.EditingState
    # the x column still edits
    x = table.item(1, 0)
    QTest.mouseClick(viewport, Qt.MouseButton.LeftButton, pos=table.visualRect(x.index()).center())
    QTest.keyClick(table, Qt.Key.Key_F2)
    assert table.state() == table.State.EditingState
    path = save_grab(window, "planar-z-column")
    assert path.exists()


def test_the_status_line_says_a_curve_is_2d(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = _planar(window)
    qtbot.waitUntil(lambda: "'flat'" in window.hover_label.full_text())
    assert window.hover_label.full_text().startswith("2-D curve (plane z = 0) 'flat'")
    _type_fields(window, "Move", ["0", "0", "1"])
    QTest.mouseClick(window.transform_tool.panel.apply_button, Qt.MouseButton.LeftButton)
    assert window.doc.object(object_id).curve.dimension == 3
    qtbot.waitUntil(lambda: window.hover_label.full_text().startswith("curve 'flat'"))
    assert window.curve_properties.points_box.title() == "Control points"
