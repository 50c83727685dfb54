"""Clicks and rubber bands that select objects and points.

The rules, as Rhino's: a click (press and release within a few pixels, no camera turn) on a
curve or surface — not on a control point — makes that object the only selected one and the
current one; Shift+click adds the object to the selection or takes it out. A click on empty
space deselects, in two steps: selected points first (their object stays current), then every
object; each step says so in the status line, and the view's highlight shows it.

Shift+drag draws a rectangle that ADDS to the selection:

* with a current object that has control points inside, those points join its selected points;
* with no current object (after Select None), the objects drawn wholly inside the rectangle
  join the selected objects;
* otherwise the visible object with the most control points inside becomes current with them.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from app.model.document import Document
from app.model.selection_memory import BRING_BACK

from .object_pick import geometry_samples, inside_rectangle, pick_object

CLICK_PIXELS = 4.0


class ClickSelect:
    """Selection by clicks and rubber bands in the view of ``renderer()``."""

    def __init__(self, doc: Document, renderer: Callable[[], Any], pick_actors: Callable[[], dict[Any, int]],
                 notify: Callable[[str], None]) -> None:
        self.doc, self.renderer, self.pick_actors, self.notify = doc, renderer, pick_actors, notify

    def click(self, x: float, y: float, shift: bool) -> None:
        doc = self.doc
        objects = [(i, doc.object(i)) for i in doc.ids()]
        hit = pick_object(self.renderer(), objects, x, y)
        if hit is None:
            if not shift:
                self.click_empty()
            return
        if not shift:
            doc.select_objects((hit,))
            self.notify(f"{doc.object(hit).name} selected")
        elif hit in doc.selected_ids:
            doc.select_objects(tuple(i for i in doc.selected_ids if i != hit))
        else:
            doc.select_objects(doc.selected_ids + (hit,), current=hit)

    def click_empty(self) -> None:
        """A click on empty space: the selected points go (their objects stay), else every object."""
        doc = self.doc
        if doc.selected_points:
            count = len(doc.selected_points)
            doc.select_objects(doc.selected_ids, current=doc.selected_id)
            self.notify(f"{count} point{'s' if count != 1 else ''} deselected (click again on empty space "
                        "or press Esc to deselect the object)")
        elif doc.selected_ids:
            count = len(doc.selected_ids)
            doc.select_objects(())
            self.notify(f"Nothing selected ({count} object{'s' if count != 1 else ''} deselected by the click "
                        f"on empty space; {BRING_BACK})")

    def band(self, rect: tuple[float, float, float, float] | None) -> None:
        """Shift+drag ended with the display rectangle ``rect`` (None: it was a Shift+click)."""
        if rect is None:
            return
        doc, renderer = self.doc, self.renderer()
        inside: dict[int, list[Any]] = {}
        for object_id in self.pick_actors().values():
            obj = doc.object(object_id)
            keys = [obj.key_of(int(f)) for f in np.flatnonzero(inside_rectangle(renderer, obj.points3d(), rect))]
            if keys:
                inside[object_id] = keys
        current = doc.selected_id
        if current is not None and current in inside:
            doc.select_points(current, doc.selected_points + tuple(inside[current]), doc.selected_point)
            self.notify(f"{len(doc.selected_points)} points selected")
            return
        if current is None:
            whole = [i for i in doc.ids() if doc.object(i).display.visible
                     and bool(np.all(inside_rectangle(renderer, geometry_samples(doc.object(i)), rect)))]
            if whole:
                doc.select_objects(doc.selected_ids + tuple(whole))
                self.notify(f"{len(doc.selected_ids)} objects selected")
                return
        if not inside:
            self.notify("No control points inside the rectangle")
            return
        best = max(inside, key=lambda i: len(inside[i]))
        doc.select_points(best, inside[best])
        self.notify(f"{len(inside[best])} points selected")
