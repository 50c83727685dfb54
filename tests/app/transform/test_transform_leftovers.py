"""The Transform dock keeps its values between uses (a relative entry counts from them), so the
Apply button says what it will do with every value the fields hold: an earlier Move's dy = 3 is in
sight before it is applied again, and Reset puts the fields back to zero."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from tests.app.conftest import save_grab

pytestmark = pytest.mark.gui


def _type_fields(window, mode: str, values: list[str]) -> None:  # type: ignore[no-untyped-def]
    window.table.action(f"edit.transform.{mode.lower()}").trigger()
    QApplication.processEvents()
    for k, text in enumerate(values):
        field = QApplication.focusWidget()
        field.selectAll()
        QTest.keyClicks(field, text)
        if k + 1 < len(values):
            QTest.keyClick(field, Qt.Key.Key_Tab)


def test_apply_names_the_leftover_value_and_reset_clears_it(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    panel = window.transform_tool.panel
    _type_fields(window, "Move", ["0", "3", "0"])
    QTest.mouseClick(panel.apply_button, Qt.MouseButton.LeftButton)
    before = window.doc.object(object_id).curve.control_points.copy()
    # a new Move: the user types dx and, two fields on, dz; dy still holds 3
    _type_fields(window, "Move", ["0.5"])
    field = QApplication.focusWidget()
    QTest.keyClick(field, Qt.Key.Key_Tab)
    QTest.keyClick(QApplication.focusWidget(), Qt.Key.Key_Tab)
    QApplication.focusWidget().selectAll()
    QTest.keyClicks(QApplication.focusWidget(), "1.5")
    assert panel.apply_button.text() == "Apply: Move by (0.5, 3, 1.5)"
    window.transform_tool.dock.show()
    save_grab(window, "transform-leftover")
    QTest.mouseClick(panel.reset_button, Qt.MouseButton.LeftButton)
    assert [panel.fields[n].text() for n in ("dx", "dy", "dz")] == ["0", "0", "0"]
    assert panel.apply_button.text() == "Apply: Move by (0, 0, 0)"
    QTest.keyClicks(panel.fields["dz"], "")
    panel.fields["dz"].setText("1.5")
    QTest.mouseClick(panel.apply_button, Qt.MouseButton.LeftButton)
    after = window.doc.object(object_id).curve.control_points
    np.testing.assert_array_equal(after[:, 1], before[:, 1])           # no leftover dy
    np.testing.assert_array_equal(after[:, 2], before[:, 2] + 1.5)
    assert window.undo.undoText() == "Move by (0, 0, 1.5)"


def test_the_selection_centre_pivot_shows_where_the_centre_is(window) -> None:  # type: ignore[no-untyped-def]
    from app.transform.apply import selection_centre

    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    panel = window.transform_tool.panel
    window.table.action("edit.transform.rotate").trigger()
    assert panel.pivot.currentText() == "Selection centre"
    centre = selection_centre(window.doc)
    assert np.any(centre != 0)
    shown = [float(panel.fields[n].text()) for n in ("pivot x", "pivot y", "pivot z")]
    np.testing.assert_array_equal(shown, centre)
    assert not panel.fields["pivot x"].isEnabled()
    window.doc.select_points(object_id, (0,))                    # the centre of one point: the point
    point = window.doc.object(object_id).points3d()[0]
    np.testing.assert_array_equal([float(panel.fields[n].text()) for n in ("pivot x", "pivot y", "pivot z")], point)
