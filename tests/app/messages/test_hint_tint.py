"""A notice's tint follows what it tells, not the words of the hint after it: the deselect's
notice ends "(Edit › Select Previous (Ctrl+Shift+D) brings it back)", whose "Select " once made it
a refusal, tinted red like a refused command. Escape on the view, as a person presses it; the
tint read from the label's pixels."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from app.messages import is_refusal
from tests.app.conftest import notice

pytestmark = pytest.mark.gui


def _tint(window) -> tuple[int, int, int]:  # type: ignore[no-untyped-def]
    image = window.messages.notice.grab().toImage()
    colour = image.pixelColor(3, image.height() // 2)
    return colour.red(), colour.green(), colour.blue()


def test_the_deselect_notice_is_a_confirmation(window) -> None:  # type: ignore[no-untyped-def]
    assert window.doc.selected_id is not None
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    QApplication.processEvents()
    assert window.doc.selected_id is None
    assert "Select Previous" in notice(window)
    assert window.messages.notice.kind == "confirmation"
    r, g, b = _tint(window)
    assert g > r and g > b                               # green, not the refusal's red


@pytest.mark.parametrize("text", ["Loft needs two curves (Edit › Select All)",
                                  "Paste refused: not a design (Edit › Paste)",
                                  "Select a curve first"])
def test_a_refusal_stays_a_refusal_with_a_hint(text: str) -> None:
    assert is_refusal(text)
