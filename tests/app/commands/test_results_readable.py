"""A long Results line is read whole: Intersect's crossings of a wave and a line (a line of about
130 characters) wrap to the panel's width instead of showing only their tail behind a horizontal
scroll bar; a copy still gives the result as one line. Through Curve › Intersect's action."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtWidgets import QApplication

from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve

pytestmark = pytest.mark.gui


def test_a_long_intersect_line_is_wrapped_into_view(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    wave = BSplineCurve(np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, -1], [5, 2], [6, 0]], float), 3)
    line = BSplineCurve(np.array([[0, 0.5], [6, 0.5]], float), 1)
    window.load_design(Design((CurveObject("wave", wave), CurveObject("line", line))))
    window.doc.select_objects(window.doc.ids())
    window.table.action("curve.intersect").trigger()
    panel = window.results
    qtbot.waitUntil(panel.isVisible)
    QApplication.processEvents()
    [written] = panel.lines()[-1:]
    assert written.count(" at s = ") >= 4                      # several crossings: a long line
    text = panel.text
    assert text.fontMetrics().horizontalAdvance(written) > text.viewport().width()    # longer than the room
    bar = text.horizontalScrollBar()
    assert bar.maximum() == 0                                  # nothing hidden to the side
    panel.copy_all()
    assert QApplication.clipboard().text().splitlines()[-1] == written
