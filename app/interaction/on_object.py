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
from core.geometry.points import pad3

from .object_grab import Grab, ObjectGrabDrag
from .tool import ToolContext, ViewEvent

SUPPORT = "curve-drag-support"
ANCHOR = "curve-drag-anchor"


@dataclass
class OnGrab(Grab):
    """One drag of a point on an object: its parameters (``(t,)`` or ``(u, v)``) besides the
    object as it was at the press and the point there."""

    params: tuple[float, ...] = ()

    @property
    def t(self) -> float:
        return self.params[0]


def point_at(obj: DesignObject, params: tuple[float, ...]) -> np.ndarray:
    """The object's point (3-D) at ``(t,)`` or ``(u, v)``."""
    geometry: Any = obj.geometry
    if len(params) == 1:
        return pad3(geometry.evaluate([params[0]])[0])
    return np.asarray(geometry.evaluate([params[0]], [params[1]])[0, 0], float)


class OnObjectDrag(ObjectGrabDrag):
    """A drag of a point ON an object; subclasses say how to find, solve and describe it."""

    grab: OnGrab | None

    def __init__(self, ctx: ToolContext) -> None:
        super().__init__(ctx)
        self.keep_ends = True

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
        self.begin(OnGrab(object_id, obj, point_at(obj, params), params=params))
        return True

    def reshaped(self, grab: Grab, target: np.ndarray) -> DesignObject:
        params = self._params(grab)
        return grab.start_obj.with_geometry(self.solve(grab.start_obj.geometry, params, target))

    def mark(self, obj: DesignObject, at: np.ndarray) -> None:
        grab = self.grab
        assert grab is not None
        support = self.support_of(obj.geometry, grab.params)
        self.sketch.points(SUPPORT, obj.points3d()[support], color="#ff8c00", point_size=16,
                           render_points_as_spheres=True)
        self.sketch.points(ANCHOR, pad3(np.atleast_2d(at)), color="#e8175d", point_size=12,
                           render_points_as_spheres=True)

    def unmark(self) -> None:
        self.sketch.points(SUPPORT, None)
        self.sketch.points(ANCHOR, None)

    def step_text(self, grab: Grab) -> str:
        return self.describe(self._params(grab))

    @staticmethod
    def _params(grab: Grab) -> tuple[float, ...]:
        assert isinstance(grab, OnGrab)
        return grab.params

    def support(self) -> np.ndarray:
        """The flat indices of the control points the current drag moves (empty when none)."""
        grab = self.grab
        return np.zeros(0, int) if grab is None else self.support_of(grab.start_obj.geometry, grab.params)
