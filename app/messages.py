"""How the editor talks to the user: a transient line in the status bar, or a message box
for errors that need reading (the first line shown, the rest under "Show Details")."""
from __future__ import annotations

from PyQt6.QtWidgets import QMainWindow, QMessageBox

NOTE_MS = 6000


class Messages:
    def __init__(self, window: QMainWindow) -> None:
        self.window = window

    def notify(self, text: str) -> None:
        bar = self.window.statusBar()
        assert bar is not None                      # a QMainWindow creates it on first use
        bar.showMessage(text, NOTE_MS)

    def show_error(self, title: str, lines: list[str]) -> None:
        box = QMessageBox(QMessageBox.Icon.Warning, title, lines[0] if lines else title, parent=self.window)
        if len(lines) > 1:
            box.setDetailedText("\n".join(lines))
        box.open()
        self.notify(f"{title}: {lines[0] if lines else ''}")
