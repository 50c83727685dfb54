"""A refused weight names its range as a person writes it ("1e-8 .. 1e8"), not "1e-08 ..
100000000" (a count of zeros); typed into the focused Weight field, read from the visible line."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest

from app.panels.number_field import bound_text, parse_number

pytestmark = pytest.mark.gui


def test_a_refused_weight_names_its_range_in_short_exponents(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.doc.select(window.doc.selected_id, 2)
    spin = window.curve_properties.weight.spin
    qtbot.waitUntil(spin.isEnabled)
    spin.setFocus()
    spin.selectAll()
    QTest.keyClicks(spin, "-3")
    QTest.keyClick(spin, Qt.Key.Key_Return)
    qtbot.wait(30)
    [shown] = [w for w in window.curve_properties.findChildren(type(window.curve_properties.error))
               if w.isVisible() and w.text()]
    assert f"outside {bound_text(spin.minimum())} .. {bound_text(spin.maximum())}" in shown.text()
    assert "1e-08" not in shown.text() and "00000000" not in shown.text()


@pytest.mark.parametrize("value", [1e-8, 1e8, 2.5e-7, 0.5, 100.0, 12345.5, 1e-300, -1e300, 0.0])
def test_a_bound_reads_back_as_itself(value: float) -> None:
    text = bound_text(value)
    assert parse_number(text) == value and "e+" not in text and "e-0" not in text
