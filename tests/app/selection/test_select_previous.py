"""One Escape too many after closing a menu: the second Escape, pressed at once, is taken as part
of closing the menu (the selection stays); a later one deselects, its notice says how to get the
selection back, and Edit › Select Previous (Ctrl+Shift+D) brings it back, the Curve menu with it.
Keys go to the focused widget and the menus open from the menu bar, as a person does it."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QMenu

from tests.app.conftest import notice

pytestmark = pytest.mark.gui


def open_menu(window, qtbot, title: str) -> QMenu:  # type: ignore[no-untyped-def]
    """Open the menu bar's menu ``title`` (without its "&"), as a click on it does."""
    menu = window.table.menus[title]
    window.menuBar().setActiveAction(menu.menuAction())
    qtbot.waitUntil(menu.isVisible, timeout=3000)
    return menu


def close_with_escape(menu: QMenu, qtbot) -> None:  # type: ignore[no-untyped-def]
    QTest.keyClick(menu, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not menu.isVisible(), timeout=3000)


def escape_on_view(window) -> None:  # type: ignore[no-untyped-def]
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    QApplication.processEvents()


def curve_actions_enabled(window) -> bool:  # type: ignore[no-untyped-def]
    actions = [window.table.action(i) for i in ("curve.explode", "curve.tolerance")]
    return all(a.isEnabled() for a in actions)


def click_menu_item(window, qtbot, menu_title: str, action_id: str) -> None:  # type: ignore[no-untyped-def]
    """Open a menu and click one of its items with the mouse."""
    menu = open_menu(window, qtbot, menu_title)
    action = window.table.action(action_id)
    assert action in menu.actions() and action.isEnabled()
    QTest.mouseClick(menu, Qt.MouseButton.LeftButton, pos=menu.actionGeometry(action).center())
    qtbot.waitUntil(lambda: not menu.isVisible(), timeout=3000)
    QApplication.processEvents()


def beyond_double_click(qtbot) -> None:  # type: ignore[no-untyped-def]
    """Let the double-click interval pass (a person's pause, not a timed assert)."""
    qtbot.wait(QApplication.doubleClickInterval() + 100)


def test_an_escape_too_many_is_undone_by_select_previous_from_the_edit_menu(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    doc = window.doc
    chosen = doc.selected_id
    assert chosen is not None and curve_actions_enabled(window)
    previous = window.table.action("edit.select_previous")
    assert previous.shortcut().toString() == "Ctrl+Shift+D"
    assert not previous.isEnabled()                                  # nothing lost yet
    menu = open_menu(window, qtbot, "Curve")
    close_with_escape(menu, qtbot)
    beyond_double_click(qtbot)
    escape_on_view(window)                                           # the Escape too many
    assert doc.selected_id is None and doc.selected_ids == ()
    assert not curve_actions_enabled(window)                         # the Curve menu greyed out
    said = notice(window)
    assert "Nothing selected" in said and "Select Previous" in said and "Ctrl+Shift+D" in said
    assert previous.isEnabled()
    click_menu_item(window, qtbot, "Edit", "edit.select_previous")
    assert doc.selected_id == chosen and doc.selected_ids == (chosen,)
    assert curve_actions_enabled(window)
    assert "selected again" in notice(window)


def test_the_escape_right_after_a_menu_closed_keeps_the_selection(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    doc = window.doc
    chosen = doc.selected_id
    menu = open_menu(window, qtbot, "Curve")
    close_with_escape(menu, qtbot)
    escape_on_view(window)                                           # at once: part of closing the menu
    assert doc.selected_ids == (chosen,) and curve_actions_enabled(window)
    assert "closed the menu" in notice(window)
    beyond_double_click(qtbot)
    escape_on_view(window)                                           # a later Escape deselects
    assert doc.selected_ids == ()


def test_select_previous_brings_back_the_points_a_click_on_empty_space_dropped(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    doc = window.doc
    chosen = doc.selected_id
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_A, Qt.KeyboardModifier.ControlModifier)   # every point
    points = doc.selected_points
    assert len(points) == 7
    empty = window.plotter.rect().center() / 8                     # near the top left corner: empty space
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, pos=empty)
    QApplication.processEvents()
    assert doc.selected_points == () and doc.selected_ids == (chosen,)   # the points went, the curve stays
    QTest.keyClick(window.plotter, Qt.Key.Key_D,
                   Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier)
    QApplication.processEvents()
    assert doc.selected_id == chosen and set(doc.selected_points) == set(points)


def test_file_new_forgets_the_earlier_selection(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    beyond_double_click(qtbot)
    escape_on_view(window)
    assert window.table.action("edit.select_previous").isEnabled()
    window.table.action("file.new").trigger()
    QApplication.processEvents()
    assert not window.table.action("edit.select_previous").isEnabled()
