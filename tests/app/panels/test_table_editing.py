"""A cell being typed into while its table is refreshed from the document: the edit is
committed to its own point, or dropped with a notice next to the fields; never lost silently,
never applied to another object, and Qt never complains about an orphaned editor."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, QPointF, Qt, qInstallMessageHandler
from PyQt6.QtGui import QAction, QWheelEvent
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QAbstractItemView, QApplication, QLineEdit, QTableWidget

from core.design.io import load_design
from tests.app.conftest import EXAMPLES, drag, screen_pos

ORPHANED = "does not belong to this view"


@contextmanager
def qt_messages(pass_on: bool = True) -> Iterator[list[str]]:
    """Qt's own warnings (qWarning) while inside, caught with qInstallMessageHandler and, with
    ``pass_on``, handed on to the handler before (pytest-qt's)."""
    seen: list[str] = []

    def handler(kind, context, message):  # type: ignore[no-untyped-def]
        seen.append(message)
        if pass_on and previous is not None:
            previous(kind, context, message)

    previous = qInstallMessageHandler(handler)
    try:
        yield seen
    finally:
        qInstallMessageHandler(previous)


@pytest.fixture(autouse=True)
def no_orphaned_editor() -> Iterator[None]:
    with qt_messages() as seen:
        yield
    assert not [m for m in seen if ORPHANED in m]


@pytest.fixture
def curve(window):  # type: ignore[no-untyped-def]
    """The window with its curve selected and active (so a cell editor takes the keyboard)."""
    window.activateWindow()
    QTest.qWaitForWindowActive(window)
    object_id = window.doc.ids()[0]
    window.doc.select(object_id, None)
    return window, object_id


def points(window, object_id: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    c = window.doc.object(object_id).curve
    return np.column_stack([c.control_points, c.weights])


def start_typing(table: QTableWidget, row: int, column: int, text: str) -> QLineEdit:
    """Click the cell, F2, type: the editor selects the old text, so the typing replaces it."""
    table.scrollToItem(table.item(row, column))
    QTest.mouseClick(table.viewport(), Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     table.visualItemRect(table.item(row, column)).center())
    assert (table.currentRow(), table.currentColumn()) == (row, column)
    QTest.keyClick(table, Qt.Key.Key_F2)
    editor = QApplication.focusWidget()
    assert isinstance(editor, QLineEdit) and table.state() == QAbstractItemView.State.EditingState
    QTest.keyClicks(editor, text)
    return editor


def press_return(editor: QLineEdit) -> None:
    """Return commits through a queued call: let it run."""
    QTest.keyClick(editor, Qt.Key.Key_Return)
    QApplication.processEvents()


def action(window, text: str) -> QAction:  # type: ignore[no-untyped-def]
    return next(a for a in window.findChildren(QAction) if a.text().replace("&", "").startswith(text))


def shift_wheel_over(window, world: np.ndarray) -> None:  # type: ignore[no-untyped-def]
    pos = screen_pos(window, world)
    event = QWheelEvent(QPointF(pos), QPointF(window.plotter.mapToGlobal(pos)), QPoint(0, 0), QPoint(0, 120),
                        Qt.MouseButton.NoButton, Qt.KeyboardModifier.ShiftModifier, Qt.ScrollPhase.NoScrollPhase,
                        False)
    QApplication.sendEvent(window.plotter, event)


def click_empty_view(window) -> None:  # type: ignore[no-untyped-def]
    """What the user does next: the focus leaves the table (a stale editor would commit now)."""
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, QPoint(5, 5))


def assert_table_shows_document(table: QTableWidget, rows: np.ndarray) -> None:
    assert table.state() != QAbstractItemView.State.EditingState
    shown = np.array([[float(table.item(r, c).text()) for c in range(rows.shape[1])] for r in range(rows.shape[0])])
    np.testing.assert_allclose(shown, rows, rtol=1e-5)


def test_the_warning_check_sees_an_orphaned_editor(curve) -> None:  # type: ignore[no-untyped-def]
    """The check itself: Qt's warning for an editor the view does not own is caught."""
    window, _ = curve
    with qt_messages(pass_on=False) as seen:
        window.curve_properties.table.commitData(QLineEdit())
    assert any(ORPHANED in m for m in seen)


def test_return_commits_the_typed_value_to_its_point(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    before = points(window, object_id)
    editor = start_typing(table, 2, 0, "0.75")
    press_return(editor)
    expected = before.copy()
    expected[2, 0] = 0.75
    np.testing.assert_array_equal(points(window, object_id), expected)
    assert window.undo.undoText() == "Edit x of point 2"


def test_undo_of_the_cell_being_typed_drops_the_edit_says_so_and_keeps_redo(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    original = points(window, object_id)
    press_return(start_typing(table, 2, 0, "0.5"))
    assert points(window, object_id)[2, 0] == 0.5
    start_typing(table, 2, 0, "0.75")
    action(window, "Undo").trigger()                    # the Edit menu: the editor keeps the focus
    click_empty_view(window)
    np.testing.assert_array_equal(points(window, object_id), original)
    assert window.undo.canRedo() and window.undo.redoText() == "Edit x of point 2"
    assert_table_shows_document(table, original[:, :4])
    notice = window.curve_properties.error.text()
    assert "x of point 2" in notice and "0.75" in notice and "not applied" in notice


def test_undo_elsewhere_while_typing_keeps_the_edit_for_its_own_point(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    original = points(window, object_id)
    press_return(start_typing(table, 2, 3, "2"))          # weight of point 2: something to undo
    editor = start_typing(table, 2, 0, "0.75")
    action(window, "Undo").trigger()
    assert table.state() == QAbstractItemView.State.EditingState and editor.text() == "0.75"
    click_empty_view(window)                            # the focus leaves: the edit commits
    expected = original.copy()
    expected[2, 0] = 0.75
    np.testing.assert_array_equal(points(window, object_id), expected)
    assert [window.undo.text(i) for i in range(window.undo.count())] == ["Edit x of point 2"]
    assert_table_shows_document(table, expected[:, :4])
    assert not window.curve_properties.error.isVisible(), window.curve_properties.error.text()


def test_a_selection_change_in_the_same_object_while_typing_keeps_the_edit_for_its_own_point(curve) -> None:  # type: ignore[no-untyped-def]
    # selecting another point of the same object refreshes only the selection, not the rows: the
    # open editor stays on its own cell and commits there when the focus leaves
    window, object_id = curve
    table = window.curve_properties.table
    before = points(window, object_id)
    start_typing(table, 2, 0, "0.75")
    window.doc.select(object_id, 4)                     # as a pick in the view does
    assert {i.row() for i in table.selectedItems()} == {4}
    click_empty_view(window)                            # (a click on empty space clears the points, as in Rhino)
    expected = before.copy()
    expected[2, 0] = 0.75
    np.testing.assert_array_equal(points(window, object_id), expected)
    assert [window.undo.text(i) for i in range(window.undo.count())] == ["Edit x of point 2"]
    assert_table_shows_document(table, expected[:, :4])
    assert {i.row() for i in table.selectedItems()} == set()
    assert not window.curve_properties.error.isVisible()


def test_a_new_object_while_typing_gets_nothing_of_the_edit(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    before = points(window, object_id)
    editor = start_typing(table, 2, 0, "0.75")
    QTest.keyClick(editor, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier)
    new_id = window.doc.selected_id
    assert new_id != object_id and window.undo.undoText() == "Add curve"
    added = points(window, new_id)
    click_empty_view(window)
    np.testing.assert_array_equal(points(window, object_id), before)
    np.testing.assert_array_equal(points(window, new_id), added)
    assert window.undo.undoText() == "Add curve"
    assert_table_shows_document(table, added[:, :4])
    assert "x of point 2" in window.curve_properties.error.text()


def test_a_change_of_other_cells_of_the_row_keeps_the_editor_and_the_edit_lands_on_its_point(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    before = points(window, object_id)
    editor = start_typing(table, 2, 0, "0.75")
    assert window.doc.selected_point == 2
    shift_wheel_over(window, before[2, :3])             # this point's weight: not the cell being typed
    assert table.state() == QAbstractItemView.State.EditingState and editor.text() == "0.75"
    press_return(editor)
    after = points(window, object_id)
    assert after[2, 0] == 0.75 and after[2, 3] == pytest.approx(1.1)
    np.testing.assert_array_equal(np.delete(after, 2, 0), np.delete(before, 2, 0))
    assert [window.undo.text(i) for i in range(window.undo.count())] == ["Weight of point 2", "Edit x of point 2"]
    assert_table_shows_document(table, after[:, :4])


def test_a_change_of_the_cell_being_typed_drops_the_edit_with_a_notice(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    before = points(window, object_id)
    start_typing(table, 2, 3, "3")
    shift_wheel_over(window, before[2, :3])             # the weight being typed changes underneath
    click_empty_view(window)
    assert points(window, object_id)[2, 3] == pytest.approx(1.1)
    assert_table_shows_document(table, points(window, object_id)[:, :4])
    assert "w of point 2" in window.curve_properties.error.text()


def test_a_drag_in_the_view_commits_the_edit_first(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    table = window.curve_properties.table
    before = points(window, object_id)
    start_typing(table, 2, 0, "0.75")
    start = screen_pos(window, before[5, :3])
    drag(window, start, start + QPoint(0, -60))
    after = points(window, object_id)
    assert after[2, 0] == 0.75 and after[5, 1] > before[5, 1] + 0.3
    assert [window.undo.text(i) for i in range(window.undo.count())] == ["Edit x of point 2", "Move point 5"]
    assert_table_shows_document(table, after[:, :4])


def test_undo_while_typing_a_knot_drops_it_with_a_notice(curve) -> None:  # type: ignore[no-untyped-def]
    window, object_id = curve
    knots = window.curve_properties.knot_table           # one row per distinct knot: 0 0.25 0.5 0.75 1
    press_return(start_typing(knots, 2, 0, "0.6"))       # knot 5: 0.5 -> 0.6
    assert window.doc.object(object_id).curve.knots[5] == 0.6
    start_typing(knots, 1, 0, "0.3")
    action(window, "Undo").trigger()
    click_empty_view(window)
    assert window.doc.object(object_id).curve.knots[4] == 0.25
    assert window.doc.object(object_id).curve.knots[5] == 0.5
    assert window.undo.canRedo()
    assert knots.state() != QAbstractItemView.State.EditingState
    assert knots.item(1, 0).text() == "0.25" and knots.item(2, 0).text() == "0.5"
    assert "the knot 0.25" in window.curve_properties.error.text()


def test_undo_of_a_net_cell_being_typed_drops_the_edit_with_a_notice(curve) -> None:  # type: ignore[no-untyped-def]
    window, _ = curve
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    object_id = window.doc.ids()[0]
    window.doc.select(object_id, None)
    table = window.surface_properties.table
    net = window.doc.object(object_id).surface.control_net.reshape(-1, 3).copy()
    press_return(start_typing(table, 5, 2, "7"))                # point (1, 1): z -> 7
    assert window.doc.object(object_id).surface.control_net[1, 1, 2] == 7.0
    start_typing(table, 5, 2, "8")
    action(window, "Undo").trigger()
    click_empty_view(window)
    np.testing.assert_array_equal(window.doc.object(object_id).surface.control_net.reshape(-1, 3), net)
    assert window.undo.canRedo()
    assert table.state() != QAbstractItemView.State.EditingState
    assert float(table.item(5, 2).text()) == net[5, 2]
    assert "z of point 1,1" in window.surface_properties.error.text()
