"""Edit › Cut / Copy / Paste (Ctrl+X / C / V) through the system clipboard.

Copy puts the selected control points of the current object on the clipboard as ``x y z``
lines (text/plain); with every point of the object selected (Ctrl+A), or no point selected,
the selected objects as design-file text, under both :data:`~app.clipboard.payload.MIME` and
text/plain (a paste works between two editors and into a text editor). Cut copies, then
deletes what it copied (one undo step).

Paste reads the clipboard's own MIME type first, else its plain text, and validates it like a
file (:func:`app.clipboard.payload.parse`):

* objects are added after the design's, renamed ``name 2``, ``name 3``... where a name is taken,
  and selected;
* points are appended to the current curve (as control points, after its last one); with no
  current curve (nothing, or a surface, is current) they become a new cubic curve through them
  (interpolated, chord-length; degree 1 or 2 for two or three points).

Each paste is one undo step; refused content changes nothing and says why on the status line.
"""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

import numpy as np
from PyQt6.QtCore import QMimeData
from PyQt6.QtGui import QClipboard
from PyQt6.QtWidgets import QApplication

from app.actions import ALWAYS, ActionSpec, Rule, Std
from app.editor import EditorContext, Feature
from app.model.commands import AddObject, RemoveObject, ReplaceObject
from core.construct.fitting import interpolate
from core.design.model import CurveObject
from core.edit.curve_edits import insert_point
from core.errors import SplineError

from .payload import MIME, ClipboardError, objects_text, parse, points_text

SOMETHING = Rule("selected objects or points", lambda doc: bool(doc.selected_ids) or bool(doc.selected_points))


def plural(count: int, noun: str) -> str:
    """"1 point", "3 points"."""
    return f"{count} {noun}" if count == 1 else f"{count} {noun}s"


