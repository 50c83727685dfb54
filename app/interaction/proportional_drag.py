"""Proportional editing while dragging control points (Blender's O key).

With the mode on, a dragged control point (or the selected points dragged with it) carries its
neighbours: each control point of the object moves by the drag times the falloff of its distance
(in space, at the press) from the nearest dragged point over the radius, through
:func:`core.edit.proportional.proportional_offsets`; with X / Y / Z symmetry the points mirroring
the dragged ones across the world planes through the origin move by the mirrored drag. Only
positions change: knots, degree and weights are the object's. The wheel while dragging (or
Alt+wheel at any time) changes the radius, shown as a circle facing the camera around the
dragged point. One undo step at the release, as for any drag. The tool comes before the point
drag while the mode is on (:mod:`app.interaction.point_grab` grabs the point for both).
"""
from __future__ import annotations

from typing import Any

import numpy as np

from app.scene.projection import view_normal
from core.design.model import DesignObject
from core.edit.proportional import FALLOFFS, proportional_offsets
from core.errors import SplineError

from .point_grab import Drag, finish, grab_point, point_target, put_back
from .tool import Tool, ToolContext, ViewEvent

CIRCLE = "proportional-radius"
WHEEL_FACTOR = 1.15
CIRCLE_SEGMENTS = 72
#: the first radius, as a fraction of the dragged object's size (its bounding-box diagonal)
FIRST_RADIUS = 0.25


def object_net(obj: DesignObject) -> tuple[np.ndarray, list[Any]]:
    """The object's control points shaped as core wants them ((n, 3) or (nu, nv, 3)) and every
    point key in the order of ``points3d()``."""
    flat = obj.points3d()
    keys = [obj.key_of(k) for k in range(len(flat))]
    if len(obj.directions) <= 1:                  # a curve's points, a point object's one point
        return flat, keys
    nu, nv = obj.geometry.control_net.shape[:2]
    return flat.reshape(nu, nv, 3), keys


def circle_points(centre: np.ndarray, normal: np.ndarray, radius: float, segments: int = CIRCLE_SEGMENTS
                  ) -> np.ndarray:
    """A closed polyline (segments + 1, 3): the circle of ``radius`` about ``centre`` normal to ``normal``."""
    n = normal / np.linalg.norm(normal)
    helper = np.array([1.0, 0.0, 0.0]) if abs(n[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    a = np.cross(n, helper)
    a /= np.linalg.norm(a)
    b = np.cross(n, a)
    angles = np.linspace(0.0, 2.0 * np.pi, segments + 1)
    return centre + radius * (np.cos(angles)[:, None] * a + np.sin(angles)[:, None] * b)


class ProportionalDrag(Tool):
    """The proportional-editing settings of one view and the drag they give (active while
    ``enabled``)."""

    name = "proportional"

    def __init__(self, ctx: ToolContext) -> None:
        self.ctx = ctx
        self.enabled = False
        self.kind = "smooth"
        self.radius: float | None = None          # world units; None until the first drag sizes it
        self.symmetry: set[str] = set()
        self.sketch = ctx.sketch()
        self.drag: Drag | None = None
        self._last: ViewEvent | None = None       # the last move, redone when the wheel changes the radius
        self._centre: np.ndarray | None = None    # the dragged point now (the circle's centre)

    def press(self, ev: ViewEvent) -> bool:
        if ev.hit is None:
            return False
        self.drag = grab_point(self.ctx, ev)
        return True

    def move(self, ev: ViewEvent) -> None:
        drag = self.drag
        if drag is None:
            return
        self._last = ev
        target = point_target(self.ctx, drag, ev)
        try:
            new = self.moved(drag.start_obj, drag.keys, target - drag.start_point, target)
        except SplineError as exc:
            self.ctx.notify(str(exc))
            return
        drag.moved = self.ctx.doc.set_object(drag.object_id, new) or drag.moved

    def release(self, ev: ViewEvent) -> None:
        drag, self.drag = self.drag, None
        self.end()
        finish(self.ctx, drag)

    def cancel(self) -> bool:
        drag, self.drag = self.drag, None
        self.end()
        return put_back(self.ctx, drag)

    def set_kind(self, kind: str) -> None:
        if kind not in FALLOFFS:
            raise ValueError(f"falloff: one of {FALLOFFS}, got {kind!r}")
        self.kind = kind

    def first_radius(self, obj: DesignObject) -> float:
        pts = obj.points3d()
        size = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0))) if len(pts) else 1.0
        return FIRST_RADIUS * (size if size > 0 else 1.0)

    def moved(self, start: DesignObject, keys: tuple[Any, ...], offset: np.ndarray, at: np.ndarray) -> DesignObject:
        """``start`` with its points ``keys`` moved by ``offset`` and the others by their falloff;
        ``at`` is where the dragged point is now (the circle follows it)."""
        if self.radius is None:
            self.radius = self.first_radius(start)
        net, all_keys = object_net(start)
        dragged = list(keys) if len(keys) > 1 else keys[0]
        size = float(np.abs(net).max()) if net.size else 1.0
        offsets = proportional_offsets(net, dragged, offset, self.radius, self.kind, sorted(self.symmetry),
                                       tolerance=1e-9 * max(1.0, size))
        new = start.with_points(all_keys, (net + offsets).reshape(-1, 3))
        self._centre = np.asarray(at, float)
        self.show_circle()
        return new

    def show_circle(self) -> None:
        if self._centre is None or self.radius is None:
            self.sketch.line(CIRCLE, None)
            return
        self.sketch.line(CIRCLE, circle_points(self._centre, view_normal(self.ctx.renderer), self.radius),
                         color="#ffb000", line_width=2)

    def end(self) -> None:
        """The drag ended (or was cancelled): the circle goes."""
        self._centre = None
        self._last = None
        self.sketch.line(CIRCLE, None)

    def wheel(self, ev: ViewEvent, steps: int, dragging: bool) -> bool:
        """The wheel while this tool drags (or Alt+wheel) grows or shrinks the radius; True when used."""
        if not self.enabled or not (self.drag is not None or ev.alt):
            return False
        if self.radius is None:
            self.ctx.notify("Proportional radius: set with the first drag")
            return True
        self.radius *= WHEEL_FACTOR ** steps
        if self._last is not None and self.drag is not None:
            self.move(self._last)                 # the neighbours follow the new radius at once
        self.show_circle()
        self.ctx.request_render()
        self.ctx.notify(f"Proportional radius {self.radius:.4g}")
        return True
