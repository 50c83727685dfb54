"""How the editor talks to the user: a notice in the status line, or a message box for errors
that need reading (the first line shown, the rest under "Show Details").

The notice has a label of its own at the left of the status line, with half of its width and a
tinted background, and stays 8 s (a refusal 12 s); the hovered / selected point's line shares the
rest. ``QStatusBar.showMessage`` is not used: the point line, a permanent widget, took the whole bar
and no message could be seen. Text too long for the room is elided with "…"
and given whole in the tooltip.
"""
from __future__ import annotations

import re

from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtGui import QResizeEvent
from PyQt6.QtWidgets import QLabel, QMainWindow, QMessageBox, QSizePolicy, QWidget

NOTE_MS = 8000
REFUSAL_MS = 12000
#: a refusal's tint (red) and a confirmation's (green): told apart at a glance, as a dialog's
#: error and information icons are
REFUSAL_COLOUR, CONFIRMATION_COLOUR = "#f8d7da", "#d9f2dd"
#: words that make a notice a refusal (tinted red, shown longer)
REFUSAL_WORDS = ("cannot", "refused", "failed", "not ", "needs", "must", "error", "invalid", "select ")
#: a hint in parentheses that names a menu path ("(Edit › Select Previous (Ctrl+Shift+D) brings it
#: back)") says where to go next, not what went wrong: its words do not make a refusal
MENU_HINT = re.compile(r"\((?:[^()]|\([^()]*\))*›(?:[^()]|\([^()]*\))*\)")


def is_refusal(text: str) -> bool:
    """Whether a notice tells of something refused (its words, menu-path hints left out)."""
    said = MENU_HINT.sub("", text).lower()
    return any(word in said for word in REFUSAL_WORDS)


class ElidedLabel(QLabel):
    """A one-line label that elides its text to its width (the full text in the tooltip)."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self._full = ""
        self.setSizePolicy(QSizePolicy.Policy.Ignored, QSizePolicy.Policy.Preferred)
        self.setMinimumWidth(40)

    def set_full_text(self, text: str) -> None:
        self._full = text
        self._elide()

    def full_text(self) -> str:
        return self._full

    def resizeEvent(self, event: QResizeEvent | None) -> None:  # Qt's name
        super().resizeEvent(event)
        self._elide()

    def _elide(self) -> None:
        room = max(0, self.contentsRect().width())
        shown = self.fontMetrics().elidedText(self._full, Qt.TextElideMode.ElideRight, room)
        QLabel.setText(self, shown)
        self.setToolTip(self._full if shown != self._full else "")


class NoticeLabel(ElidedLabel):
    """The status line's notice: shown for a while, then hidden (the point line takes the room)."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("notice")
        self.setContentsMargins(6, 0, 6, 0)
        self.kind = ""                              # "refusal" or "confirmation": which tint it has
        self.timer = QTimer(self)
        self.timer.setSingleShot(True)
        self.timer.timeout.connect(self.clear_notice)
        self.hide()

    def show_notice(self, text: str) -> None:
        refusal = is_refusal(text)
        self.kind = "refusal" if refusal else "confirmation"
        colour = REFUSAL_COLOUR if refusal else CONFIRMATION_COLOUR
        self.setStyleSheet(f"QLabel#notice {{ background: {colour}; color: #1a1a1a; border-radius: 3px; }}")
        self.set_full_text(text)
        self.show()
        self.timer.start(REFUSAL_MS if refusal else NOTE_MS)

    def clear_notice(self) -> None:
        self.set_full_text("")
        self.hide()


def beside_the_view(box: QWidget, owner: QWidget | None) -> None:
    """Place a question at the top right of the window, over the panels, so the 3-D view (and
    the preview it asks about) stays in sight; Qt would centre it on the view."""
    window = owner.window() if owner is not None else None
    if window is None:
        return
    box.adjustSize()
    corner = window.mapToGlobal(window.rect().topRight())
    box.move(corner.x() - box.width() - 16, corner.y() + 60)


class Messages:
    def __init__(self, window: QMainWindow) -> None:
        self.window = window
        self.notice = NoticeLabel()
        bar = window.statusBar()
        assert bar is not None                      # a QMainWindow creates it on first use
        bar.addWidget(self.notice, 1)

    def notify(self, text: str) -> None:
        self.notice.show_notice(text)

    def current(self) -> str:
        """The notice a person can read now ("" when none is shown)."""
        return self.notice.full_text() if self.notice.isVisible() else ""

    def show_error(self, title: str, lines: list[str]) -> None:
        box = QMessageBox(QMessageBox.Icon.Warning, title, lines[0] if lines else title, parent=self.window)
        if len(lines) > 1:
            box.setDetailedText("\n".join(lines))
        box.open()
        self.notify(f"{title}: {lines[0] if lines else ''}")
