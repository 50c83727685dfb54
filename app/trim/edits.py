"""The trim edits on the document: each one command on the undo stack (a macro where it adds
objects too), refused with one notice that says why, the document untouched.

The curve goes onto the surface along the view (the camera's direction, as Rhino's Trim
projects in the active view) or along the surface's normal; the tolerance is
:data:`TOLERANCE` of the surface's size.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtGui import QUndoStack

from app.model.commands import AddObject, ReplaceObject
from app.model.document import Document
from core.design.model import (
    CurveDisplay,
    CurveObject,
    SurfaceObject,
    TrimmedSurfaceObject,
    trimmed_object,
    untrimmed_object,
)
from core.errors import SplineError
from core.trim.edges import loop_curves, pcurve_on_surface
from core.trim.edit import as_trimmed, split_by_curve, trim_with_curve
from core.trim.project import project_curve

TOLERANCE = 1e-4


def _size(obj: Any) -> float:
    points = obj.points3d()
    return max(float(np.linalg.norm(np.ptp(points, axis=0))), 1e-300)


class TrimEdits:
    """Runs the trim commands on ``doc``; ``view_direction()`` is the camera's (None: along the normal)."""

    def __init__(self, doc: Document, undo: QUndoStack, notify: Callable[[str], None],
                 view_direction: Callable[[], Any]) -> None:
        self.doc, self.undo, self.notify, self.view_direction = doc, undo, notify, view_direction

    # ------------------------------------------------------------------ what is selected
    def surface_and_curve(self) -> tuple[int, SurfaceObject, CurveObject] | None:
        surface = curve = None
        for object_id in self.doc.selected_ids:
            obj = self.doc.object(object_id)
            if isinstance(obj, SurfaceObject) and surface is None:
                surface = (object_id, obj)
            elif isinstance(obj, CurveObject) and curve is None:
                curve = obj
        if surface is None or curve is None:
            self.notify("Select a surface and a closed curve (Shift + click adds the second)")
            return None
        return surface[0], surface[1], curve

    def _trimmed(self) -> tuple[int, TrimmedSurfaceObject] | None:
        object_id = self.doc.selected_id
        obj = None if object_id is None else self.doc.object(object_id)
        if not isinstance(obj, TrimmedSurfaceObject):
            self.notify("Select a trimmed surface")
            return None
        return object_id, obj  # type: ignore[return-value]

    # ------------------------------------------------------------------ the commands
    def trim(self, along_normal: bool = False) -> None:
        """Surface > Trim with Curve: the curve's projection cuts a hole in the surface."""
        picked = self.surface_and_curve()
        if picked is None:
            return
        object_id, surface, curve = picked
        direction = None if along_normal else self.view_direction()
        try:
            trimmed = trim_with_curve(_trim_of(surface), curve.curve, TOLERANCE * _size(surface), direction)
        except SplineError as exc:
            self.notify(f"Trim with Curve: {exc}")
            return
        self.undo.push(ReplaceObject(self.doc, object_id, surface, trimmed_object(surface, trimmed),
                                     f"Trim {surface.name} with {curve.name}"))

    def split(self) -> None:
        """Surface > Split by Curve: the part outside the curve and, as a new object, the part inside."""
        picked = self.surface_and_curve()
        if picked is None:
            return
        object_id, surface, curve = picked
        try:
            outside, inside = split_by_curve(_trim_of(surface), curve.curve, TOLERANCE * _size(surface),
                                             self.view_direction())
        except SplineError as exc:
            self.notify(f"Split by Curve: {exc}")
            return
        piece = trimmed_object(surface, inside)
        piece = type(piece)(self.doc.unique_name(f"{surface.name} piece"), piece.surface, piece.display,
                            piece.outer, piece.inner)
        self.undo.beginMacro(f"Split {surface.name} by {curve.name}")
        self.undo.push(ReplaceObject(self.doc, object_id, surface, trimmed_object(surface, outside), "Trim"))
        self.undo.push(AddObject(self.doc, piece, "Add the inner piece"))
        self.undo.endMacro()

    def untrim(self, every_loop: bool) -> None:
        """Surface > Untrim Last Hole / Untrim All."""
        picked = self._trimmed()
        if picked is None:
            return
        object_id, obj = picked
        if every_loop:
            new: SurfaceObject = untrimmed_object(obj)
            text = f"Untrim {obj.name}"
        elif not obj.inner:
            self.notify(f"{obj.name} has no hole to untrim (Untrim All gives back the whole surface)")
            return
        else:
            new = trimmed_object(obj, obj.trimmed.without_inner(len(obj.inner) - 1))
            text = f"Untrim a hole of {obj.name}"
        self.undo.push(ReplaceObject(self.doc, object_id, obj, new, text))

    def project(self) -> None:
        """Curve > Project onto Surface: the 3-D curve of the projected curve's pcurve, a new object."""
        picked = self.surface_and_curve()
        if picked is None:
            return
        _, surface, curve = picked
        tol = TOLERANCE * _size(surface)
        try:
            pcurve = project_curve(surface.surface, curve.curve, tol, self.view_direction())
            on_surface = pcurve_on_surface(as_trimmed(surface.surface), pcurve, tol)
        except SplineError as exc:
            self.notify(f"Project onto Surface: {exc}")
            return
        name = self.doc.unique_name(f"{curve.name} on {surface.name}")
        self.undo.push(AddObject(self.doc, CurveObject(name, on_surface, CurveDisplay(color=curve.display.color)),
                                 f"Project {curve.name} onto {surface.name}"))

    def duplicate_edges(self) -> None:
        """Curve > Duplicate Edge: every trim loop of the selected surface as 3-D curves (one step)."""
        picked = self._trimmed()
        if picked is None:
            return
        _, obj = picked
        tol = TOLERANCE * _size(obj)
        try:
            curves = [(k, c) for k in range(len(obj.trimmed.loops)) for c in loop_curves(obj.trimmed, k, tol)]
        except SplineError as exc:
            self.notify(f"Duplicate Edge: {exc}")
            return
        self.undo.beginMacro(f"Duplicate the edges of {obj.name}")
        for n, (k, curve) in enumerate(curves):
            what = "outer edge" if k == 0 else f"hole {k} edge"
            name = self.doc.unique_name(f"{obj.name} {what} {n + 1}")
            self.undo.push(AddObject(self.doc, CurveObject(name, curve), f"Add {name}"))
        self.undo.endMacro()


def _trim_of(obj: SurfaceObject) -> Any:
    return obj.trimmed if isinstance(obj, TrimmedSurfaceObject) else obj.surface
