"""The Surface menu: the operations of :mod:`core.ops` along one direction (u or v) of the
selected surface — elevate the degree (A5.9, exact), split into two objects at a parameter,
reverse — each one step on the undo stack. Knot insertion and removal per direction are on the
knot rulers of the surface's properties."""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

from PyQt6.QtCore import QObject
from PyQt6.QtGui import QAction, QUndoStack
from PyQt6.QtWidgets import QInputDialog, QWidget

from core.design.model import SurfaceObject
from core.errors import SplineError
from core.ops import elevate_degree, reverse, split

from .commands import AddObject, ReplaceObject
from .document import Document


class SurfaceOperations(QObject):
    def __init__(self, doc: Document, undo: QUndoStack, notify: Callable[[str], None],
                 parent_widget: Callable[[], QWidget | None]) -> None:
        super().__init__()
        self.doc, self.undo, self.notify, self.parent_widget = doc, undo, notify, parent_widget
        self.actions: list[QAction] = []
        for axis, name in ((0, "u"), (1, "v")):
            for text, slot, tip in (
                    (f"&Elevate Degree in {name}", lambda a=axis: self.elevate(a),
                     f"Raise the degree in {name} by one (shape kept)"),
                    (f"&Split in {name} at…", lambda a=axis: self.split(a),
                     f"Cut the surface in two objects at a typed {name} parameter"),
                    (f"Re&verse {name}", lambda a=axis: self.reverse(a),
                     f"Traverse {name} the other way (shape kept)")):
                action = QAction(text, self)
                action.setStatusTip(tip)
                action.setToolTip(tip)
                action.triggered.connect(lambda _checked=False, s=slot: s())
                self.actions.append(action)
        doc.selection_changed.connect(self.update_enabled)
        doc.reset.connect(self.update_enabled)
        self.update_enabled()

    def update_enabled(self) -> None:
        on = isinstance(self.doc.selected_object(), SurfaceObject)
        for action in self.actions:
            action.setEnabled(on)

    def _selected(self) -> tuple[int, SurfaceObject] | None:
        obj, object_id = self.doc.selected_object(), self.doc.selected_id
        if not isinstance(obj, SurfaceObject) or object_id is None:
            self.notify("Select a surface first")
            return None
        return object_id, obj

    def elevate(self, axis: int) -> None:
        selected = self._selected()
        if selected is None:
            return
        object_id, obj = selected
        try:
            surface = elevate_degree(obj.surface, axis=axis)
        except SplineError as error:
            self.notify(str(error))
            return
        name = "uv"[axis]
        self.undo.push(ReplaceObject(self.doc, object_id, obj, obj.with_geometry(surface),
                                     f"Elevate degree in {name} to {surface.degree[axis]}"))

    def reverse(self, axis: int) -> None:
        selected = self._selected()
        if selected is not None:
            object_id, obj = selected
            self.undo.push(ReplaceObject(self.doc, object_id, obj, obj.with_geometry(reverse(obj.surface, axis=axis)),
                                         f"Reverse {'uv'[axis]}"))

    def split(self, axis: int, value: float | None = None) -> None:
        """Cut in direction ``axis`` at ``value`` (asked for when None) into two objects."""
        selected = self._selected()
        if selected is None:
            return
        object_id, obj = selected
        low, high = obj.surface.domain[axis]
        name = "uv"[axis]
        if value is None:
            value, ok = QInputDialog.getDouble(self.parent_widget(), f"Split in {name}",
                                               f"Cut at a {name} parameter in ({low:g}, {high:g}):",
                                               0.5 * (low + high), low, high, 6)
            if not ok:
                return
        try:
            first, second = split(obj.surface, value, axis=axis)
        except SplineError as error:
            self.notify(str(error))
            return
        text = f"Split {obj.name} in {name} at {value:.4g}"
        self.undo.beginMacro(text)
        self.undo.push(ReplaceObject(self.doc, object_id, obj, obj.with_geometry(first), text))
        other = replace(obj.with_geometry(second), name=self.doc.unique_name(obj.name))
        self.undo.push(AddObject(self.doc, other, text, self.doc.index_of(object_id) + 1))
        self.undo.endMacro()
        self.notify(text)
