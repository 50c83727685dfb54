"""A seeded random user on the editor: clicks, drags (with Shift / Ctrl / X held), the wheel,
keys, undo / redo, menu actions — checking after every gesture that the document and the scene
agree. pytest-qt fails the test if any exception reaches Qt's event loop (the excepthook).
``KNOTWORK_MONKEY_SECONDS`` sets the duration (a short run in the suite; longer by hand)."""
from __future__ import annotations

import os
import random
import time

from PyQt6.QtCore import QPoint, QPointF, Qt
from PyQt6.QtGui import QWheelEvent
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from tests.app.conftest import assert_agree, close_modals, drag

SECONDS = float(os.environ.get("KNOTWORK_MONKEY_SECONDS", "30"))
MODIFIERS = [Qt.KeyboardModifier.NoModifier, Qt.KeyboardModifier.ShiftModifier,
             Qt.KeyboardModifier.ControlModifier]
KEYS = [(Qt.Key.Key_Delete, Qt.KeyboardModifier.NoModifier), (Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier),
        (Qt.Key.Key_Y, Qt.KeyboardModifier.ControlModifier), (Qt.Key.Key_Escape, Qt.KeyboardModifier.NoModifier),
        (Qt.Key.Key_F, Qt.KeyboardModifier.NoModifier), (Qt.Key.Key_3, Qt.KeyboardModifier.NoModifier),
        (Qt.Key.Key_W, Qt.KeyboardModifier.NoModifier)]
SAFE_ACTIONS = ("&Iso", "&Top", "&Front", "&Side", "Fit &All", "&2-D Mode", "&Grid", "&Curve", "Rational &Sphere",
                "&Bézier Patch", "&Elevate Degree", "Re&verse", "Dup&licate Object", "Delete &Point")


def _wheel(widget, pos: QPoint, modifier) -> None:  # type: ignore[no-untyped-def]
    local = QPointF(pos)
    event = QWheelEvent(local, widget.mapToGlobal(local), QPoint(), QPoint(0, random.choice([120, -120])),
                        Qt.MouseButton.NoButton, modifier, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(widget, event)


def test_a_random_user_breaks_nothing(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    rng = random.Random(20261213)
    random.seed(20261213)
    view = window.plotter
    from tests.app.conftest import all_menu_actions

    actions = {a.text(): a for a in all_menu_actions(window)}
    timer = close_modals(qtbot)
    end = time.monotonic() + SECONDS
    steps = 0
    try:
        while time.monotonic() < end:
            w, h = view.width(), view.height()
            here = QPoint(rng.randrange(5, w - 5), rng.randrange(5, h - 5))
            gesture = rng.random()
            if gesture < 0.35:
                there = here + QPoint(rng.randrange(-80, 80), rng.randrange(-80, 80))
                drag(window, here, there, steps=rng.randrange(1, 6), modifier=rng.choice(MODIFIERS))
            elif gesture < 0.55:
                QTest.mouseClick(view, Qt.MouseButton.LeftButton, rng.choice(MODIFIERS), here)
            elif gesture < 0.65:
                _wheel(view, here, rng.choice(MODIFIERS[:2]))
            elif gesture < 0.85:
                key, modifier = rng.choice(KEYS)
                QTest.keyClick(view, key, modifier)
            elif gesture < 0.95:
                name = rng.choice(SAFE_ACTIONS)
                if name in actions and actions[name].isEnabled():
                    actions[name].trigger()
            elif window.undo.canUndo():
                window.undo.undo()
            QApplication.processEvents()
            assert_agree(window)
            steps += 1
    finally:
        timer.stop()
    assert steps > 20
