"""The skeleton every drag that reshapes one object by a grabbed point shares (the drag of a
point on a curve or surface, the drag of an edit point): the press keeps the object as it was
and the point grabbed; each move asks the subclass for the object with that point at the
cursor's target, solved again from the object at the press (so the change stays the minimal one
for the whole gesture); the release pushes one undo step; Escape puts the object back.

Subclasses give :meth:`reshaped` (the new object for a target), :meth:`mark` (what the view
shows while the drag runs), :meth:`unmark` and :meth:`step_text` (the undo step's text).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.design.model import DesignObject
from core.errors import SplineError

from .tool import Tool, ToolContext, ViewEvent


@dataclass
class Grab:
    """One drag: the object as it was at the press and the grabbed point there (3-D)."""

    object_id: int
    start_obj: DesignObject
    anchor: np.ndarray
    moved: bool = False


class ObjectGrabDrag(Tool):
    """A drag that reshapes one object so that a grabbed point follows the cursor."""

    def __init__(self, ctx: ToolContext) -> None:
        self.ctx = ctx
        self.sketch = ctx.sketch()
        self.grab: Grab | None = None

    @property
    def active(self) -> bool:
        return self.grab is not None

    # ------------------------------------------------------------------ what subclasses say
    def reshaped(self, grab: Grab, target: np.ndarray) -> DesignObject:
        """The object, from ``grab.start_obj``, with its grabbed point at ``target`` (a
        :class:`SplineError` when it cannot get there)."""
        raise NotImplementedError

    def mark(self, obj: DesignObject, at: np.ndarray) -> None:
        """Show the drag's marks for ``obj`` with the grabbed point at ``at``."""
        raise NotImplementedError

    def unmark(self) -> None:
        raise NotImplementedError

    def step_text(self, grab: Grab) -> str:
        raise NotImplementedError

    # ------------------------------------------------------------------ the gesture
    def begin(self, grab: Grab) -> None:
        """Start the drag ``grab`` (a subclass's press calls this once it found what is under the cursor)."""
        self.grab = grab
        self.mark(grab.start_obj, grab.anchor)
        self.ctx.quality.begin_interaction()

    def target(self, ev: ViewEvent) -> np.ndarray:
        """Where the grabbed point goes for the cursor: the cursor's ray met with the drag plane
        through the press point, then the snaps and the working plane."""
        grab = self.grab
        assert grab is not None
        return self.ctx.drag_target(grab.anchor, grab.start_obj, ev.xy)

    def move(self, ev: ViewEvent) -> None:
        grab = self.grab
        if grab is None:
            return
        target = self.target(ev)
        try:
            new = self.reshaped(grab, target)
        except SplineError as exc:
            self.ctx.notify(str(exc))
            return
        grab.moved = self.ctx.doc.set_object(grab.object_id, new) or grab.moved
        self.mark(new, target)

    def _end(self) -> Grab | None:
        grab, self.grab = self.grab, None
        self.unmark()
        self.ctx.quality.end_interaction(at_once=True)
        return grab

    def release(self, ev: ViewEvent) -> None:
        grab = self._end()
        if grab is None or not grab.moved:
            return
        self.ctx.commit_preview(grab.object_id, grab.start_obj, self.step_text(grab))

    def cancel(self) -> bool:
        grab = self._end()
        if grab is None:
            return False
        self.ctx.doc.set_object(grab.object_id, grab.start_obj)
        return True
