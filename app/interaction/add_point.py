"""Ctrl+click off the control points adds a point to the current curve: on its control polygon
when the click is within a few pixels of it (inserted there), else appended where the cursor's
ray meets the plane through the last point facing the camera. One undo step."""
from __future__ import annotations

import numpy as np

from app.model.commands import ReplaceObject
from app.scene.projection import display_ray, ray_plane, view_normal, world_to_display
from core.edit.curve_edits import insert_point, nearest_segment
from core.errors import SplineError

from .tool import Tool, ToolContext, ViewEvent

INSERT_PIXELS = 12.0


class AddPoint(Tool):
    name = "add_point"

    def __init__(self, ctx: ToolContext) -> None:
        self.ctx = ctx

    def press(self, ev: ViewEvent) -> bool:
        if not ev.ctrl or ev.shift:
            return False
        self.add_point_at(ev.x, ev.y)
        return True

    def add_point_at(self, x: float, y: float) -> None:
        doc, renderer = self.ctx.doc, self.ctx.renderer
        object_id = doc.selected_id
        obj = None if object_id is None else doc.object(object_id)
        if obj is None or len(obj.directions) != 1:
            self.ctx.notify("Select a curve to add points to it (Ctrl+click)")
            return
        assert object_id is not None
        curve = obj.geometry
        pts = obj.points3d()
        screen = world_to_display(renderer, pts)
        index, distance, t = nearest_segment(screen, np.array([x, y], float), curve.mode == "closed")
        if distance <= INSERT_PIXELS and len(pts) > 1:
            b = pts[(index + 1) % len(pts)]
            world = pts[index] + t * (b - pts[index])
            position, text = index + 1, "Insert point"
        else:
            origin, direction = display_ray(renderer, x, y)
            world = ray_plane(origin, direction, pts[-1], view_normal(renderer))
            position, text = len(pts), "Append point"
        try:
            new = obj.with_geometry(insert_point(curve, position, world))
        except SplineError as exc:
            self.ctx.notify(str(exc))
            return
        self.ctx.undo.push(ReplaceObject(doc, object_id, obj, new, text))
        doc.select(object_id, position)
