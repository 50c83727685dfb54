"""The editor's actions are one declared table: every action has a tooltip naming its
shortcut, no two actions share a shortcut, the menus grey out what cannot run, and every action
triggered from its menu, in every state a user meets, raises nothing and leaves the document and
the scene in agreement."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QCheckBox

from app.actions import key_sequences, shown_keys
from core import BSplineSurface
from core.design.io import load_design
from core.design.model import Design, SurfaceObject
from tests.app.conftest import EXAMPLES, all_menu_actions, assert_agree, close_modals


def _grid() -> SurfaceObject:
    u, v = np.meshgrid(np.arange(4.0), np.arange(5.0), indexing="ij")
    return SurfaceObject("grid", BSplineSurface(np.stack([u, v, 0.2 * u * v], axis=-1), 3))


STATES = {
    "no object": lambda window: window.load_design(Design(())),
    "a curve": lambda window: window.load_design(load_design(EXAMPLES / "seven-point-cubic.json")),
    "a surface": lambda window: window.load_design(Design((_grid(),))),
    "a selected point": lambda window: (window.load_design(load_design(EXAMPLES / "seven-point-cubic.json")),
                                        window.doc.select(window.doc.ids()[0], 2)),
}


def test_every_action_has_a_tooltip_that_names_its_shortcut(window) -> None:  # type: ignore[no-untyped-def]
    for spec in window.table.specs:
        action = window.table.action(spec.id)
        tip = action.toolTip()
        assert tip and tip != spec.plain_text or spec.tip == "", spec.id
        assert spec.tip, f"{spec.id} declares no tooltip"
        keys = shown_keys(spec)
        if keys:
            assert tip.endswith(f"({keys})"), (spec.id, tip)


def test_no_two_actions_share_a_shortcut(window) -> None:  # type: ignore[no-untyped-def]
    seen: dict[str, str] = {}
    for spec in window.table.specs:
        for key in key_sequences(spec):
            text = key.toString()
            assert text not in seen, f"{text} is both {seen[text]} and {spec.id}"
            seen[text] = spec.id
    # and no action made outside the table (a panel's own) takes one of them
    for action in window.findChildren(type(window.table.action("file.new"))):
        if action.objectName() in {s.id for s in window.table.specs}:
            continue
        for key in action.shortcuts():
            assert key.toString() not in seen or key.isEmpty(), (action.text(), key.toString())


def test_the_keys_page_lists_every_shortcut(window) -> None:  # type: ignore[no-untyped-def]
    page = window.table.keys_page()
    for spec in window.table.specs:
        if shown_keys(spec):
            assert spec.plain_text.replace("&", "&amp;") in page, spec.id


@pytest.mark.parametrize("state", list(STATES))
def test_every_action_from_its_menu_agrees_with_its_rule_and_raises_nothing(window, qtbot, state: str) -> None:  # type: ignore[no-untyped-def]
    rules = {window.table.action(s.id): s.enabled_when for s in window.table.specs}
    timer = close_modals(qtbot)
    try:
        for action in all_menu_actions(window):
            if action.objectName() == "file.quit" or action not in rules:
                continue                                    # Quit closes the window; Open Recent's files
            STATES[state](window)
            window.undo.clear()
            rule = rules[action]
            if rule is not None:
                assert action.isEnabled() == rule.test(window.doc), (state, action.objectName())
            action.trigger()                                # a disabled action does nothing
            qtbot.wait(5)
            if action.isCheckable() and action.isChecked():
                action.trigger()                            # switch a mode or overlay off again
            assert_agree(window)
            while window.undo.canUndo():
                window.undo.undo()
                assert_agree(window)
    finally:
        timer.stop()
        for widget in QApplication.topLevelWidgets():        # the gallery, the keys page
            if widget is not window and widget.isVisible():
                widget.close()


def test_the_surface_menu_keeps_its_mnemonics_apart(window) -> None:  # type: ignore[no-untyped-def]
    """In each menu (and submenu) every mnemonic letter is used once."""
    for path, menu in window.table.menus.items():
        letters = [a.text().split("&")[1][0].lower() for a in menu.actions() if "&" in a.text()]
        assert len(letters) == len(set(letters)), (path, letters)


def test_ticking_convex_hull_evaluates_no_sample(window, qtbot, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Named document signals: a display toggle restyles the view and re-evaluates nothing."""
    from core.geometry.cache import CurveSampler

    calls: list[str] = []
    for name in ("evaluate", "update", "__init__"):
        original = getattr(CurveSampler, name)
        monkeypatch.setattr(CurveSampler, name, lambda self, *a, _o=original, _n=name, **k: (calls.append(_n),
                                                                                            _o(self, *a, **k))[1])
    from PyQt6.QtWidgets import QScrollArea

    box = next(b for b in window.curve_properties.findChildren(QCheckBox) if b.text() == "Convex hull")
    assert not box.isChecked()
    scroll = window.properties_dock.findChild(QScrollArea)
    if scroll is not None:
        scroll.ensureWidgetVisible(box)                   # scrolled to, as a user scrolls the panel
    from PyQt6.QtCore import QPoint

    # the user's path: a click on the box itself (a check box takes clicks on its box and label only)
    QTest.mouseClick(box, Qt.MouseButton.LeftButton, pos=QPoint(8, box.height() // 2))
    view = window.scene.views[window.doc.selected_id]
    assert window.doc.selected_object().display.show_hull and view.actors["hull"].GetVisibility()
    assert calls == []
    window.undo.undo()
    assert not view.actors["hull"].GetVisibility() and calls == []


def test_a_new_document_starts_with_no_overlay_and_a_fresh_comb_scale(window) -> None:  # type: ignore[no-untyped-def]
    """Overlays and the comb's scale do not carry over between documents."""
    ui = window.overlay_ui
    ui.actions["comb"].trigger()
    ui.overlays.comb.set_scale(123.0)
    window.table.action("file.new").trigger()
    assert not ui.actions["comb"].isChecked() and not ui.overlays.comb.actors
    ui.actions["comb"].trigger()
    assert ui.overlays.comb.scale != 123.0                 # fitted to the new curve


def test_f1_opens_the_keys_page_built_from_the_table(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """F1 on the focused window opens Mouse and Keys, whose table names the view shortcuts."""
    from PyQt6.QtWidgets import QTextBrowser

    window.plotter.setFocus()
    QTest.keyClick(window, Qt.Key.Key_F1)
    qtbot.waitUntil(lambda: any(w.windowTitle() == "Mouse and Keys" and w.isVisible()
                                for w in QApplication.topLevelWidgets()))
    page = next(w for w in QApplication.topLevelWidgets() if w.windowTitle() == "Mouse and Keys")
    text = page.findChild(QTextBrowser).toPlainText()
    assert "Ctrl+2" in text and "View › Top" in text and "Curve › Set Tolerance" not in text  # no shortcut
    page.close()
