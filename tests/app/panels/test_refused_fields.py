"""A refused value in the Properties panel, through the keys a person types: the field keeps
the typed text (tinted), the reason shows directly under the field or table it belongs to and
inside the visible part of the scrolled panel, the document stays as it was, Escape puts the
old value back and a valid value commits.

The refusal line is found as a person finds it (the one red line showing), not by name, so
that these checks read the same before and after the lines moved under their fields."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import QPoint, QRect, Qt
from PyQt6.QtGui import QPalette
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QWidget

from app.panels.common import ErrorLabel

pytestmark = pytest.mark.gui


def showing_refusals(panel: QWidget) -> list[ErrorLabel]:
    return [label for label in panel.findChildren(ErrorLabel) if label.isVisible() and label.text()]


def rect_in(widget: QWidget, other: QWidget) -> QRect:
    return QRect(widget.mapTo(other, QPoint(0, 0)), widget.size())


def assert_seen_whole(window, label: ErrorLabel) -> None:  # type: ignore[no-untyped-def]
    """The label lies inside the part of the Properties scroll area on screen and has the
    height its wrapped lines need."""
    viewport = window.properties.viewport()
    assert viewport.rect().contains(rect_in(label, viewport)), (rect_in(label, viewport), viewport.rect())
    assert label.height() >= label.heightForWidth(label.width()), (label.height(), label.text())
    assert label.visibleRegion().boundingRect().size() == label.size()


def type_into(spin, text: str, key=Qt.Key.Key_Return) -> None:  # type: ignore[no-untyped-def]
    spin.setFocus()
    spin.selectAll()
    QTest.keyClicks(spin, text)
    QTest.keyClick(spin, key)


def tint(spin) -> str:  # type: ignore[no-untyped-def]
    return spin.lineEdit().palette().color(QPalette.ColorRole.Base).name()


@pytest.mark.parametrize("typed, says", [("-1", "> 0"), ("0", "> 0"), ("abc", "not a number"), ("2*", "not a number")])
def test_a_refused_weight_keeps_its_text_under_its_reason_and_escape_restores(window, qtbot, typed, says) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.selected_id
    window.doc.select(object_id, 3)
    panel = window.curve_properties
    spin = panel.weight.spin
    qtbot.waitUntil(spin.isEnabled)
    plain = tint(spin)
    design, steps = window.doc.design(), window.undo.count()
    type_into(spin, typed)
    qtbot.wait(30)
    assert spin.lineEdit().text() == typed                       # not put back: the user can correct it
    assert spin.property("refused") is True and tint(spin) != plain
    assert window.doc.design() == design and window.undo.count() == steps
    [label] = showing_refusals(panel)
    assert says in label.text() and label.text().startswith("Weight")
    field, table = rect_in(panel.weight, panel), rect_in(panel.table, panel)
    where = rect_in(label, panel)
    assert field.bottom() < where.top() < field.bottom() + 12      # directly under the Weight field
    assert where.bottom() < table.top()                           # above the table it does not speak for
    assert_seen_whole(window, label)
    QTest.keyClick(spin, Qt.Key.Key_Escape)                       # the old value back
    qtbot.wait(30)
    assert spin.lineEdit().text() == "1" and tint(spin) == plain and not showing_refusals(panel)
    assert window.doc.selected_id == object_id and window.doc.selected_points == (3,)    # not Select None
    type_into(spin, typed)                                        # refused again, then corrected
    spin.selectAll()
    QTest.keyClicks(spin, "2.5")
    QTest.keyClick(spin, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: window.doc.object(object_id).flat_weights()[3] == 2.5)
    assert spin.lineEdit().text() == "2.5" and tint(spin) == plain and not showing_refusals(panel)


def test_leaving_a_refused_weight_keeps_the_text_and_changes_nothing(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.doc.select(window.doc.selected_id, 2)
    panel = window.curve_properties
    spin = panel.weight.spin
    qtbot.waitUntil(spin.isEnabled)
    design = window.doc.design()
    type_into(spin, "-3", Qt.Key.Key_Tab)                         # Tab: the focus leaves the field
    qtbot.wait(30)
    assert QApplication.focusWidget() is not spin.lineEdit()
    assert spin.lineEdit().text() == "-3" and spin.property("refused") is True
    assert window.doc.design() == design
    [label] = showing_refusals(panel)
    assert "> 0" in label.text()
    assert_seen_whole(window, label)


def test_a_refused_cell_is_said_under_the_table_in_view(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from tests.app.panels.test_table_editing import press_return, start_typing

    panel = window.curve_properties
    design = window.doc.design()
    press_return(start_typing(panel.table, 5, 3, "0"))            # w = 0: refused by the engine
    qtbot.wait(30)
    assert window.doc.design() == design
    [label] = showing_refusals(panel)
    assert "> 0" in label.text()
    table, where = rect_in(panel.table, panel), rect_in(label, panel)
    assert table.bottom() < where.top() < table.bottom() + 12      # directly under the table
    assert_seen_whole(window, label)


def test_a_refused_tube_radius_keeps_its_text_with_the_reason_under_the_display_fields(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    panel = window.curve_properties
    field = panel.tube
    window.properties.ensureWidgetVisible(field)
    qtbot.wait(30)
    design = window.doc.design()
    type_into(field, "-1")
    qtbot.wait(30)
    assert field.lineEdit().text() == "-1" and field.property("refused") is True
    assert window.doc.design() == design
    [label] = showing_refusals(panel)
    assert label.text().startswith("Tube radius") and "outside 0 .. 10000" in label.text()
    assert rect_in(label, panel).top() > rect_in(panel.per_point, panel).bottom()     # under the display fields
    assert_seen_whole(window, label)
    QTest.keyClick(field, Qt.Key.Key_Escape)
    qtbot.wait(30)
    assert field.lineEdit().text() == "0" and not showing_refusals(panel)


@pytest.mark.parametrize("typed, says", [("0", "> 0"), ("2*", "not a number")])
def test_a_refused_cell_opens_again_with_the_typed_text_and_escape_gives_up(window, qtbot, typed, says) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtWidgets import QAbstractItemView, QLineEdit

    from tests.app.panels.test_table_editing import press_return, start_typing

    panel = window.curve_properties
    table = panel.table
    design = window.doc.design()
    press_return(start_typing(table, 4, 3, typed))
    qtbot.waitUntil(lambda: table.state() == QAbstractItemView.State.EditingState)
    editor = QApplication.focusWidget()
    assert isinstance(editor, QLineEdit) and editor.text() == typed and editor.property("refused") is True
    assert (table.currentRow(), table.currentColumn()) == (4, 3)
    assert window.doc.design() == design and table.item(4, 3).text() == "1"
    [label] = showing_refusals(panel)
    assert says in label.text()
    assert_seen_whole(window, label)
    QTest.keyClick(editor, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: table.state() != QAbstractItemView.State.EditingState)
    assert table.item(4, 3).text() == "1" and not showing_refusals(panel)
    assert window.doc.design() == design and window.doc.selected_id is not None


@pytest.mark.parametrize("typed", ["11", "0", "2.5"])
def test_a_degree_outside_its_range_is_refused_not_cut_to_one_digit(window, qtbot, typed) -> None:  # type: ignore[no-untyped-def]
    """Qt's spin box swallowed the second key of "11" (range 1 .. 10) and applied degree 1."""
    panel = window.curve_properties
    design = window.doc.design()
    type_into(panel.degree, typed)
    qtbot.wait(30)
    assert panel.degree.lineEdit().text() == typed and panel.degree.property("refused") is True
    assert window.doc.design() == design and window.doc.selected_object().curve.degree == 3
    [label] = showing_refusals(panel)
    assert label.text().startswith("Degree") and ("1 .. 10" in label.text() or "whole number" in label.text())
    box, where = rect_in(panel.direction, panel), rect_in(label, panel)
    assert box.bottom() < where.top() < box.bottom() + 12          # directly under degree, mode and knots
    assert_seen_whole(window, label)
    QTest.keyClick(panel.degree, Qt.Key.Key_Escape)
    qtbot.wait(30)
    assert panel.degree.lineEdit().text() == "3" and not showing_refusals(panel)


@pytest.mark.parametrize("typed, says", [("0.9", "between its neighbours"), ("x", "not a number")])
def test_a_refused_knot_opens_again_with_the_typed_text(window, qtbot, typed, says) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtWidgets import QAbstractItemView, QLineEdit

    from tests.app.panels.test_table_editing import press_return, start_typing

    panel = window.curve_properties
    knots = panel.knot_table                                      # one row per distinct knot: 0 0.25 0.5 0.75 1
    design = window.doc.design()
    press_return(start_typing(knots, 2, 0, typed))                # 0.5 -> 0.9: past its neighbour 0.75
    qtbot.waitUntil(lambda: knots.state() == QAbstractItemView.State.EditingState)
    editor = QApplication.focusWidget()
    assert isinstance(editor, QLineEdit) and editor.text() == typed and editor.property("refused") is True
    assert window.doc.design() == design and knots.item(2, 0).text() == "0.5"
    [label] = showing_refusals(panel)
    assert says in label.text()
    assert_seen_whole(window, label)
    QTest.keyClick(editor, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: knots.state() != QAbstractItemView.State.EditingState)
    assert knots.item(2, 0).text() == "0.5" and not showing_refusals(panel) and window.doc.design() == design
