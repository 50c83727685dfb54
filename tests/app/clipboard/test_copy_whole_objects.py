"""Ctrl+A, Ctrl+C, Ctrl+V with every point of a curve selected copies the curve itself (a second
object), not its points onto the same curve; the notices count in words ("1 object", "Cut")."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest

from tests.app.conftest import notice

pytestmark = pytest.mark.gui
CTRL = Qt.KeyboardModifier.ControlModifier


def _keys(window, key) -> None:  # type: ignore[no-untyped-def]
    window.activateWindow()
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, key, CTRL)


def test_select_all_copy_paste_makes_a_second_curve(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    original = window.doc.object(object_id)
    window.doc.select(object_id)
    _keys(window, Qt.Key.Key_A)
    assert len(window.doc.selected_points) == original.points3d().shape[0]
    _keys(window, Qt.Key.Key_C)
    assert notice(window) == f"Copied {original.name}"
    _keys(window, Qt.Key.Key_V)
    ids = window.doc.ids()
    assert len(ids) == 2
    assert window.doc.object(object_id) == original                      # the curve is not doubled back
    pasted = window.doc.object(ids[1])
    assert pasted.geometry == original.geometry and pasted.name != original.name
    assert notice(window) == f"Pasted {pasted.name}"
    assert window.undo.count() == 1


def test_cut_says_cut_and_some_points_still_copy_as_points(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select_points(object_id, (1,))
    _keys(window, Qt.Key.Key_C)
    assert notice(window) == "Copied 1 point"
    window.doc.select(object_id)
    _keys(window, Qt.Key.Key_A)
    _keys(window, Qt.Key.Key_X)
    assert notice(window).startswith("Cut ")
    assert window.doc.ids() == []
    window.undo.undo()
    assert len(window.doc.ids()) == 1


def test_select_all_with_one_object_says_so_in_words(window) -> None:  # type: ignore[no-untyped-def]
    window.doc.select_objects(())
    window.table.action("edit.select_all").trigger()
    assert notice(window) == "seed cubic selected (the only object)"
