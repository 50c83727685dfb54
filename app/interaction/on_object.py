"""The drag of a point ON an object, written once for the curve drag and the
surface drag (each a tool of its own file; this base is none): ``find`` says what is under the
cursor, ``solve`` moves the geometry so that its point at the grabbed parameters reaches a
target, ``support_of`` names the control points that move.

The press selects the object and grabs the point at its parameters; each move solves again
from the object as it was at the press, so the change stays the minimal one for the whole
gesture, and marks the control points that move. The release pushes one undo step; Escape
puts the object back. With ``keep_ends`` (on by default: Edit › Keep Ends When Dragging) a
curve's ends and a surface's corners stay where they are.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from core.design.model import DesignObject
from core.errors import SplineError
from core.geometry.points import pad3

from .tool import Tool, ToolContext, ViewEvent

SUPPORT = "curve-drag-support"
ANCHOR = "curve-drag-anchor"


@dataclass
class OnGrab:
    """One drag of a point on an object: its parameters (``(t,)`` or ``(u, v)``), the object as
    it was at the press and the point there."""

    object_id: int
    params: tuple[float, ...]
    start_obj: DesignObject
    anchor: np.ndarray          # the object's point at the press (3-D)
    moved: bool = False

    @property
    def t(self) -> float:
        return self.params[0]


def point_at(obj: DesignObject, params: tuple[float, ...]) -> np.ndarray:
    """The object's point (3-D) at ``(t,)`` or ``(u, v)``."""
    geometry: Any = obj.geometry
    if len(params) == 1:
        return pad3(geometry.evaluate([params[0]])[0])
    return np.asarray(geometry.evaluate([params[0]], [params[1]])[0, 0], float)


class OnObjectDrag(Tool):
    """A drag of a point ON an object; subclasses say how to find, solve and describe it."""

    def __init__(self, ctx: ToolContext) -> None:
        self.ctx = ctx
        self.sketch = ctx.sketch()
        self.grab: OnGrab | None = None
        self.keep_ends = True

    @property
    def active(self) -> bool:
        return self.grab is not None

    def find(self, x: float, y: float) -> tuple[int, tuple[float, ...]] | None:
        raise NotImplementedError

    def solve(self, geometry: Any, params: tuple[float, ...], target: np.ndarray) -> Any:
        raise NotImplementedError

    def support_of(self, geometry: Any, params: tuple[float, ...]) -> np.ndarray:
        """Flat indices of the control points a drag at ``params`` moves."""
        raise NotImplementedError

    def describe(self, params: tuple[float, ...]) -> str:
        raise NotImplementedError

    def objects(self) -> list[tuple[int, DesignObject]]:
        doc = self.ctx.doc
        return [(i, doc.object(i)) for i in doc.ids()]

    def press(self, ev: ViewEvent) -> bool:
        """Start a drag when the press (no Shift, no Ctrl) is on an object; it becomes the
        current object."""
        if ev.shift or ev.ctrl:
            return False
        hit = self.find(ev.x, ev.y)
        if hit is None:
            return False
        object_id, params = hit
        obj = self.ctx.doc.object(object_id)
        self.ctx.doc.select(object_id)
        anchor = point_at(obj, params)
        self.grab = OnGrab(object_id, params, obj, anchor)
        self._show_support(obj, params, anchor)
        self.ctx.quality.begin_interaction()
        return True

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
        geometry: Any = grab.start_obj.geometry
        try:
            new = grab.start_obj.with_geometry(self.solve(geometry, grab.params, target))
        except SplineError as exc:
            self.ctx.notify(str(exc))
            return
        grab.moved = self.ctx.doc.set_object(grab.object_id, new) or grab.moved
        self._show_support(new, grab.params, target)

    def _show_support(self, obj: DesignObject, params: tuple[float, ...], at: np.ndarray) -> None:
        support = self.support_of(obj.geometry, params)
        self.sketch.points(SUPPORT, obj.points3d()[support], color="#ff8c00", point_size=16,
                           render_points_as_spheres=True)
        self.sketch.points(ANCHOR, pad3(np.atleast_2d(at)), color="#e8175d", point_size=12,
                           render_points_as_spheres=True)

    def support(self) -> np.ndarray:
        """The flat indices of the control points the current drag moves (empty when none)."""
        grab = self.grab
        return np.zeros(0, int) if grab is None else self.support_of(grab.start_obj.geometry, grab.params)

    def _end(self) -> OnGrab | None:
        grab, self.grab = self.grab, None
        self.sketch.points(SUPPORT, None)
        self.sketch.points(ANCHOR, None)
        self.ctx.quality.end_interaction(at_once=True)
        return grab

    def release(self, ev: ViewEvent) -> None:
        grab = self._end()
        if grab is None or not grab.moved:
            return
        self.ctx.commit_preview(grab.object_id, grab.start_obj, self.describe(grab.params))

    def cancel(self) -> bool:
        grab = self._end()
        if grab is None:
            return False
        self.ctx.doc.set_object(grab.object_id, grab.start_obj)
        return True
