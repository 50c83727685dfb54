"""Dragging control points (:mod:`app.interaction.point_grab` says where they go): a press on a
control point drags it and every other selected point of its object by the same offset, each
move a document preview, the release one undo step. Shift+wheel over a point changes its weight;
between gestures the point under the cursor is marked (the hover)."""
from __future__ import annotations

import time
from typing import Any

from app.model.commands import ReplaceObject
from core.design.model import weight_of, with_weight
from core.errors import SplineError

from .point_grab import Drag, finish, grab_point, point_target, put_back
from .tool import Tool, ToolContext, ViewEvent

WHEEL_FACTOR = 1.1


class PointDrag(Tool):
    name = "point_drag"

    def __init__(self, ctx: ToolContext) -> None:
        self.ctx = ctx
        self.drag: Drag | None = None
        self.last_move_seconds = 0.0

    def press(self, ev: ViewEvent) -> bool:
        if ev.hit is None:
            return False
        self.drag = grab_point(self.ctx, ev)
        return True               # a press on a point never turns the camera (Shift may deselect it)

    def move(self, ev: ViewEvent) -> None:
        drag = self.drag
        if drag is None:
            return
        begin = time.perf_counter()
        target = point_target(self.ctx, drag, ev)
        current = self.ctx.doc.object(drag.object_id)
        try:
            new = current.with_points(drag.keys, drag.start_points + (target - drag.start_point))
        except SplineError as exc:
            self.ctx.notify(str(exc))
            return
        drag.moved = self.ctx.doc.set_object(drag.object_id, new) or drag.moved
        self.last_move_seconds = time.perf_counter() - begin

    def release(self, ev: ViewEvent) -> None:
        drag, self.drag = self.drag, None
        finish(self.ctx, drag)

    def cancel(self) -> bool:
        drag, self.drag = self.drag, None
        return put_back(self.ctx, drag)

    def hover(self, ev: ViewEvent) -> None:
        self.ctx.hover(*(ev.hit if ev.hit is not None else (None, None)))

    def wheel(self, ev: ViewEvent, steps: int, dragging: bool) -> bool:
        """Shift+wheel over a point: its weight times :data:`WHEEL_FACTOR` per notch."""
        if not ev.shift or ev.hit is None:
            return False
        self.change_weight(*ev.hit, WHEEL_FACTOR ** steps)
        return True

    def change_weight(self, object_id: int, key: Any, factor: float) -> None:
        doc = self.ctx.doc
        obj = doc.object(object_id)
        weight = weight_of(obj, key) * factor
        try:
            new = with_weight(obj, key, weight)
        except SplineError as exc:
            self.ctx.notify(str(exc))
            return
        doc.select(object_id, key)
        self.ctx.undo.push(ReplaceObject(doc, object_id, obj, new, f"Weight of {obj.describe(key)}",
                                         merge_key=("wheel", object_id, key)))
        self.ctx.notify(f"weight {weight:.4g}")
