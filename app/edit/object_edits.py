"""Edits of the design that are not one field of a panel: deleting the selected points,
adding objects (beside what is there) — each one command on the undo stack."""
from __future__ import annotations

from typing import Callable

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QWidget

from app.messages import Messages
from app.model.commands import AddObject, RemoveObject, ReplaceObject
from app.model.document import Document
from app.panels.add_dialog import AddDialog, build_object, offset
from core.design.model import PALETTE, DesignObject
from core.edit.curve_edits import remove_point
from core.errors import SplineError


class ObjectEdits:
    def __init__(self, doc: Document, undo: QUndoStack, messages: Messages, parent: QWidget,
                 visible_points: Callable[[], np.ndarray | None], fit: Callable[[], None]) -> None:
        self.doc, self.undo, self.messages, self.parent = doc, undo, messages, parent
        self.visible_points, self.fit = visible_points, fit

    def delete_selected_points(self) -> None:
        """Delete the selected control points of a curve (refused, with the reason, when the
        degree needs more points); on a surface, rows and columns are deleted instead."""
        obj, keys = self.doc.selected_object(), self.doc.selected_points
        if obj is not None and len(obj.directions) == 2:
            self.messages.notify("On a surface, delete a whole row or column (Properties › Control net)")
            return
        if obj is None or not keys:
            self.messages.notify("Select a control point to delete")
            return
        if not obj.directions:                      # a point object's one point is the object
            assert self.doc.selected_id is not None
            self.undo.push(RemoveObject(self.doc, self.doc.selected_id))
            return
        try:
            curve = obj.geometry
            for index in sorted((int(k) for k in keys), reverse=True):
                curve = remove_point(curve, index)
            new = obj.with_geometry(curve)
        except SplineError as exc:
            self.messages.notify(str(exc))
            return
        object_id = self.doc.selected_id
        assert object_id is not None
        text = f"Delete point {keys[0]}" if len(keys) == 1 else f"Delete {len(keys)} points"
        self.undo.push(ReplaceObject(self.doc, object_id, obj, new, text))
        self.doc.select(object_id, None)

    def add_object(self, kind: str, obj: DesignObject | None = None) -> None:
        """Add a new object of ``kind`` (see ``KINDS``) beside what the scene already shows."""
        if obj is None:
            colour = PALETTE[len(self.doc.ids()) % len(PALETTE)]
            obj = build_object(kind, self.doc.unique_name(_base_name(kind)), colour)
        existing = self.visible_points()
        if existing is not None:
            new_points = obj.points3d()
            shift = np.array([existing[:, 0].max() - new_points[:, 0].min() + 1.5, 0.0, 0.0])
            obj = offset(obj, shift)
        self.undo.push(AddObject(self.doc, obj, f"Add {kind.lower()}"))
        self.fit()

    def add_object_dialog(self) -> None:
        dialog = AddDialog(self.parent, len(self.doc.ids()))
        if dialog.exec() != AddDialog.DialogCode.Accepted:
            return
        kind = dialog.kind.currentText()
        try:
            obj = dialog.result_object(self.doc.unique_name(_base_name(kind)))
        except SplineError as exc:
            self.messages.show_error("Cannot add the object", [str(exc)])
            return
        self.add_object(kind, obj)


def _base_name(kind: str) -> str:
    """Names say what an object is, never its mutable state (point counts go stale)."""
    return "curve" if kind == "Curve" else kind.split(" (")[0].lower()
