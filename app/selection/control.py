"""What Select All, Select None and Invert Selection do to the document's selection.

* **Select All** (Ctrl+A): every control point of the current object; when there is no current
  object, or all its points are selected already (Ctrl+A twice), every object of the design.
* **Select None** (Esc): nothing selected, neither points nor objects.
* **Invert Selection** (Ctrl+Shift+I): with points of the current object selected, its other
  points instead; otherwise the objects that were not selected instead.
* **Select Previous** (Ctrl+Shift+D, Photoshop's Reselect key; Rhino's SelPrev): the selection
  as it was before it last lost something — Escape, a click on empty space, Select None, a click
  that kept one object of several — whatever took it away; the objects deleted since left out.

None of these is undoable (the selection is not part of the design); Select Previous is how a
selection dropped by one Escape too many comes back, and the notice of every deselect says so.
"""
from __future__ import annotations

from typing import Any, Callable

from app.model.document import Document
from app.model.selection_memory import BRING_BACK, Selection


def all_keys(obj: Any) -> tuple[Any, ...]:
    """Every control point key of an object, in storage order."""
    return tuple(obj.key_of(flat) for flat in range(len(obj.points3d())))


class SelectionControl:
    def __init__(self, doc: Document, notify: Callable[[str], None]) -> None:
        self.doc, self.notify = doc, notify
        self.now = Selection.of(doc)
        #: the selection before it last lost something (Select Previous brings it back)
        self.previous: Selection | None = None
        doc.reset.connect(self._forget)
        doc.selection_changed.connect(self._follow)

    def _forget(self) -> None:
        """Another design: the old ids mean nothing in it."""
        self.previous, self.now = None, Selection.of(self.doc)

    def _follow(self) -> None:
        new = Selection.of(self.doc)
        if new == self.now:
            return
        if not self.now.empty() and self.now.holds(new):
            self.previous = self.now
        self.now = new

    def can_select_previous(self) -> bool:
        return self.previous is not None and any(i in self.doc for i in self.previous.ids)

    def select_previous(self) -> None:
        """Bring back the selection before the last deselect (what still exists of it)."""
        doc, chosen = self.doc, self.previous
        if chosen is None or not self.can_select_previous():
            self.notify("No earlier selection to bring back")
            return
        ids = tuple(i for i in chosen.ids if i in doc)
        current = chosen.current if chosen.current in ids else ids[-1]
        doc.select_objects(ids, current=current)
        if chosen.points and current == chosen.current:
            keys = set(all_keys(doc.object(current)))
            points = tuple(k for k in chosen.points if k in keys)
            if points:
                doc.select_points(current, points, chosen.point if chosen.point in points else None)
        names = doc.object(current).name if len(ids) == 1 else f"{len(ids)} objects"
        count = len(doc.selected_points)
        self.notify(f"{names} selected again" + (f" ({count} point{'' if count == 1 else 's'})" if count else ""))

    def select_all(self) -> None:
        doc = self.doc
        obj = doc.selected_object()
        if obj is not None:
            keys = all_keys(obj)
            if set(keys) != set(doc.selected_points):
                doc.select_points(doc.selected_id, keys, doc.selected_point)
                self.notify(f"All {len(keys)} points of {obj.name} selected")
                return
        doc.select_objects(doc.ids(), current=doc.selected_id)
        count = len(doc.selected_ids)
        only = doc.object(doc.selected_ids[0]).name if count == 1 else ""
        self.notify(f"{only} selected (the only object)" if count == 1 else f"All {count} objects selected")

    def select_none(self) -> None:
        had = not Selection.of(self.doc).empty()
        self.doc.select_objects(())
        self.notify(f"Nothing selected ({BRING_BACK})" if had else "Nothing selected")

    def invert(self) -> None:
        doc = self.doc
        obj = doc.selected_object()
        if obj is not None and doc.selected_points:
            chosen = set(doc.selected_points)
            rest = tuple(k for k in all_keys(obj) if k not in chosen)
            doc.select_points(doc.selected_id, rest)
            self.notify(f"{len(rest)} point{'' if len(rest) == 1 else 's'} of {obj.name} selected")
            return
        chosen_ids = set(doc.selected_ids)
        doc.select_objects([i for i in doc.ids() if i not in chosen_ids])
        count = len(doc.selected_ids)
        self.notify(f"{count} object{'' if count == 1 else 's'} selected")
