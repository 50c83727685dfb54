"""The control point under a display pixel: VTK's point picker over the scene's point actors."""
from __future__ import annotations

from typing import Any, Callable

from vtkmodules.vtkRenderingCore import vtkPointPicker

from app.model.document import Document

PICK_TOLERANCE = 0.012


class PointPicker:
    """``pick(x, y)``: (object id, point key) of the control point under the pixel, if any."""

    def __init__(self, plotter: Any, doc: Document, pick_actors: Callable[[], dict[Any, int]]) -> None:
        self.plotter, self.doc, self.pick_actors = plotter, doc, pick_actors
        self.picker = vtkPointPicker()
        self.picker.SetTolerance(PICK_TOLERANCE)

    def pick(self, x: float, y: float) -> tuple[int, Any] | None:
        actors = self.pick_actors()
        if not actors:
            return None
        self.picker.InitializePickList()
        for actor in actors:
            self.picker.AddPickList(actor)
        self.picker.PickFromListOn()
        if not self.picker.Pick(x, y, 0, self.plotter.renderer):
            return None
        actor, point = self.picker.GetActor(), self.picker.GetPointId()
        if actor is None or point < 0 or actor not in actors:
            return None
        object_id = actors[actor]
        return object_id, self.doc.object(object_id).key_of(point)
