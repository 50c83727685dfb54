"""Dragging a curve by a point ON it (issue 22 §4): the point C(t) under the cursor follows the
mouse exactly, by the least change of the control points (Fowler & Bartels 1993, "Constraint-
based curve manipulation"; The NURBS Book §11.5), through :func:`core.edit.point_on.move_curve_point`.

A press within :data:`PICK_PIXELS` of a visible curve's line (and not on a control point, which
the point dragger takes first) finds t: the nearest of dense samples on screen, refined on the
screen segments either side. Each move solves again from the curve as it was at the press, so
the change stays the minimal one for the whole gesture; the control points that move (the
support of C(t), at most p + 1) are marked while the button is down. The release pushes one
undo step; Escape puts the curve back. :class:`OnObjectDrag` is the gesture for any object (the
surface's is in :mod:`app.interaction.surface_drag`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from app.scene.projection import world_to_display
from app.scene.sketch import Sketch
from core.design.model import DesignObject
from core.edit.point_on import curve_point_support, move_curve_point
from core.errors import SplineError
from core.geometry.points import pad3
from core.geometry.sampling import span_samples

if TYPE_CHECKING:
    from .drag import PointDragger

PICK_PIXELS = 8.0
SAMPLES_PER_SPAN = 12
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


def nearest_parameter(screen: np.ndarray, params: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """(t, pixel distance) of the point of the screen polyline ``screen`` (n, 2) sampled at
    ``params`` nearest to ``xy``: the nearest sample, refined on its two segments."""
    d = np.linalg.norm(screen - xy, axis=1)
    i = int(np.argmin(d))
    best_t, best_d = float(params[i]), float(d[i])
    for j in (i - 1, i):
        if j < 0 or j + 1 >= len(params):
            continue
        a, b = screen[j], screen[j + 1]
        ab = b - a
        length2 = float(ab @ ab)
        if length2 == 0.0:
            continue
        s = min(max(float((xy - a) @ ab) / length2, 0.0), 1.0)
        dist = float(np.linalg.norm(a + s * ab - xy))
        if dist < best_d:
            best_t, best_d = float(params[j] + s * (params[j + 1] - params[j])), dist
    return best_t, best_d


class OnObjectDrag:
    """A drag of a point ON an object by one :class:`PointDragger` (its plotter, document and
    undo): ``find`` says what is under the cursor, ``solve`` moves the geometry so that its point
    at the grabbed parameters reaches a target, ``support_of`` names the control points that move."""

    word = "object"

    def __init__(self, dragger: "PointDragger") -> None:
        self.dragger = dragger
        self.sketch = Sketch(dragger.plotter)
        self.grab: OnGrab | None = None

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

    def press(self, x: float, y: float) -> bool:
        """Start a drag when (x, y) is on an object; it becomes the current object."""
        hit = self.find(x, y)
        if hit is None:
            return False
        object_id, params = hit
        obj = self.dragger.doc.object(object_id)
        self.dragger.doc.select(object_id)
        anchor = self.point_at(obj, params)
        self.grab = OnGrab(object_id, params, obj, anchor)
        self._show_support(obj, params, anchor)
        self.dragger.quality.begin_interaction()
        return True

    @staticmethod
    def point_at(obj: DesignObject, params: tuple[float, ...]) -> np.ndarray:
        geometry: Any = obj.geometry
        if len(params) == 1:
            return pad3(geometry.evaluate([params[0]])[0])
        return np.asarray(geometry.evaluate([params[0]], [params[1]])[0, 0], float)

    def target(self, x: float, y: float) -> np.ndarray:
        """Where the grabbed point goes for the cursor at (x, y): the cursor's ray met with the
        drag plane through the press point (the dragger's plane rule: facing the camera, a 2-D
        curve's z = 0), then the dragger's snaps and working plane, when it has them."""
        grab = self.grab
        assert grab is not None
        return self.dragger.plane_target(grab.anchor, grab.start_obj, x, y)

    def move(self, x: float, y: float) -> None:
        grab = self.grab
        assert grab is not None
        target = self.target(x, y)
        geometry: Any = grab.start_obj.geometry
        try:
            new = grab.start_obj.with_geometry(self.solve(geometry, grab.params, target))
        except SplineError as exc:
            self.dragger.notify(str(exc))
            return
        grab.moved = self.dragger.doc.set_object(grab.object_id, new) or grab.moved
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
        self.dragger.quality.end_interaction(at_once=True)
        return grab

    def release(self) -> None:
        grab = self._end()
        if grab is None or not grab.moved:
            return
        self.dragger.commit_preview(grab.object_id, grab.start_obj, self.describe(grab.params))

    def cancel(self) -> bool:
        grab = self._end()
        if grab is None:
            return False
        self.dragger.doc.set_object(grab.object_id, grab.start_obj)
        return True


class CurveDrag(OnObjectDrag):
    """A press within a few pixels of a visible curve's line drags the curve by C(t)."""

    def find(self, x: float, y: float) -> tuple[int, tuple[float, ...]] | None:
        hit = self.curve_at(x, y)
        return None if hit is None else (hit[0], (hit[1],))

    def curve_at(self, x: float, y: float) -> tuple[int, float] | None:
        """(object id, t) of the visible curve under display pixel (x, y), if any."""
        doc, renderer = self.dragger.doc, self.dragger.renderer
        xy = np.array([x, y], float)
        best: tuple[float, int, float] | None = None
        for object_id in doc.ids():
            obj = doc.object(object_id)
            if len(obj.directions) != 1 or not (obj.display.visible and obj.display.show_curve):
                continue
            curve = obj.geometry
            params = span_samples(curve.direction, SAMPLES_PER_SPAN)
            screen = world_to_display(renderer, pad3(curve.evaluate(params)))
            t, dist = nearest_parameter(screen, params, xy)
            if dist <= PICK_PIXELS and (best is None or dist < best[0]):
                best = (dist, object_id, t)
        return None if best is None else (best[1], best[2])

    def solve(self, geometry: Any, params: tuple[float, ...], target: np.ndarray) -> Any:
        return move_curve_point(geometry, params[0], target[: geometry.dimension])

    def support_of(self, geometry: Any, params: tuple[float, ...]) -> np.ndarray:
        return curve_point_support(geometry, params[0])

    def describe(self, params: tuple[float, ...]) -> str:
        return f"Drag curve at t = {params[0]:.4g}"
