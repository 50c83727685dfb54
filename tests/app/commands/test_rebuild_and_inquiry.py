"""Curve › Rebuild…, Surface › Rebuild…, Closest Point… and Evaluate at Parameter… through the
menus and the dialogs' focused fields: the rebuilt object replaces the current one in one undo
step with its deviation shown and written to Results; Closest Point and Evaluate mark their
answer in the view and write a copyable line to Results."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QLineEdit, QSpinBox

from core.design.io import load_design
from core.ops.closest import closest_point_curve
from core.ops.rebuild import rebuild_curve
from tests.app.conftest import EXAMPLES, save_grab

pytestmark = pytest.mark.gui


def _spin(dialog, key: str, value: int) -> None:  # type: ignore[no-untyped-def]
    spin = dialog.findChild(QSpinBox, key)
    edit = spin.lineEdit()
    edit.selectAll()
    QTest.keyClicks(spin, str(value))
    QTest.keyClick(spin, Qt.Key.Key_Tab)


def test_rebuild_a_curve_to_twelve_points_of_degree_five(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    before = window.doc.object(object_id)
    window.table.action("curve.rebuild").trigger()
    dialog = window.rebuild.dialog
    assert dialog is not None and dialog.isVisible()
    _spin(dialog, "points", 12)
    _spin(dialog, "degree", 5)
    dialog.recompute()
    expected = rebuild_curve(before.curve, 12, 5)
    assert dialog.note.text().startswith(f"deviation {expected.deviation:.6g}")
    assert window.doc.preview is not None                       # the proposal drawn over the original
    QTest.mouseClick(dialog.ok_button, Qt.MouseButton.LeftButton)
    after = window.doc.object(object_id).curve
    assert after.control_points.shape[0] == 12 and after.degree == 5
    assert window.undo.count() == 1 and window.undo.undoText() == f"Rebuild {before.name}"
    lines = window.results.lines()
    assert lines and lines[-1].startswith(f"Rebuild {before.name}: 12 points, degree 5, deviation")
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_rebuild_a_surface_from_the_surface_menu(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    window.table.action("surface.rebuild").trigger()
    dialog = window.rebuild.dialog
    _spin(dialog, "points_u", 6)
    _spin(dialog, "points_v", 5)
    dialog.recompute()
    assert "deviation" in dialog.note.text()
    QTest.mouseClick(dialog.ok_button, Qt.MouseButton.LeftButton)
    assert window.doc.object(object_id).surface.control_net.shape[:2] == (6, 5)
    assert "deviation" in window.results.lines()[-1]


def test_closest_point_marks_the_answer_and_writes_it(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    curve = window.doc.object(object_id).curve
    window.table.action("curve.closest_point").trigger()
    dialog = window.inquiry.dialog
    assert dialog is not None and dialog.isVisible()
    field = dialog.findChild(QLineEdit, "input")
    qtbot.waitUntil(lambda: QApplication.focusWidget() is field)
    field.selectAll()
    QTest.keyClicks(field, "2, 1.5, 1")
    QTest.keyClick(field, Qt.Key.Key_Return)
    t, point, distance = closest_point_curve(curve, [2, 1.5, 1])
    line = window.results.lines()[-1]
    assert line.startswith(f"Closest point on {window.doc.object(object_id).name} to (2.0, 1.5, 1.0)")
    assert f"t = {t!r}" in line and f"distance {distance!r}" in line
    np.testing.assert_array_equal(window.inquiry.found, point)
    actor = window.inquiry.sketch.actors["found"]
    assert actor.GetVisibility()
    window.set_view("iso")
    save_grab(window, "closest-point")
    dialog.reject()
    assert not actor.GetVisibility()


def test_evaluate_at_a_typed_parameter_and_a_refused_one(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    curve = window.doc.object(object_id).curve
    window.table.action("curve.evaluate").trigger()
    dialog = window.inquiry.dialog
    field = dialog.findChild(QLineEdit, "input")
    field.selectAll()
    QTest.keyClicks(field, "1/3")
    QTest.keyClick(field, Qt.Key.Key_Return)
    point = curve.evaluate([1 / 3])[0]
    line = window.results.lines()[-1]
    assert f"at t = {1 / 3!r}: ({', '.join(repr(float(v)) for v in point)})" in line
    count = len(window.results.lines())
    field.selectAll()
    QTest.keyClicks(field, "7")
    QTest.keyClick(field, Qt.Key.Key_Return)
    assert "domain" in dialog.answer.text() and len(window.results.lines()) == count
    QTest.mouseClick(window.results.copy_button, Qt.MouseButton.LeftButton)
    assert QApplication.clipboard().text().splitlines()[-1] == line
    dialog.reject()


def test_intersect_and_continuity_check_write_copyable_lines(window) -> None:  # type: ignore[no-untyped-def]
    from core.design.model import CurveObject, Design
    from core.geometry.curve import BSplineCurve

    a = BSplineCurve(np.array([[0, 0, 0], [4, 4, 0]], float), 1)
    b = BSplineCurve(np.array([[0, 3, 0], [4, -1, 0]], float), 1)
    window.load_design(Design((CurveObject("a", a), CurveObject("b", b))))
    window.doc.select_objects(window.doc.ids())
    window.table.action("curve.intersect").trigger()
    assert window.results.lines()[-1].startswith("1 intersection of a and b: (1.5, 1.5, 0)")
    window.table.action("curve.continuity").trigger()
    assert "G0 gap" in window.results.lines()[-1]
    assert window.results.dock.isVisible()
    save_grab(window, "results-panel")
