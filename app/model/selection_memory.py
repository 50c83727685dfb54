"""A selection of the document as a value, to keep and bring back (Edit › Select Previous,
:mod:`app.selection.control`), and the words every deselect's notice ends with."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .document import Document

#: what the notice of a deselect adds: how to get the selection back
BRING_BACK = "Edit › Select Previous (Ctrl+Shift+D) brings it back"


@dataclass(frozen=True)
class Selection:
    """A selection of the document: its objects (the current one last) and the current object's points."""

    ids: tuple[int, ...]
    current: int | None
    points: tuple[Any, ...]
    point: Any

    @classmethod
    def of(cls, doc: Document) -> "Selection":
        return cls(tuple(doc.selected_ids), doc.selected_id, tuple(doc.selected_points), doc.selected_point)

    def empty(self) -> bool:
        return not self.ids and self.current is None

    def holds(self, other: "Selection") -> bool:
        """Whether ``other`` is part of this selection, and smaller."""
        if self == other or not set(other.ids) <= set(self.ids):
            return False
        if other.current == self.current and self.current is not None:
            return set(other.points) <= set(self.points)
        return not other.points
