"""Undo and redo belong to the document wherever the keyboard focus is.

A focused spin box or line edit claims Ctrl+Z for its own text undo (through Qt's
``ShortcutOverride``); its undo then re-commits an old value as a *new* command and the redo
history is lost. This application-wide filter refuses that claim for the window's undo / redo
keys, so the Edit menu's actions run instead.
"""
from __future__ import annotations

from PyQt6.QtCore import QCoreApplication, QEvent, QObject
from PyQt6.QtGui import QKeyEvent, QKeySequence
from PyQt6.QtWidgets import QApplication, QWidget


class DocumentShortcuts(QObject):
    """Install with :meth:`install`; ``sequences`` are the keys that must reach the window."""

    def __init__(self, window: QWidget, sequences: list[QKeySequence]) -> None:
        super().__init__(window)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.window = window
        self.sequences = [s for s in sequences if not s.isEmpty()]

    def install(self) -> None:
        app: QCoreApplication | None = QApplication.instance()
        if app is not None:
            app.installEventFilter(self)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type the filter as Self

    def claims(self, event: QKeyEvent) -> bool:
        combo = QKeySequence(event.keyCombination())
        return any(combo.matches(s) == QKeySequence.SequenceMatch.ExactMatch for s in self.sequences)

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if event is not None and event.type() == QEvent.Type.ShortcutOverride and isinstance(watched, QWidget) \
                and watched.window() is self.window and isinstance(event, QKeyEvent) and self.claims(event):
            event.ignore()            # not the field's: the shortcut map delivers it to the QAction
            return True
        return False
