"""The Surface menu's operations have shortcuts: in u Alt + a key, in v the same with Shift
(Alt+R reverses in u, Alt+Shift+R in v; Alt+PgUp / Alt+Shift+PgUp elevate; Alt+K / Alt+Shift+K
insert a knot), and the common constructions and trims one each (Ctrl+L lofts). Pressed on the
focused view; each result is core's own operation on the same surface. The Curve shortcuts stay
as they were, and no surface key is a menu bar mnemonic (Alt+F opens File)."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QKeySequence
from PyQt6.QtTest import QTest

from core.design.io import load_design
from core.ops import elevate_degree, insert_knot, reverse
from tests.app.conftest import EXAMPLES

pytestmark = pytest.mark.gui
KEYS = Qt.KeyboardModifier
ALT, SHIFT, CTRL = KEYS.AltModifier, KEYS.ShiftModifier, KEYS.ControlModifier

#: the Curve menu's shortcuts before the surface got its own (they must not move)
CURVE_KEYS = {"curve.insert_knot": "Ctrl+K", "curve.remove_knot": "Ctrl+Shift+K", "curve.elevate": "Ctrl+Alt+Up",
              "curve.reduce": "Ctrl+Alt+Down", "curve.split": "Ctrl+Shift+X", "curve.bezier": "Ctrl+Alt+B",
              "curve.reverse": "Ctrl+Alt+V", "curve.explode": "Ctrl+Alt+Z", "curve.join": "Ctrl+J",
              "curve.blend": "Ctrl+Shift+L", "curve.rebuild": "Ctrl+Shift+B"}


def with_patch(window):  # type: ignore[no-untyped-def]
    """The window on the bicubic patch (selected), the view focused; its surface."""
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    window.doc.select(window.doc.ids()[0])
    window.plotter.setFocus()
    return window.doc.selected_object().surface


def press(window, key: Qt.Key, modifiers: Qt.KeyboardModifier) -> None:  # type: ignore[no-untyped-def]
    QTest.keyClick(window.plotter, key, modifiers)


def same_surface(a, b) -> None:  # type: ignore[no-untyped-def]
    assert a.degree == b.degree and a.mode == b.mode
    for ka, kb in zip(a.knots, b.knots):
        np.testing.assert_array_equal(ka, kb)
    np.testing.assert_array_equal(a.control_net, b.control_net)
    np.testing.assert_array_equal(a.weights, b.weights)


@pytest.mark.parametrize("axis", [0, 1])
def test_alt_r_reverses_in_u_and_alt_shift_r_in_v(window, axis: int) -> None:  # type: ignore[no-untyped-def]
    before = with_patch(window)
    press(window, Qt.Key.Key_R, ALT | (SHIFT if axis else Qt.KeyboardModifier.NoModifier))
    same_surface(window.doc.selected_object().surface, reverse(before, axis=axis))
    assert window.undo.count() == 1 and window.undo.undoText() == f"Reverse in {'uv'[axis]}"


@pytest.mark.parametrize("axis", [0, 1])
def test_alt_pgup_elevates_the_degree_in_u_and_with_shift_in_v(window, axis: int) -> None:  # type: ignore[no-untyped-def]
    before = with_patch(window)
    press(window, Qt.Key.Key_PageUp, ALT | (SHIFT if axis else Qt.KeyboardModifier.NoModifier))
    after = window.doc.selected_object().surface
    same_surface(after, elevate_degree(before, axis=axis))
    assert after.degree == ((4, 3) if axis == 0 else (3, 4))
    window.undo.undo()
    same_surface(window.doc.selected_object().surface, before)


def test_alt_shift_k_asks_for_a_knot_in_v_and_inserts_it(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from app.operations import operations

    asked: list[str] = []

    def answer(parent, title, direction, value):  # type: ignore[no-untyped-def]
        asked.append(title)
        return 0.25, 1
    monkeypatch.setattr(operations, "ask_knot", answer)
    before = with_patch(window)
    press(window, Qt.Key.Key_K, ALT | SHIFT)
    assert asked == ["Insert Knot in v"]
    same_surface(window.doc.selected_object().surface, insert_knot(before, 0.25, times=1, axis=1))
    press(window, Qt.Key.Key_K, ALT)
    assert asked == ["Insert Knot in v", "Insert Knot in u"]


def test_ctrl_l_opens_the_loft_with_two_curves_selected(window) -> None:  # type: ignore[no-untyped-def]
    window.add_curve()
    window.doc.select_objects(list(window.doc.ids()))
    assert window.table.action("surface.from.loft").isEnabled()
    window.plotter.setFocus()
    press(window, Qt.Key.Key_L, CTRL)
    dialog = window.modelling.dialog
    assert dialog is not None and dialog.isVisible() and dialog.windowTitle().startswith("Loft")
    dialog.reject()


def test_the_curve_keys_stay_and_no_surface_key_is_a_menu_mnemonic(window) -> None:  # type: ignore[no-untyped-def]
    assert {i: window.table.action(i).shortcut().toString() for i in CURVE_KEYS} == CURVE_KEYS
    surface = {s.id: window.table.action(s.id).shortcut().toString() for s in window.table.specs
               if s.id.startswith("surface.") and not window.table.action(s.id).shortcut().isEmpty()}
    for op in ("insert_knot", "remove_knot", "elevate", "reduce", "split", "bezier", "reverse"):
        u, v = surface[f"surface.{op}.u"], surface[f"surface.{op}.v"]
        assert v == u.replace("Alt+", "Alt+Shift+"), (op, u, v)          # Shift for v
    bar = window.menuBar()
    mnemonics = {QKeySequence.mnemonic(a.text()).toString() for a in bar.actions()}
    assert mnemonics >= {"Alt+F", "Alt+S", "Alt+V"}
    assert not mnemonics & set(surface.values()), mnemonics & set(surface.values())
    page = window.table.keys_page()
    assert all(QKeySequence(k).toString() in page for k in surface.values())


def test_alt_down_in_a_focused_combo_box_is_left_to_the_combo_box(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Alt+Down opens a focused combo box's list (Qt's convention): no surface shortcut takes it."""
    from PyQt6.QtWidgets import QComboBox

    before = with_patch(window)
    combo = next(c for c in window.findChildren(QComboBox) if c.isVisible())
    combo.setFocus()
    qtbot.waitUntil(combo.hasFocus)
    QTest.keyClick(combo, Qt.Key.Key_Down, ALT)
    qtbot.waitUntil(combo.view().isVisible)
    combo.hidePopup()
    same_surface(window.doc.selected_object().surface, before)
    assert window.undo.count() == 0
