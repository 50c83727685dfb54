"""What a mouse gesture in the 3-D view is: a :class:`Tool`, given :class:`ViewEvent` s, working
on a :class:`ToolContext`.

The view's dispatcher (:mod:`app.interaction.view_tools`) holds an ordered list of tools. On a
left press it asks each active tool in turn; the first whose ``press`` returns True owns the
moves and the release of that gesture. When none does, the camera turns (or pans, in 2-D mode);
a camera gesture that ends where it began is offered to the tools as a ``click``. Between
gestures every active tool sees ``hover``; the wheel goes to the owner of a gesture, then to the
tools in order, else it zooms. Escape asks the owner to ``cancel``, then the waiting tools.

A tool reaches the document, the undo stack, the picking and the view only through its context
(napari's mouse modes are the model: one callback set per mode, none knowing the others), so a
tool file imports this module and the scene, never another tool or the dispatcher.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Callable, Protocol, runtime_checkable

import numpy as np
from PyQt6.QtGui import QUndoStack

from app.model.commands import ReplaceObject
from app.model.document import Document
from app.scene.projection import display_ray, ray_plane, view_normal
from app.scene.quality import RenderQuality
from app.scene.sketch import Sketch
from core.design.model import DesignObject

#: (object id, point key) of a control point
PointHit = tuple[int, Any]


@dataclass(frozen=True)
class ViewEvent:
    """One mouse event in the view: display pixel (x, y) (VTK's: origin bottom-left), the
    modifiers held, the axis lock (X / Y / Z held: 0, 1, 2) and the control point under the
    cursor (``hit``, picked on first use and once per event)."""

    x: float
    y: float
    shift: bool = False
    ctrl: bool = False
    alt: bool = False
    axis: int | None = None
    picker: Callable[[float, float], PointHit | None] = field(default=lambda x, y: None, repr=False)

    @cached_property
    def hit(self) -> PointHit | None:
        return self.picker(self.x, self.y)

    @property
    def xy(self) -> tuple[float, float]:
        return self.x, self.y


@runtime_checkable
class SnapFilter(Protocol):
    """What a feature contributes to where dragged points land (the working plane and snaps of
    :mod:`app.interaction.placement`)."""

    def plane_hit(self, obj: DesignObject, xy: tuple[float, float]) -> np.ndarray | None:
        """Where the cursor's ray meets the plane a drag of ``obj`` stays in; None: no such plane."""

    def adjust(self, target: np.ndarray, obj: DesignObject, xy: tuple[float, float]) -> np.ndarray:
        """The target snapped (or the target itself)."""

    def end(self) -> None:
        """A gesture ended: take any marker away."""


@dataclass(frozen=True)
class ToolContext:
    """Everything a tool may use: the document and its undo stack, the plotter (its renderer and
    widget), the control point picker, the render quality of interactions, the hover marker,
    messages, render requests and the snap filters (filled by the window from the features)."""

    doc: Document
    undo: QUndoStack
    plotter: Any
    pick: Callable[[float, float], PointHit | None]
    quality: RenderQuality
    notify: Callable[[str], None] = lambda text: None
    hover: Callable[[int | None, Any], None] = lambda object_id, key: None
    request_render: Callable[[], None] = lambda: None
    snaps: list[SnapFilter] = field(default_factory=list)

    @property
    def renderer(self) -> Any:
        return self.plotter.renderer

    def sketch(self) -> Sketch:
        """A tool's own transient drawings on the view."""
        return Sketch(self.plotter)

    def drag_normal(self, obj: DesignObject) -> np.ndarray:
        """Normal of the plane a dragged point of ``obj`` stays in: facing the camera, except for
        2-D curves, whose points stay in z = 0 (unless the camera looks along that plane)."""
        normal = view_normal(self.renderer)
        if len(obj.directions) == 1 and obj.geometry.dimension == 2 and abs(normal[2]) > 0.2:
            return np.array([0.0, 0.0, 1.0])
        return normal

    def plane_point(self, anchor: np.ndarray, obj: DesignObject, xy: tuple[float, float]) -> np.ndarray:
        """Where the cursor's ray meets the plane a drag of ``obj`` stays in: a snap filter's
        plane (the working plane, a planar curve's own), else the plane through ``anchor`` of
        :meth:`drag_normal`."""
        for snap in self.snaps:
            hit = snap.plane_hit(obj, xy)
            if hit is not None:
                return hit
        origin, direction = display_ray(self.renderer, *xy)
        return ray_plane(origin, direction, anchor, self.drag_normal(obj))

    def drag_target(self, anchor: np.ndarray, obj: DesignObject, xy: tuple[float, float],
                    grab: np.ndarray | None = None) -> np.ndarray:
        """Where a grabbed point of ``obj`` (at ``anchor`` when pressed) goes for the cursor at
        ``xy``: :meth:`plane_point`, plus the ``grab`` offset it kept from the cursor at the
        press, then through every snap filter."""
        point = self.plane_point(anchor, obj, xy)
        if grab is not None:
            point = point + grab
        for snap in self.snaps:
            point = snap.adjust(point, obj, xy)
        return point

    def end_snaps(self) -> None:
        for snap in self.snaps:
            snap.end()

    def commit_preview(self, object_id: int, start_obj: DesignObject, text: str) -> None:
        """End a drag previewed in the document: one undo step from ``start_obj`` (the object at
        the press) to the object as the drag left it."""
        self.undo.push(ReplaceObject(self.doc, object_id, start_obj, self.doc.object(object_id), text))


class Tool:
    """A gesture of the view; every method has a do-nothing default. ``name`` finds the tool
    from outside the view (tests, the profiler: ``window.dragger.curve_drag``)."""

    name = "tool"

    def press(self, ev: ViewEvent) -> bool:
        """A left press: True takes the gesture (its moves and release come here)."""
        return False

    def move(self, ev: ViewEvent) -> None:
        """The mouse moved during a gesture this tool took."""

    def release(self, ev: ViewEvent) -> None:
        """The left button came up at the end of a gesture this tool took."""

    def cancel(self) -> bool:
        """Escape: undo the gesture in progress (or stop waiting); False when there was nothing."""
        return False

    def hover(self, ev: ViewEvent) -> None:
        """The mouse moved with no button down (and the camera still)."""

    def click(self, ev: ViewEvent) -> bool:
        """A press the camera had, released where it began (ev: the press): True takes it."""
        return False

    def wheel(self, ev: ViewEvent, steps: int, dragging: bool) -> bool:
        """A wheel notch (``steps`` = ±1), ``dragging`` when a gesture is in progress: True takes it."""
        return False


@dataclass
class ToolSpec:
    """A tool a feature contributes: higher ``priority`` is asked first; ``active`` says when it
    takes part at all (a mode switched on)."""

    tool: Tool
    priority: int
    active: Callable[[], bool] = lambda: True


#: the priorities of the editor's tools, top first (a tool waiting for picks takes every press)
PICK, GUMBALL, EDIT_POINTS, PROPORTIONAL, POINT_DRAG, CURVE_DRAG, SURFACE_DRAG, BAND, ADD_POINT = (
    100, 90, 80, 75, 70, 60, 50, 40, 30)