class Clipboard:
    def __init__(self, ctx: EditorContext, delete_points: Callable[[], None]) -> None:
        self.ctx, self.doc, self.undo = ctx, ctx.doc, ctx.undo
        self.delete_points = delete_points

    @staticmethod
    def system() -> QClipboard:
        board = QApplication.clipboard()
        assert board is not None
        return board

    # ------------------------------------------------------------------ copy / cut
    def copies_points(self) -> bool:
        """Whether Copy takes points (some, not all, points of the current object are
        selected); with every point selected (Ctrl+A) it takes the object, as Rhino does."""
        doc = self.doc
        obj = doc.selected_object()
        if obj is None or not doc.selected_points:
            return False
        return len(set(doc.selected_points)) < obj.points3d().shape[0]

    def copy(self, verb: str = "Copied") -> str | None:
        """Put the selection on the clipboard; returns what was put there (None: nothing)."""
        doc = self.doc
        obj = doc.selected_object()
        data = QMimeData()
        whole = obj is not None and doc.selected_points and not self.copies_points()
        if obj is not None and self.copies_points():
            pts = obj.points3d()[[obj.flat_of(k) for k in doc.selected_points]]
            text = points_text(pts)
            data.setText(text)
            what = plural(len(pts), "point")
        elif doc.selected_ids or whole:
            objects = doc.selected_objects() if doc.selected_ids or obj is None else [obj]
            text = objects_text(objects)
            data.setData(MIME, text.encode("utf-8"))
            data.setText(text)
            what = plural(len(objects), "object") if len(objects) > 1 else objects[0].name
        else:
            self.ctx.notify("Select objects or points to copy")
            return None
        self.system().setMimeData(data)
        self.ctx.notify(f"{verb} {what}")
        return text

    def cut(self) -> None:
        doc = self.doc
        obj = doc.selected_object()
        points = self.copies_points()
        if points and obj is not None and len(obj.directions) == 2:
            self.ctx.notify("Cut points of a surface: delete a whole row or column (Properties › Control net)")
            return
        if self.copy("Cut") is None:
            return
        if points:
            self.delete_points()
            return
        ids = list(doc.selected_ids) or ([] if doc.selected_id is None else [doc.selected_id])
        self.undo.beginMacro(f"Cut {len(ids)} objects" if len(ids) > 1 else f"Cut {doc.object(ids[0]).name}")
        for object_id in ids:
            self.undo.push(RemoveObject(doc, object_id))
        self.undo.endMacro()

    # ------------------------------------------------------------------ paste
    def clipboard_text(self) -> str:
        data = self.system().mimeData()
        if data is None:
            return ""
        if data.hasFormat(MIME):
            return bytes(data.data(MIME)).decode("utf-8", errors="replace")
        return data.text() if data.hasText() else ""

    def paste(self, text: str | None = None) -> bool:
        """Paste the clipboard (or ``text``); False, with the reason shown, when refused."""
        try:
            pasted = parse(self.clipboard_text() if text is None else text)
            if pasted.points is not None:
                return self._paste_points(pasted.points)
        except ClipboardError as exc:
            self.ctx.notify(f"Paste refused: {exc}")
            return False
        doc = self.doc
        self.undo.beginMacro(f"Paste {len(pasted.objects)} objects" if len(pasted.objects) > 1
                             else f"Paste {pasted.objects[0].name}")
        taken = set(doc.names())
        ids_before = set(doc.ids())
        for obj in pasted.objects:
            name = obj.name
            if name in taken:
                k = 2
                while f"{name} {k}" in taken:
                    k += 1
                name = f"{name} {k}"
            taken.add(name)
            self.undo.push(AddObject(doc, replace(obj, name=name), f"Paste {name}"))
        self.undo.endMacro()
        doc.select_objects([i for i in doc.ids() if i not in ids_before])
        count = len(pasted.objects)
        self.ctx.notify(f"Pasted {plural(count, 'object')}" if count > 1 else f"Pasted {name}")
        return True

    def _paste_points(self, points: np.ndarray) -> bool:
        doc = self.doc
        obj = doc.selected_object()
        if obj is not None and len(obj.directions) == 1:
            curve = obj.geometry
            if curve.dimension == 2 and points.shape[1] == 3 and np.any(points[:, 2] != 0):
                raise ClipboardError(f"clipboard: {obj.name} is a planar (x y) curve and the points have z "
                                     "values other than 0")
            try:
                for point in points:
                    curve = insert_point(curve, curve.control_points.shape[0], point)
                new = obj.with_geometry(curve)
            except SplineError as exc:
                raise ClipboardError(f"clipboard: the points cannot join {obj.name}: {exc}") from None
            object_id = doc.selected_id
            assert object_id is not None
            first = obj.geometry.control_points.shape[0]
            self.undo.push(ReplaceObject(doc, object_id, obj, new, f"Paste {plural(len(points), 'point')}"))
            doc.select_points(object_id, range(first, first + len(points)))
            self.ctx.notify(f"Pasted {plural(len(points), 'point')} after the last of {obj.name}")
            return True
        if len(points) < 2:
            raise ClipboardError("clipboard: a curve through pasted points needs at least 2 of them")
        try:
            curve = interpolate(points, min(3, len(points) - 1))
        except SplineError as exc:
            raise ClipboardError(f"clipboard: no curve through these points: {exc}") from None
        name = doc.unique_name("pasted curve")
        self.undo.push(AddObject(doc, CurveObject(name, curve), f"Paste {name}"))
        doc.select_objects((doc.ids()[-1],))
        self.ctx.notify(f"Pasted a curve through {len(points)} points")
        return True


def build(ctx: EditorContext, delete_points: Callable[[], None]) -> tuple[Feature, Clipboard]:
    clipboard = Clipboard(ctx, delete_points)
    specs = [
        ActionSpec("edit.cut", "Edit", "Cu&t", clipboard.cut, Std.Cut,
                   "Copy the selected points or objects to the clipboard and delete them", SOMETHING,
                   section="clipboard"),
        ActionSpec("edit.copy", "Edit", "&Copy", clipboard.copy, Std.Copy,
                   "Copy the selected points (x y z lines) or objects (design JSON) to the clipboard", SOMETHING,
                   section="clipboard"),
        ActionSpec("edit.paste", "Edit", "Past&e", clipboard.paste, Std.Paste,
                   "Paste objects, or x y z lines as points of the current curve (no curve: a curve through them)",
                   ALWAYS, section="clipboard"),
    ]
    return Feature(actions=specs), clipboard
