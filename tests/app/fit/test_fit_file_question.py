"""Curve › Fit Points from File… asks with what the file's own points allow: 7 points with
"approximate with 8 control points" are said to interpolate (8 asked, 7 allowed), parameters in
words; after the fit the data points are marked in the view until another object is chosen."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QApplication, QMessageBox

from tests.app.conftest import notice, save_grab

pytestmark = pytest.mark.gui


def _answer_fit(questions: list[str]) -> QTimer:
    def answer() -> None:
        for widget in QApplication.topLevelWidgets():
            if isinstance(widget, QMessageBox) and widget.isVisible():
                questions.append(widget.text())
                for button in widget.buttons():
                    if button.text() == "Fit":
                        button.click()
    timer = QTimer()
    timer.timeout.connect(answer)
    timer.start(30)
    return timer


def test_the_question_states_what_seven_points_allow_and_the_points_are_shown(window, qtbot, monkeypatch,
                                                                             tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    points = np.array([[0, 0], [1, 2], [2, -1], [3, 1.5], [4, 0], [5, 2], [6, 1]], float)
    path = tmp_path / "seven.txt"
    path.write_text("\n".join(f"{x} {y}" for x, y in points))
    panel = window.fit_tool.panel
    panel.approximate.setChecked(True)            # the dock's default count is 8 control points
    assert panel.control_count.value() == 8
    monkeypatch.setattr("app.fit.fit_file.QFileDialog.getOpenFileName", lambda *a, **k: (str(path), ""))
    questions: list[str] = []
    timer = _answer_fit(questions)
    window.table.action("curve.fit_file").trigger()
    qtbot.waitUntil(lambda: window.fit_tool.file_fit.job is None and bool(questions), timeout=20000)
    qtbot.waitUntil(lambda: notice(window).startswith("Fitted seven"), timeout=20000)
    timer.stop()
    question = questions[0]
    assert "7 points" in question and "through every point" in question
    assert "8 control points asked" in question and "chord-length" in question
    assert "chord_length" not in question and "approximating with 8" not in question
    curve = window.doc.selected_object().curve
    assert curve.control_points.shape[0] == 7                   # what the question said: interpolation
    sketch = window.fit_tool.file_fit.show_data.__self__.sketch   # the marks of the data points
    actor = sketch.actors["data"]
    assert actor.GetVisibility()
    np.testing.assert_array_equal(np.asarray(actor.GetMapper().GetInput().GetPoints().GetData())[:, :2], points)
    save_grab(window, "fit-file-data-points")
    window.doc.select_objects([window.doc.ids()[0]])
    assert not actor.GetVisibility()
