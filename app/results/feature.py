"""View › Results (a dock): every answer of Measure, Intersect, Continuity Check, Closest Point
and Evaluate as one line, with full precision, selectable and copyable (Copy All puts every line
on the clipboard), kept until Clear or the end of the session; the status line's notice shows
the same answer for a few seconds only.

Features write through :func:`write`, which finds the panel of their document (one per
window) and, without one (a test context), only notifies."""
from __future__ import annotations

import weakref
from typing import Any

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QFont
from PyQt6.QtWidgets import QApplication, QDockWidget, QHBoxLayout, QPlainTextEdit, QPushButton, QVBoxLayout, QWidget

from app.actions import ALWAYS, ActionSpec
from app.editor import DockSpec, EditorContext, Feature, make_dock

_PANELS: "weakref.WeakKeyDictionary[Any, ResultsPanel]" = weakref.WeakKeyDictionary()


class ResultsPanel(QWidget):
    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.text = QPlainTextEdit()
        self.text.setObjectName("results")
        self.text.setReadOnly(True)
        # wrapped to the panel's width, so a long line (Intersect's crossings) is read whole, not
        # its tail behind a horizontal scroll; a copy still gives each result as one line
        self.text.setLineWrapMode(QPlainTextEdit.LineWrapMode.WidgetWidth)
        self.text.setFont(QFont("monospace"))
        self.text.setToolTip("Results of Measure, Intersect, Continuity Check, Closest Point and Evaluate; "
                             "select lines and Ctrl+C, or Copy All")
        self.copy_button = QPushButton("Copy All")
        self.copy_button.setToolTip("Put every line on the clipboard")
        self.clear_button = QPushButton("Clear")
        self.copy_button.clicked.connect(self.copy_all)
        self.clear_button.clicked.connect(self.text.clear)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(self.copy_button)
        buttons.addWidget(self.clear_button)
        layout = QVBoxLayout(self)
        layout.addWidget(self.text)
        layout.addLayout(buttons)
        self.dock: QDockWidget | None = None

    def lines(self) -> list[str]:
        text = self.text.toPlainText()
        return text.splitlines() if text else []

    def write(self, line: str) -> None:
        self.text.appendPlainText(line)
        self.text.verticalScrollBar().setValue(self.text.verticalScrollBar().maximum())  # type: ignore[union-attr]
        if self.dock is not None:
            self.dock.show()
            self.dock.raise_()                  # in front of the Basis functions it shares a tab with

    def copy_all(self) -> None:
        board = QApplication.clipboard()
        if board is not None:
            board.setText(self.text.toPlainText())


def write(ctx: EditorContext, line: str, notice: str | None = None) -> None:
    """Write ``line`` to the Results panel of ``ctx``'s window and say ``notice`` (default: the
    line) in the status line."""
    panel = _PANELS.get(ctx.doc)
    if panel is not None:
        panel.write(line)
    ctx.notify(line if notice is None else notice)


def build(ctx: EditorContext) -> tuple[Feature, ResultsPanel]:
    panel = ResultsPanel()
    dock = make_dock(ctx.parent, "Results", panel)
    panel.dock = dock
    _PANELS[ctx.doc] = panel
    spec = ActionSpec("view.results", "View", "Resu&lts", None, None,
                      "The Results panel: lines from Measure, Intersect, Continuity Check, Closest Point and "
                      "Evaluate, to select and copy", ALWAYS, section="panels", qaction=dock.toggleViewAction())
    return Feature(actions=[spec], docks=[DockSpec(dock, Qt.DockWidgetArea.BottomDockWidgetArea, hidden=True,
                                                       tab_with="Basis functions")]), panel
