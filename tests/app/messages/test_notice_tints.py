"""A confirmation and a refusal in the status line have tints of their own (green, red), told
apart at a glance; before, a confirmation was yellow, close to the refusal's pink."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from app.messages import CONFIRMATION_COLOUR, REFUSAL_COLOUR
from tests.app.conftest import notice

pytestmark = pytest.mark.gui


def _tint(window) -> tuple[int, int, int]:  # type: ignore[no-untyped-def]
    label = window.messages.notice
    image = label.grab().toImage()
    colour = image.pixelColor(3, image.height() // 2)
    return colour.red(), colour.green(), colour.blue()


def test_confirmation_is_green_and_refusal_red(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_C, Qt.KeyboardModifier.ControlModifier)
    assert notice(window).startswith("Copied")
    assert window.messages.notice.kind == "confirmation"
    r, g, b = _tint(window)
    assert g > r and g > b                               # green
    QApplication.clipboard().setText("not a design, not points")
    QTest.keyClick(window.plotter, Qt.Key.Key_V, Qt.KeyboardModifier.ControlModifier)
    assert notice(window).startswith("Paste refused")
    assert window.messages.notice.kind == "refusal"
    r, g, b = _tint(window)
    assert r > g and r > b                               # red
    assert CONFIRMATION_COLOUR != REFUSAL_COLOUR
