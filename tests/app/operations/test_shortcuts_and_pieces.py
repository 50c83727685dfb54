"""The Curve menu's operations have shortcuts (Ctrl+Alt+V reverses, Ctrl+Shift+B rebuilds,
Ctrl+K inserts a knot...), pressed on the view; Split's halves get two colours; Duplicate of a
copy is "NAME copy 2", never "NAME copy copy"."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QKeySequence
from PyQt6.QtTest import QTest

from core.ops import reverse

pytestmark = pytest.mark.gui


def test_curve_operations_have_distinct_shortcuts(window) -> None:  # type: ignore[no-untyped-def]
    ids = ["curve.insert_knot", "curve.remove_knot", "curve.elevate", "curve.reduce", "curve.split",
           "curve.bezier", "curve.reverse", "curve.explode", "curve.join", "curve.blend", "curve.rebuild"]
    keys = [window.table.action(i).shortcut().toString() for i in ids]
    assert all(keys) and len(set(keys)) == len(keys), keys
    every = [a.shortcut().toString() for a in window.table.actions.values() if not a.shortcut().isEmpty()]
    assert len(every) == len(set(every))                        # no shortcut serves two actions


def test_ctrl_alt_v_on_the_view_reverses_the_curve(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    before = window.doc.object(object_id).curve
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_V,
                   Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.AltModifier)
    after = window.doc.object(object_id).curve
    t = np.linspace(0, 1, 11)
    np.testing.assert_allclose(after.evaluate(t), reverse(before).evaluate(t), atol=1e-15)
    assert window.undo.count() == 1


def test_ctrl_shift_b_opens_rebuild(window) -> None:  # type: ignore[no-untyped-def]
    window.doc.select(window.doc.ids()[0])
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_B,
                   Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier)
    assert window.rebuild.dialog is not None and window.rebuild.dialog.isVisible()
    window.rebuild.dialog.reject()
    assert QKeySequence("Ctrl+Shift+B").toString() in window.table.keys_page()


def test_split_halves_have_two_colours_and_copies_do_not_pile_up(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    window.operations.split(0, 0.5)
    first, second = (window.doc.object(i) for i in window.doc.ids())
    assert first.display.color != second.display.color
    window.doc.select(window.doc.ids()[0])
    name = window.doc.selected_object().name
    duplicate = window.table.action("edit.duplicate")
    duplicate.trigger()
    assert window.doc.selected_object().name == f"{name} copy"
    duplicate.trigger()                                          # a copy of the copy
    assert window.doc.selected_object().name == f"{name} copy 2"
