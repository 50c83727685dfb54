"""Helpers shared by the panels: pushing an edit with a clear refusal, blocked-signal updates."""
from __future__ import annotations

from typing import Any, Callable

from PyQt6.QtCore import pyqtSignal
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QCheckBox, QFormLayout, QLabel, QSizePolicy, QWidget

from app.model.commands import ReplaceObject
from app.model.document import Document
from core.design.model import DesignObject, with_display
from core.errors import SplineError

#: lines of text the error label keeps room for, shown or not (a refusal is one to three lines)
ERROR_LINES = 3


class ErrorLabel(QLabel):
    """A red message line directly under the field or table it speaks for; hidden when the last
    edit was accepted. With ``reserve`` its room (``ERROR_LINES`` lines) stays reserved while
    hidden, so a refusal appearing or going away never pushes the tables below it up and down;
    without, it takes room only while it shows. ``shown`` fires when it starts showing a refusal
    (the Properties dock scrolls it into view)."""

    shown = pyqtSignal(arguments=[])

    def __init__(self, parent: QWidget | None = None, reserve: bool = True) -> None:
        super().__init__(parent)
        self.setWordWrap(True)
        self.setStyleSheet("color: #b00020;")
        self.setAlignment(self.alignment() | self.alignment().AlignTop)
        policy = self.sizePolicy()
        if reserve:
            self.setMinimumHeight(ERROR_LINES * self.fontMetrics().lineSpacing() + 2 * self.margin() + 2)
            policy.setRetainSizeWhenHidden(True)
        policy.setVerticalPolicy(QSizePolicy.Policy.Minimum)
        self.setSizePolicy(policy)
        self.setVisible(False)

    def show_error(self, text: str) -> None:
        self.setText(text)
        self.setVisible(bool(text))
        if text:
            self.shown.emit()


class Editor:
    """Applies an edit function to the selected object and pushes one command; a
    :class:`SplineError` is shown in the label of the field it came from (``error``: the label
    under that field, by default the editor's own ``error``) and nothing changes."""

    def __init__(self, doc: Document, undo: QUndoStack, error: ErrorLabel) -> None:
        self.doc, self.undo, self.error = doc, undo, error
        self.labels: list[ErrorLabel] = [error]
        # a refusal stays until the document changes (a later edit, undo, redo); connected before
        # the panels' refreshes, so a notice a refresh raises (a dropped cell edit) is shown after
        for signal in (*doc.edited_signals(), doc.object_added, doc.object_removed, doc.reset):
            signal.connect(lambda *_: self.clear())

    def add_label(self, label: ErrorLabel) -> ErrorLabel:
        """Another field's refusal line, cleared with the others when the document changes."""
        self.labels.append(label)
        return label

    def clear(self) -> None:
        for label in self.labels:
            label.show_error("")

    def shown(self) -> ErrorLabel:
        """The label holding a refusal now (the editor's own when none does)."""
        return next((label for label in self.labels if label.text() and not label.isHidden()), self.error)

    def apply(self, text: str, edit: Callable[[DesignObject], DesignObject], merge_key: Any = None,
              error: ErrorLabel | None = None) -> bool:
        object_id = self.doc.selected_id
        if object_id is None:
            return False
        old = self.doc.object(object_id)
        try:
            new = edit(old)
        except SplineError as exc:
            self.clear()
            (error or self.error).show_error(str(exc))
            return False
        self.clear()
        if new == old:
            return False
        self.undo.push(ReplaceObject(self.doc, object_id, old, new, text, merge_key))
        return True

    def apply_display(self, text: str, error: ErrorLabel | None = None, **changes: Any) -> bool:
        """Change display settings of the selected object (one command)."""
        return self.apply(text, lambda o: with_display(o, **changes), error=error)


def add_display_toggles(form: QFormLayout, editor: "Editor",
                        toggles: tuple[tuple[str, str], ...]) -> dict[str, QCheckBox]:
    """One check box per display flag (field name, label); each toggle is one command."""
    checks: dict[str, QCheckBox] = {}
    for field, label in toggles:
        check = QCheckBox(label)
        check.setToolTip(f"Show or hide the {label.lower()}")
        check.toggled.connect(lambda on, f=field, lab=label: editor.apply_display(
            f"{'Show' if on else 'Hide'} {lab.lower()}", **{f: on}))
        checks[field] = check
        form.addRow(check)
    return checks

