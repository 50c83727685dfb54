"""What Select All, Select None and Invert Selection do to the document's selection.

* **Select All** (Ctrl+A): every control point of the current object; when there is no current
  object, or all its points are selected already (Ctrl+A twice), every object of the design.
* **Select None** (Esc): nothing selected, neither points nor objects.
* **Invert Selection** (Ctrl+Shift+I): with points of the current object selected, its other
  points instead; otherwise the objects that were not selected instead.

None of these is undoable (the selection is not part of the design).
"""
from __future__ import annotations

from typing import Any, Callable

from app.model.document import Document


def all_keys(obj: Any) -> tuple[Any, ...]:
    """Every control point key of an object, in storage order."""
    return tuple(obj.key_of(flat) for flat in range(len(obj.points3d())))


class SelectionControl:
    def __init__(self, doc: Document, notify: Callable[[str], None]) -> None:
        self.doc, self.notify = doc, notify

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
        self.doc.select_objects(())
        self.notify("Nothing selected")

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
