"""Picking and dragging control points in the QtInteractor.

An interactor style observer decides, on every left press, whether the press is on a control
point. If it is, the camera is left alone: the point (and every other selected point of its
object, by the same offset) follows the mouse in the plane through it facing the camera, or
along one world axis while X, Y or Z is held, snapping to the grid while Ctrl is held; each
move is a document preview and the release pushes one undo command. Shift+click adds a point
to the selection or takes it out; clicks on curves and surfaces and Shift+drag rectangles select
as :mod:`app.interaction.click_select` says. Elsewhere the press goes to the trackball camera (or pans, in 2-D mode).
Ctrl+click on empty space adds a point; Shift+wheel over a point changes its weight.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
from PyQt6.QtGui import QUndoStack
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
from vtkmodules.vtkRenderingCore import vtkPointPicker

from app.model.commands import ReplaceObject
from app.model.document import Document
from app.scene import quick_press_fix
from app.scene.projection import axis_target, display_ray, ray_plane, view_normal, world_to_display
from app.scene.quality import RenderQuality
from core.design.model import CurveObject, DesignObject, point_of, weight_of, with_weight
from core.edit.curve_edits import insert_point, nearest_segment
from core.errors import SplineError

from .click_select import ClickSelect
from .curve_drag import CurveDrag, OnObjectDrag
from .point_pick import PointPick
from .proportional_drag import ProportionalDrag
from .rubber_band import RubberBand, snap_step
from .surface_drag import SurfaceDrag

WHEEL_FACTOR = 1.1
INSERT_PIXELS = 12.0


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
    #: cursor, so it does not jump to the cursor on the first move (issue 21, minor 4)
    grab: np.ndarray | None = None


class PointDragger:
    """Owns the interactor style of a plotter and turns mouse gestures into edits."""

    def __init__(self, plotter: Any, doc: Document, undo: QUndoStack, pick_actors: Callable[[], dict[Any, int]],
                 notify: Callable[[str], None], hover: Callable[[int | None, Any], None],
                 request_render: Callable[[], None] | None = None) -> None:
        self.plotter, self.doc, self.undo = plotter, doc, undo
        self.pick_actors = pick_actors
        self.notify, self.hover = notify, hover
        self.axis: int | None = None
        self.two_d = False
        self.drag: Drag | None = None
        self.last_move_seconds = 0.0
        self.rubber_band = RubberBand(plotter)
        self.clicks = ClickSelect(doc, lambda: self.renderer, pick_actors, notify)
        #: Escape in the view with no drag to cancel (the selection feature: Select None)
        self.on_escape: Callable[[], None] = lambda: None
        self.curve_drag = CurveDrag(self)        # a press on a curve's line drags the curve (issue 22 §4)
        self.surface_drag = SurfaceDrag(self)    # and on a surface, when Surface › Drag by a Point is ticked
        self.proportional = ProportionalDrag(plotter, notify, request_render or plotter.render)
        #: on-screen handles (edit points, the gumball) that take a press before the points do: each
        #: has press(x, y) -> bool, move(x, y), release(), cancel() -> bool
        self.handles: list[Any] = []
        self.point_pick = PointPick(self)        # a tool waiting for clicks takes every press first
        self.handles.append(self.point_pick)
        self.held: Any = None
        #: working plane and snaps (app.interaction.placement): (target, object, display xy) -> target
        self.adjust_target: Callable[..., np.ndarray] | None = None
        #: where the cursor's ray meets the plane a drag of an object stays in (placement), if any
        self.plane_hit: Callable[[DesignObject, tuple[float, float]], np.ndarray | None] | None = None
        self.picker = vtkPointPicker()
        self.picker.SetTolerance(0.012)
        self.style = vtkInteractorStyleTrackballCamera()
        self._panning = False
        # through pyvista, not on the VTK interactor: pyvista re-applies the style it knows after a
        # double click (chart toggling), which would drop these observers and revive VTK's keys
        quick_press_fix.install(plotter, self.style)
        # cheap frames while a button is down; the still frame after them through the view's
        # coalescing request, so that it is the frame the last move asked for too
        self.quality = RenderQuality(plotter, request_render or plotter.render)
        self.quality.watch_camera(self.style)
        for event, handler in ((vtkCommand.LeftButtonPressEvent, self._press),
                               (vtkCommand.MouseMoveEvent, self._move),
                               (vtkCommand.LeftButtonReleaseEvent, self._release),
                               (vtkCommand.CharEvent, lambda o, e: None)):   # no VTK key bindings
            self.style.AddObserver(event, handler)

    # ------------------------------------------------------------------ picking
    @property
    def renderer(self) -> Any:
        return self.plotter.renderer

    def _event_xy(self) -> tuple[int, int]:
        return self.plotter.iren.interactor.GetEventPosition()

    def pick(self, x: float, y: float) -> tuple[int, Any] | None:
        """(object id, point key) of the control point under the pixel, if any."""
        actors = self.pick_actors()
        if not actors:
            return None
        self.picker.InitializePickList()
        for actor in actors:
            self.picker.AddPickList(actor)
        self.picker.PickFromListOn()
        if not self.picker.Pick(x, y, 0, self.renderer):
            return None
        actor, point = self.picker.GetActor(), self.picker.GetPointId()
        if actor is None or point < 0 or actor not in actors:
            return None
        object_id = actors[actor]
        return object_id, self.doc.object(object_id).key_of(point)

    @property
    def on_object(self) -> OnObjectDrag | None:
        """The drag of a point on a curve or a surface in progress, if any."""
        return next((d for d in (self.curve_drag, self.surface_drag) if d.active), None)

    # ------------------------------------------------------------------ gestures
    def _press(self, obj: Any, event: str) -> None:
        x, y = self._event_xy()
        iren = self.plotter.iren.interactor
        self.clicks.press(x, y)
        self.held = next((h for h in self.handles if h.press(x, y)), None)
        if self.held is not None:
            return
        hit = self.pick(x, y)
        if hit is not None:
            self._press_on_point(*hit, shift=bool(iren.GetShiftKey()))
            return
        if not (iren.GetShiftKey() or iren.GetControlKey()) and (self.curve_drag.press(x, y)
                                                                  or self.surface_drag.press(x, y)):
            return
        if iren.GetShiftKey():
            self.rubber_band.begin(x, y)
            return
        if iren.GetControlKey():
            self.add_point_at(x, y)
            return
        if self.two_d:
            self.style.FindPokedRenderer(x, y)
            self.style.StartPan()
            self._panning = True
            return
        self.style.OnLeftButtonDown()

    def _press_on_point(self, object_id: int, key: Any, shift: bool) -> None:
        """Select (Shift: toggle) the point and start dragging the selection with it."""
        self.hover(None, None)
        doc = self.doc
        if shift:
            doc.toggle_point(object_id, key)
            if key not in doc.selected_points:
                return                                   # taken out of the selection: no drag
        elif not (object_id == doc.selected_id and key in doc.selected_points):
            doc.select(object_id, key)
        else:
            doc.select_points(object_id, doc.selected_points, key)
        target = doc.object(object_id)
        keys = doc.selected_points
        start = target.points3d()[[target.flat_of(k) for k in keys]]
        self.drag = Drag(object_id, key, keys, target, point_of(target, key).copy(), start)
        x, y = self._event_xy()
        origin, direction = display_ray(self.renderer, x, y)
        pressed = self.plane_hit(target, (x, y)) if self.plane_hit is not None else None
        if pressed is None:
            pressed = ray_plane(origin, direction, self.drag.start_point, self._drag_normal(target))
        if np.all(np.isfinite(pressed)):
            self.drag.grab = self.drag.start_point - pressed
        self.quality.begin_interaction()

    def _move(self, obj: Any, event: str) -> None:
        if self.rubber_band.active:
            self.rubber_band.extend(*self._event_xy())
            return
        if self.on_object is not None:
            self.on_object.move(*self._event_xy())
            return
        if self.held is not None:
            self.held.move(*self._event_xy())
            return
        if self.drag is None:
            self.style.OnMouseMove()
            if not self._panning and self.style.GetState() == 0:
                x, y = self._event_xy()
                hit = self.pick(x, y)
                self.hover(*(hit if hit is not None else (None, None)))
            return
        x, y = self._event_xy()
        self.move_drag_to(x, y)

    def move_drag_to(self, x: float, y: float) -> None:
        """One drag step: the point to the mouse position, previewed in the document."""
        drag = self.drag
        assert drag is not None
        begin = time.perf_counter()
        current = self.doc.object(drag.object_id)
        if self.axis is None:
            origin, direction = display_ray(self.renderer, x, y)
            target = ray_plane(origin, direction, drag.start_point, self._drag_normal(current))
            if drag.grab is not None and self.adjust_target is None:
                target = target + drag.grab
        else:
            target = axis_target(self.renderer, x, y, drag.start_point, self.axis)
        if self.adjust_target is not None and self.axis is None:
            target = self.adjust_target(target, drag.start_obj, (x, y), drag.grab)
        if self.plotter.iren.interactor.GetControlKey():
            target = self._snapped(target, drag)
        offset = target - drag.start_point
        try:
            if self.proportional.enabled:      # the neighbours follow by their falloff (issue 22 §2)
                new = self.proportional.moved(drag.start_obj, drag.keys, offset, target)
                self.proportional.redo_step = lambda: self.move_drag_to(x, y)
            else:
                new = current.with_points(drag.keys, drag.start_points + offset)
        except SplineError as exc:
            self.notify(str(exc))
            return
        drag.moved = self.doc.set_object(drag.object_id, new) or drag.moved
        self.last_move_seconds = time.perf_counter() - begin

    def plane_target(self, anchor: np.ndarray, obj: DesignObject, x: float, y: float) -> np.ndarray:
        """Where a grabbed point of ``obj`` (held at ``anchor`` when pressed) goes for the cursor at
        display (x, y): the cursor's ray met with the drag plane through ``anchor`` (facing the
        camera; a 2-D curve's z = 0), then the working plane and snaps when the view has them.
        The curve-point drag and the edit points share it."""
        origin, direction = display_ray(self.renderer, x, y)
        point = ray_plane(origin, direction, anchor, self._drag_normal(obj))
        return point if self.adjust_target is None else self.adjust_target(point, obj, (x, y))

    def _snapped(self, target: np.ndarray, drag: Drag) -> np.ndarray:
        """Ctrl held: the dragged point on the grid (the step follows the object's size); an
        axis lock keeps the other coordinates where they were."""
        step = snap_step(drag.start_obj.points3d())
        snapped = np.round(target / step) * step
        if self.axis is not None:
            out = target.copy()
            out[self.axis] = snapped[self.axis]
            return out
        if isinstance(drag.start_obj, CurveObject) and drag.start_obj.curve.dimension == 2:
            snapped[2] = 0.0
        return snapped

    def _drag_normal(self, obj: DesignObject) -> np.ndarray:
        """Normal of the drag plane: facing the camera, except for 2-D curves, whose points stay
        in their plane z = 0 (unless the camera looks along that plane)."""
        normal = view_normal(self.renderer)
        if isinstance(obj, CurveObject) and obj.curve.dimension == 2 and abs(normal[2]) > 0.2:
            return np.array([0.0, 0.0, 1.0])
        return normal

    def _release(self, obj: Any, event: str) -> None:
        if self.rubber_band.active:
            rect = self.rubber_band.end()
            if rect is None:
                self.clicks.release(*self._event_xy(), shift=True)
            self.clicks.band(rect)
            return
        if self.on_object is not None:
            self.on_object.release()
            return
        if self.held is not None:
            held, self.held = self.held, None
            held.release()
            return
        if self._panning:
            self.style.EndPan()
            self._panning = False
            self.clicks.release(*self._event_xy())
            return
        if self.drag is None:
            self.style.OnLeftButtonUp()
            self.clicks.release(*self._event_xy())
            return
        self.finish_drag()

    def finish_drag(self) -> None:
        drag, self.drag = self.drag, None
        self.quality.end_interaction(at_once=True)
        self.proportional.end()
        if drag is None or not drag.moved:
            return
        final = self.doc.object(drag.object_id)
        text = f"Move {final.describe(drag.key)}" if len(drag.keys) == 1 else f"Move {len(drag.keys)} points"
        self.commit_preview(drag.object_id, drag.start_obj, text)

    def commit_preview(self, object_id: int, start_obj: DesignObject, text: str) -> None:
        """End a drag previewed in the document: one undo step from ``start_obj`` (the object at
        the press) to the object as the drag left it (the point drag, the curve and surface drags,
        the edit points)."""
        self.undo.push(ReplaceObject(self.doc, object_id, start_obj, self.doc.object(object_id), text))

    def cancel_drag(self) -> bool:
        """Escape: put the point (or the dragged curve) back; nothing reaches the undo stack."""
        if self.curve_drag.cancel() or self.surface_drag.cancel() or self.point_pick.abort():
            return True
        if self.held is not None:
            held, self.held = self.held, None
            return bool(held.cancel())
        drag, self.drag = self.drag, None
        self.quality.end_interaction(at_once=True)
        self.proportional.end()
        if drag is None:
            return False
        self.doc.set_object(drag.object_id, drag.start_obj)
        return True

    def wheel(self, x: float, y: float, steps: int) -> bool:
        """Shift+wheel at display (x, y): change the weight of the point there, if any.

        Called from the window's Qt event filter, because the Qt-to-VTK bridge passes neither
        the position nor the modifiers of wheel events."""
        hit = self.pick(x, y)
        if hit is None:
            return False
        self.change_weight(*hit, WHEEL_FACTOR ** steps)
        return True

    def change_weight(self, object_id: int, key: Any, factor: float) -> None:
        obj = self.doc.object(object_id)
        weight = weight_of(obj, key) * factor
        try:
            new = with_weight(obj, key, weight)
        except SplineError as exc:
            self.notify(str(exc))
            return
        self.doc.select(object_id, key)
        self.undo.push(ReplaceObject(self.doc, object_id, obj, new, f"Weight of {obj.describe(key)}",
                                     merge_key=("wheel", object_id, key)))
        self.notify(f"weight {weight:.4g}")

    # ------------------------------------------------------------------ adding points
    def add_point_at(self, x: float, y: float) -> None:
        """Ctrl+click: insert on the control polygon when near it, else append."""
        object_id = self.doc.selected_id
        obj = None if object_id is None else self.doc.object(object_id)
        if not isinstance(obj, CurveObject):
            self.notify("Select a curve to add points to it (Ctrl+click)")
            return
        pts = obj.points3d()
        closed = obj.curve.mode == "closed"
        screen = world_to_display(self.renderer, pts)
        index, distance, t = nearest_segment(screen, np.array([x, y], float), closed)
        if distance <= INSERT_PIXELS and len(pts) > 1:
            b = pts[(index + 1) % len(pts)]
            world = pts[index] + t * (b - pts[index])
            position, text = index + 1, "Insert point"
        else:
            origin, direction = display_ray(self.renderer, x, y)
            world = ray_plane(origin, direction, pts[-1], view_normal(self.renderer))
            position, text = len(pts), "Append point"
        try:
            new = obj.with_geometry(insert_point(obj.curve, position, world))
        except SplineError as exc:
            self.notify(str(exc))
            return
        assert object_id is not None                 # a curve was selected
        self.undo.push(ReplaceObject(self.doc, object_id, obj, new, text))
        self.doc.select(object_id, position)
