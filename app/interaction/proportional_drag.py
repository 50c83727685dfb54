"""Proportional editing while dragging control points (issue 22 §2, Blender's O key).

With the mode on, a dragged control point (or the selected points dragged with it) carries its
neighbours: each control point of the object moves by the drag times the falloff of its distance
(in space, at the press) from the nearest dragged point over the radius, through
:func:`core.edit.proportional.proportional_offsets`; with X / Y / Z symmetry the points mirroring
the dragged ones across the world planes through the origin move by the mirrored drag. Only
positions change: knots, degree and weights are the object's. The wheel while dragging (or
Alt+wheel at any time) changes the radius, shown as a circle facing the camera around the
dragged point. The dragger pushes one undo step at the release, as for any drag.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from app.scene.projection import view_normal
from app.scene.sketch import Sketch
from core.design.model import DesignObject
from core.edit.proportional import FALLOFFS, proportional_offsets
from core.errors import SplineError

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
    if len(obj.directions) == 1:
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


class ProportionalDrag:
    """The proportional-editing settings of one view and the drag step they give."""

    def __init__(self, plotter: Any, notify: Callable[[str], None], request_render: Callable[[], None]) -> None:
        self.plotter, self.notify, self.request_render = plotter, notify, request_render
        self.enabled = False
        self.kind = "smooth"
        self.radius: float | None = None          # world units; None until the first drag sizes it
        self.symmetry: set[str] = set()
        self.sketch = Sketch(plotter)
        self._centre: np.ndarray | None = None    # the dragged point now (the circle's centre)
        #: the dragger's last drag step, to redo it when the wheel changes the radius mid-drag
        self.redo_step: Callable[[], None] | None = None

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
        self.sketch.line(CIRCLE, circle_points(self._centre, view_normal(self.plotter.renderer), self.radius),
                         color="#ffb000", line_width=2)

    def end(self) -> None:
        """The drag ended (or was cancelled): the circle goes."""
        self._centre = None
        self.redo_step = None
        self.sketch.line(CIRCLE, None)

    def wheel(self, steps: int, dragging: bool, alt: bool) -> bool:
        """The wheel while dragging (or Alt+wheel) grows or shrinks the radius; True when used."""
        if not self.enabled or not (dragging or alt):
            return False
        if self.radius is None:
            self.notify("Proportional radius: set with the first drag")
            return True
        self.radius *= WHEEL_FACTOR ** steps
        if self.redo_step is not None and dragging:
            try:
                self.redo_step()
            except SplineError as exc:
                self.notify(str(exc))
        self.show_circle()
        self.request_render()
        self.notify(f"Proportional radius {self.radius:.4g}")
        return True
