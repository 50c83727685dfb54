"""The undo stack that says what each step did: the document before and after it, and the Python
lines its commands carried (``command.python``). The console's echo (``app.console.echo_log``)
turns that into the line of :mod:`knotwork` that makes the same change.

A step is a command pushed outside a macro, or a whole macro (``beginMacro`` … ``endMacro``);
a command Qt merges into the previous one (wheel notches on one weight) updates that step.
Undo and redo — from the menu, a shortcut or the History panel — are reported as ``moved``
(negative: steps undone). The document between steps (a drag's preview) is not a step: the
"before" is the document as the last step, undo, redo or load left it.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from PyQt6.QtCore import QObject, pyqtSignal
from PyQt6.QtGui import QUndoCommand, QUndoStack

from core.design.model import DesignObject

from .document import Document

Snapshot = tuple[tuple[int, DesignObject], ...]


def snapshot(doc: Document) -> Snapshot:
    """The document's objects with their ids, in order (values are immutable: no copy)."""
    return tuple((i, doc.object(i)) for i in doc.ids())


@dataclass
class Step:
    before: Snapshot
    after: Snapshot
    text: str
    #: each command's ``python`` (None: it carried none; "": covered by another command's line)
    hints: list[str | None] = field(default_factory=list)
    tolerance: float = float("inf")


class RecordedUndoStack(QUndoStack):
    #: a new step (a Step), or the last one grown by a merge (the same Step object, updated)
    stepped = pyqtSignal(object, bool, arguments=["step", "merged"])
    #: undo (negative) or redo (positive) by that many steps
    moved = pyqtSignal(int, arguments=["steps"])

    def __init__(self, doc: Document, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.doc = doc
        self._before = snapshot(doc)
        self._index = 0
        self._depth = 0
        self._quiet = False
        self._hints: list[str | None] = []
        self._macro_text = ""
        self._last: Step | None = None
        self.indexChanged.connect(self._index_changed)
        doc.reset.connect(self._forget)

    def push(self, cmd: QUndoCommand | None) -> None:
        hint: Any = getattr(cmd, "python", None)
        if self._depth:
            self._hints.append(hint)
            super().push(cmd)
            return
        index, count = self.index(), self.count()
        text = cmd.text() if cmd is not None else ""         # a merged command is deleted by the push
        self._quiet = True
        try:
            super().push(cmd)
        finally:
            self._quiet = False
        merged = self.index() == index and self.count() == count and self._last is not None
        self._record(text, [hint], merged)

    def beginMacro(self, text: str | None) -> None:
        if self._depth == 0:
            self._hints, self._macro_text = [], text or ""
        self._depth += 1
        super().beginMacro(text)

    def endMacro(self) -> None:
        self._quiet = True
        try:
            super().endMacro()
        finally:
            self._quiet = False
        self._depth -= 1
        if self._depth == 0:
            self._record(self._macro_text, self._hints, False)

    def _record(self, text: str, hints: list[str | None], merged: bool) -> None:
        after = snapshot(self.doc)
        self._index = self.index()
        if merged and self._last is not None:
            self._last.after = after
            self._before = after
            self.stepped.emit(self._last, True)
            return
        step = Step(self._before, after, text, hints, self.doc.tolerance)
        self._before, self._last = after, step
        self.stepped.emit(step, False)

    def _index_changed(self, index: int) -> None:
        if self._quiet or self._depth:
            return
        delta, self._index = index - self._index, index
        self._before, self._last = snapshot(self.doc), None
        if self.count() and delta:
            self.moved.emit(delta)

    def _forget(self) -> None:
        """A new document (New, Open, an example): the next step starts from it."""
        self._before, self._last, self._index = snapshot(self.doc), None, self.index()
