"""The scene as a listener of the document: it subscribes to the document's narrow signals,
keeps one view per object in step (in place when only points moved) and asks the viewport
for one render per change. The hover marker follows the objects: it goes when its object
is hidden or removed. ``close()`` disconnects."""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtCore import QObject, pyqtSignal
from vtkmodules.vtkCommonMath import vtkMatrix4x4

from app.model.document import Document
from core.design.limits import drawable_camera
from core.design.model import point_of
from core.errors import SplineError

from .preview import PreviewView
from .render import default_view
from .scene import Scene
from .viewport import Viewport


class DocumentScene(QObject):
    #: the hovered point changed: (object id, key), both None when nothing is hovered
    hover_changed = pyqtSignal(object, object, arguments=["object_id", "key"])

    def __init__(self, doc: Document, viewport: Viewport) -> None:
        super().__init__(viewport)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc, self.viewport = doc, viewport
        self.scene = Scene(viewport.plotter)
        self.preview = PreviewView(viewport.plotter)
        self.hovered: tuple[int, Any] | None = None
        self._connections: list[tuple[Any, Any]] = [
            (doc.object_added, self._added), (doc.object_removed, self._removed),
            (doc.geometry_changed, self._changed), (doc.display_changed, self._display_changed),
            (doc.points_moved, self._moved),
            (doc.selection_changed, self._selection_changed), (doc.reset, self._reset),
            (doc.preview_changed, self._preview_changed),
        ]
        for signal, slot in self._connections:
            signal.connect(slot)

    def close(self) -> None:
        for signal, slot in self._connections:
            signal.disconnect(slot)
        self._connections.clear()
        self.preview.hide()
        self.scene.clear()

    @property
    def views(self) -> dict[Any, Any]:      # keyed by the document's object ids
        return self.scene.views

    # ------------------------------------------------------------------ document -> views
    def _added(self, object_id: int) -> None:
        self.hover(None, None)                  # what was under the cursor may now be behind the new object
        self.scene.add(object_id, self.doc.object(object_id))
        self._show_selection(object_id)
        self.viewport.request_render()

    def _removed(self, object_id: int) -> None:
        self.scene.remove(object_id)
        self._check_hover()
        self.viewport.request_render()

    def _changed(self, object_id: int) -> None:
        self.scene.update(object_id, self.doc.object(object_id))
        self._show_selection(object_id)
        if self.hovered is not None and self.hovered[0] == object_id:
            self.hover(None, None)              # its points were renumbered (a knot, a degree): not that point
        self._check_hover()
        self.viewport.request_render()

    def _display_changed(self, object_id: int) -> None:
        """A display setting: the view restyles what it has (no geometry is evaluated, unless
        the sampling density itself changed)."""
        self.scene.update_display(object_id, self.doc.object(object_id))
        self._check_hover()
        self.viewport.request_render()

    def _moved(self, object_id: int, keys: list[Any]) -> None:
        self.scene.update(object_id, self.doc.object(object_id), keys)
        self._check_hover()
        self.viewport.request_render()

    def _preview_changed(self) -> None:
        self.preview.show(self.doc.preview)
        self.viewport.request_render()

    def _selection_changed(self) -> None:
        for object_id in self.scene.views:
            self._show_selection(object_id)
        self.viewport.request_render()

    def _show_selection(self, object_id: int) -> None:
        view = self.scene.views.get(object_id)
        if view is not None:
            view.set_selected(self.doc.selected_points if object_id == self.doc.selected_id else ())
            view.set_highlighted(object_id in self.doc.selected_ids)

    def _reset(self) -> None:
        self.scene.clear()
        self.hover(None, None)
        for object_id in self.doc.ids():
            self.scene.add(object_id, self.doc.object(object_id))
            self._show_selection(object_id)
        camera = drawable_camera(self.doc.camera)       # a degenerate camera (zero view-up...): fit
        if camera is not None:
            self.viewport.set_camera(camera)
        else:
            self.viewport.set_view(default_view(self.doc.design()), self.visible_points())
        self.viewport.request_render()

    # ------------------------------------------------------------------ picking and hover
    def show_mapped(self, object_ids: list[int], matrix: np.ndarray | None) -> None:
        """Draw the objects ``object_ids`` as mapped by the 4 × 4 affine ``matrix`` (None: as they
        are) without changing their meshes: a whole-object move, rotation or scale previewed by
        the actors' user matrix, which is exact for B-splines and NURBS (the maps are affine, and
        a curve's samples map as its control points do). The document is not touched."""
        user = None
        if matrix is not None:
            user = vtkMatrix4x4()
            for i in range(4):
                for j in range(4):
                    user.SetElement(i, j, float(matrix[i, j]))
        for object_id in object_ids:
            view = self.scene.views.get(object_id)
            for actor in [] if view is None else view.actors.values():
                actor.SetUserMatrix(user)
        self.viewport.request_render()

    def pick_actors(self) -> dict[Any, int]:
        """The point actors the mouse may pick: visible objects showing their points."""
        out = {}
        for object_id, view in self.scene.views.items():
            d = view.obj.display
            if d.visible and d.show_points:
                out[view.pick_actor] = object_id
        return out

    def hover(self, object_id: int | None, key: Any) -> None:
        """Show the hover marker on a point of a visible object (None hides it)."""
        shown = object_id is not None and object_id in self.doc and self.doc.object(object_id).display.visible
        before = self.hovered
        self.hovered = (object_id, key) if shown else None       # type: ignore[assignment]
        if self.hovered != before:
            self.hover_changed.emit(*(self.hovered or (None, None)))
        self.viewport.show_hover(point_of(self.doc.object(object_id), key) if shown else None)  # type: ignore[arg-type]

    def _check_hover(self) -> None:
        if self.hovered is None:
            return
        object_id, key = self.hovered
        try:
            self.hover(object_id, key)
        except SplineError:                 # the point itself is gone (deleted): no marker
            self.hover(None, None)

    def visible_points(self) -> np.ndarray | None:
        """Control points and samples of the visible objects (what Fit frames)."""
        parts = [view.bounds_points() for view in self.scene.views.values() if view.obj.display.visible]
        return np.vstack(parts) if parts else None
