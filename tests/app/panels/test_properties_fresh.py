"""Choosing another object shows its Properties from the top with no knot row selected (the
scroll position and the selected knot row had carried over between objects and documents)."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest

from core.design.io import load_design
from tests.app.conftest import EXAMPLES

pytestmark = pytest.mark.gui


def test_another_object_starts_at_the_top_without_a_knot_row(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "degrees-1-2-3.json"))
    first, second = window.doc.ids()[:2]
    window.doc.select(first)
    panel = window.properties
    qtbot.waitUntil(lambda: panel.verticalScrollBar().maximum() > 0)
    panel.verticalScrollBar().setValue(panel.verticalScrollBar().maximum())
    knots = window.curve_properties.knot_table
    knots.selectRow(1)
    assert knots.selectedItems()
    objects = window.objects_panel.list                      # a click on the second object in Objects
    rect = objects.visualItemRect(objects.item(1))
    QTest.mouseClick(objects.viewport(), Qt.MouseButton.LeftButton, pos=rect.center())
    qtbot.waitUntil(lambda: window.doc.selected_id == second)
    assert panel.verticalScrollBar().value() == panel.verticalScrollBar().minimum()
    assert not knots.selectedItems()
