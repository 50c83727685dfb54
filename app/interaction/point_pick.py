"""Picking points anywhere in the view for a tool (View › Measure): a tool asks for
``count`` clicks; each click lands on what is under the cursor, in this order, as Rhino's object
snaps do: a control point, a point on a visible curve (and its t), a point on a visible surface
(the cursor's ray met with it), else the cursor's ray met with the world XY plane (or the view
plane through the origin when the view looks along XY). Each pick is marked, joined to the last
by a line; Escape gives up. The tool gets the picks when the last click is in.

The picker is the first tool of the view: while it waits, a press is a pick, not a camera turn
or a point drag.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

from app.scene.projection import display_ray, ray_plane, view_normal

from .object_pick import curve_at
from .on_object import point_at
from .surface_hit import surface_at
from .tool import Tool, ToolContext, ViewEvent

MARKS, PATH = "pick-marks", "pick-path"


@dataclass(frozen=True)
class Pick:
    """One picked point: where, and on what (``kind`` is "control point", "curve", "surface" or
    "plane"; ``object_id`` and ``param`` say which object and where on it, when on one)."""

    point: np.ndarray
    kind: str
    object_id: int | None = None
    param: tuple[float, ...] | None = None


class PointPick(Tool):
    """The clicks a command waits for; ``start`` asks, ``abort`` (Escape) gives up."""

    name = "point_pick"

    def __init__(self, ctx: ToolContext) -> None:
        self.ctx = ctx
        self.sketch = ctx.sketch()
        self.count = 0
        self.picks: list[Pick] = []
        self.done: Callable[[list[Pick]], None] | None = None
        self.prompt: Callable[[int], str] = lambda n: ""

    @property
    def waiting(self) -> bool:
        return self.done is not None

    def start(self, count: int, done: Callable[[list[Pick]], None], prompt: Callable[[int], str]) -> None:
        """Wait for ``count`` clicks, then call ``done(picks)``; ``prompt(n)`` is the notice before
        pick ``n`` (0-based)."""
        self.count, self.done, self.prompt, self.picks = count, done, prompt, []
        self._draw()
        self.ctx.notify(prompt(0))

    def point_at(self, x: float, y: float) -> Pick:
        """What a click at display (x, y) picks (see the module's order)."""
        ctx, doc = self.ctx, self.ctx.doc
        hit = ctx.pick(x, y)
        if hit is not None:
            obj = doc.object(hit[0])
            return Pick(obj.points3d()[obj.flat_of(hit[1])].copy(), "control point", hit[0])
        objects = [(i, doc.object(i)) for i in doc.ids()]
        on_curve = curve_at(ctx.renderer, objects, x, y)
        if on_curve is not None:
            object_id, t = on_curve
            return Pick(point_at(doc.object(object_id), (t,)), "curve", object_id, (t,))
        on_surface = surface_at(ctx.renderer, objects, x, y)
        if on_surface is not None:
            object_id, uv = on_surface
            return Pick(point_at(doc.object(object_id), uv), "surface", object_id, uv)
        origin, direction = display_ray(ctx.renderer, x, y)
        normal = np.array([0.0, 0.0, 1.0])
        if abs(float(direction @ normal)) < 0.2:                    # looking along XY: the view plane
            normal = view_normal(ctx.renderer)
        return Pick(ray_plane(origin, direction, np.zeros(3), normal), "plane")

    def _draw(self) -> None:
        points = np.array([p.point for p in self.picks]) if self.picks else None
        self.sketch.points(MARKS, points, color="#d81b60", point_size=14, render_points_as_spheres=True)
        self.sketch.line(PATH, points, color="#d81b60", line_width=2)
        self.ctx.request_render()

    # ------------------------------------------------------------------ the tool
    def press(self, ev: ViewEvent) -> bool:
        if self.done is None:
            return False
        self.picks.append(self.point_at(ev.x, ev.y))
        self._draw()
        if len(self.picks) < self.count:
            self.ctx.notify(self.prompt(len(self.picks)))
            return True
        done, picks = self.done, self.picks
        self.done = None
        done(picks)
        return True

    def cancel(self) -> bool:
        return self.abort()

    def abort(self) -> bool:
        """Escape: stop waiting, take the marks away; False when nothing was waiting."""
        if self.done is None:
            return False
        self.done, self.picks = None, []
        self._draw()
        self.ctx.notify("Picking cancelled")
        return True

    def clear(self) -> None:
        """Take the marks of the last finished pick away."""
        self.picks = []
        self._draw()
