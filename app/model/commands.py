"""Undo commands: the only way the Document changes. Each is tiny and touches only the
document (redo sets the new value, undo the old one). ``python`` is the line of the
:mod:`knotwork` module that redoes a command, where its maker knows it (the console's verbs);
otherwise the echo (``app.console.echo_log``) reads the line off the change itself."""
from __future__ import annotations

from typing import Any

from PyQt6.QtGui import QUndoCommand

from core.design.model import DesignObject

from .document import Document

MERGE_WEIGHT = 1001


class ReplaceObject(QUndoCommand):
    """Replace one object's value (geometry, display or name) — e.g. "Move point 3".

    ``merge_key`` lets successive edits of the same thing (wheel steps on one weight) merge
    into one undo step. (Which points moved, the document works out itself.)
    """

    python: str | None = None

    def __init__(self, doc: Document, object_id: int, old: DesignObject, new: DesignObject, text: str,
                 merge_key: Any = None) -> None:
        super().__init__(text)
        self.doc, self.object_id, self.old, self.new = doc, object_id, old, new
        self.merge_key = merge_key

    def redo(self) -> None:
        self.doc.set_object(self.object_id, self.new)

    def undo(self) -> None:
        self.doc.set_object(self.object_id, self.old)

    def id(self) -> int:
        return MERGE_WEIGHT if self.merge_key is not None else -1

    def mergeWith(self, other: QUndoCommand) -> bool:
        if not isinstance(other, ReplaceObject) or other.merge_key != self.merge_key \
                or other.object_id != self.object_id:
            return False
        self.new = other.new
        return True


class AddObject(QUndoCommand):
    python: str | None = None

    def __init__(self, doc: Document, obj: DesignObject, text: str, index: int | None = None) -> None:
        super().__init__(text)
        self.doc, self.obj, self.index = doc, obj, index
        self.object_id: int | None = None

    def redo(self) -> None:
        self.object_id = self.doc.insert_object(self.obj, self.index, self.object_id)
        self.doc.select(self.object_id, None)

    def undo(self) -> None:
        assert self.object_id is not None
        self.doc.remove_object(self.object_id)


class RemoveObject(QUndoCommand):
    python: str | None = None

    def __init__(self, doc: Document, object_id: int) -> None:
        super().__init__(f"Delete {doc.object(object_id).name}")
        self.doc, self.object_id = doc, object_id
        self.index = doc.index_of(object_id)
        self.obj = doc.object(object_id)

    def redo(self) -> None:
        self.doc.remove_object(self.object_id)

    def undo(self) -> None:
        self.doc.insert_object(self.obj, self.index, self.object_id)
        self.doc.select(self.object_id, None)
