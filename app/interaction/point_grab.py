"""A press on a control point and where the grabbed points go: shared by the point drag and the
proportional drag (each a tool of its own; this module is none).

The press selects the point (Shift: toggles it; a press on a selected point keeps the selection
and drags all of it). Each move puts the grabbed point on the cursor's point of its drag plane
(facing the camera; the working plane or a planar curve's plane through the snap filters) with
the offset it had from the cursor at the press, or along one world axis while X, Y or Z is held;
Ctrl rounds to the grid step of the object's size. The release pushes one undo step; Escape
puts the points back.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from app.scene.projection import axis_target
from core.design.model import DesignObject, point_of

from .rubber_band import snap_step
from .tool import ToolContext, ViewEvent


@dataclass
class Drag:
    object_id: int
    key: Any                     # the point under the mouse
    keys: tuple[Any, ...]        # every point that moves with it (the selection)
    start_obj: DesignObject
    start_point: np.ndarray
    start_points: np.ndarray     # (len(keys), 3)
    moved: bool = False
    #: the point minus where the press ray met its drag plane: the point keeps this offset from the
    #: cursor, so it does not jump to the cursor on the first move
    grab: np.ndarray | None = None


def grab_point(ctx: ToolContext, ev: ViewEvent) -> Drag | None:
    """Select (Shift: toggle) the control point under the press and grab the selection with it;
    None off every point, or when Shift took the point out of the selection."""
    hit = ev.hit
    if hit is None:
        return None
    object_id, key = hit
    ctx.hover(None, None)
    doc = ctx.doc
    if ev.shift:
        doc.toggle_point(object_id, key)
        if key not in doc.selected_points:
            return None                                  # taken out of the selection: no drag
    elif not (object_id == doc.selected_id and key in doc.selected_points):
        doc.select(object_id, key)
    else:
        doc.select_points(object_id, doc.selected_points, key)
    target = doc.object(object_id)
    keys = doc.selected_points
    start = target.points3d()[[target.flat_of(k) for k in keys]]
    drag = Drag(object_id, key, keys, target, point_of(target, key).copy(), start)
    pressed = ctx.plane_point(drag.start_point, target, ev.xy)
    if np.all(np.isfinite(pressed)):
        drag.grab = drag.start_point - pressed
    ctx.quality.begin_interaction()
    return drag


def snapped(target: np.ndarray, drag: Drag, axis: int | None) -> np.ndarray:
    """Ctrl held: the dragged point on the grid (the step follows the object's size); an axis
    lock keeps the other coordinates where they were; a 2-D curve's point stays at z = 0."""
    step = snap_step(drag.start_obj.points3d())
    rounded = np.round(target / step) * step
    if axis is not None:
        out = target.copy()
        out[axis] = rounded[axis]
        return out
    if len(drag.start_obj.directions) == 1 and drag.start_obj.geometry.dimension == 2:
        rounded[2] = 0.0
    return rounded


def point_target(ctx: ToolContext, drag: Drag, ev: ViewEvent) -> np.ndarray:
    """Where the grabbed point goes for the cursor of ``ev``."""
    if ev.axis is None:
        target = ctx.drag_target(drag.start_point, drag.start_obj, ev.xy, drag.grab)
    else:
        target = axis_target(ctx.renderer, ev.x, ev.y, drag.start_point, ev.axis)
    return snapped(target, drag, ev.axis) if ev.ctrl else target


def finish(ctx: ToolContext, drag: Drag | None) -> None:
    """The release: one undo step when the points moved."""
    ctx.quality.end_interaction(at_once=True)
    if drag is None or not drag.moved:
        return
    final = ctx.doc.object(drag.object_id)
    text = f"Move {final.describe(drag.key)}" if len(drag.keys) == 1 else f"Move {len(drag.keys)} points"
    ctx.commit_preview(drag.object_id, drag.start_obj, text)


def put_back(ctx: ToolContext, drag: Drag | None) -> bool:
    """Escape: the object as it was at the press; nothing reaches the undo stack."""
    ctx.quality.end_interaction(at_once=True)
    if drag is None:
        return False
    ctx.doc.set_object(drag.object_id, drag.start_obj)
    return True
