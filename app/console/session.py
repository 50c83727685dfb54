"""The :mod:`knotwork` verbs on the editor's open document: every change is pushed as the
editor's own undo command (one undo step each; ``knotwork.step`` is a macro), so the view, the
panels and the history follow as they do for a menu command, and each command carries the line
that made it (``command.python``) for the echo."""
from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

from PyQt6.QtGui import QUndoStack

from app.model.commands import AddObject, RemoveObject, ReplaceObject
from app.model.document import Document
from core.design.model import Design, DesignObject
from knotwork.lines import call
from knotwork.session import HistoryError


class DocumentSession:
    def __init__(self, doc: Document, undo: QUndoStack) -> None:
        self.doc, self.undo_stack = doc, undo
        self._depth = 0

    @property
    def tolerance(self) -> float:
        return self.doc.tolerance

    @tolerance.setter
    def tolerance(self, value: float) -> None:
        self.doc.tolerance = float(value)

    def design(self) -> Design:
        return self.doc.design()

    def _id(self, index: int) -> int:
        return self.doc.ids()[index]

    def replace(self, index: int, obj: DesignObject, text: str, line: str) -> None:
        object_id = self._id(index)
        command = ReplaceObject(self.doc, object_id, self.doc.object(object_id), obj, text)
        command.python = line
        self.undo_stack.push(command)

    def insert(self, obj: DesignObject, index: int | None, text: str, line: str) -> None:
        command = AddObject(self.doc, obj, text, index)
        command.python = line
        self.undo_stack.push(command)

    def remove(self, index: int, text: str, line: str) -> None:
        command = RemoveObject(self.doc, self._id(index))
        command.python = line
        self.undo_stack.push(command)

    @contextmanager
    def step(self, text: str) -> Iterator[None]:
        """One macro: one undo step; on an error what was done inside is undone again."""
        self.undo_stack.beginMacro(text)
        self._depth += 1
        try:
            yield
        except BaseException:
            self._depth -= 1
            self.undo_stack.endMacro()
            self.undo_stack.undo()
            raise
        self._depth -= 1
        self.undo_stack.endMacro()

    def mark(self, text: str) -> None:
        from PyQt6.QtGui import QUndoCommand

        command = QUndoCommand(text)
        command.python = call("mark", text)  # type: ignore[attr-defined]
        self.undo_stack.push(command)

    def undo(self, times: int = 1) -> None:
        self._move(times, self.undo_stack.index(), self.undo_stack.undo, "undo")

    def redo(self, times: int = 1) -> None:
        self._move(times, self.undo_stack.count() - self.undo_stack.index(), self.undo_stack.redo, "redo")

    def _move(self, times: int, available: int, move: object, what: str) -> None:
        if isinstance(times, bool) or not isinstance(times, int) or times < 0:
            raise HistoryError(f"times: must be a whole number >= 0, got {times!r}")
        if self._depth:
            raise HistoryError(f"{what}: not inside knotwork.step (the editor's history takes no {what} there)")
        if times > available:
            raise HistoryError(f"{what}: only {available} step(s) to {what}, asked for {times}")
        for _ in range(times):
            move()  # type: ignore[operator]


def apply_result(doc: Document, undo: QUndoStack, result: Design, text: str) -> None:
    """Make the document's objects those of ``result`` (a script's design, run apart) as ONE
    undo step. Objects the script left untouched are the very same values; an object that is
    gone and one that is new under the same name are an edit of that object; the rest are
    deletions and additions in place."""
    kept = {id(obj) for obj in result.objects}
    start = [(i, doc.object(i)) for i in doc.ids()]
    gone = [(i, obj) for i, obj in start if id(obj) not in kept]
    present = {id(obj) for _, obj in start}
    new = [(k, obj) for k, obj in enumerate(result.objects) if id(obj) not in present]
    by_name = {obj.name: i for i, obj in gone}
    renamed = {k: by_name.pop(obj.name) for k, obj in new if obj.name in by_name}
    if not gone and not new:
        return
    undo.beginMacro(text)
    try:
        for i in by_name.values():
            undo.push(RemoveObject(doc, i))
        for k, obj in new:
            if k in renamed:
                object_id = renamed[k]
                undo.push(ReplaceObject(doc, object_id, doc.object(object_id), obj, text))
        for k, obj in new:
            if k not in renamed:
                undo.push(AddObject(doc, obj, text, k))
    finally:
        undo.endMacro()
