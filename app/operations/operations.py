"""The Curve and Surface menus: the operations of :mod:`core.ops`, written once over an axis.

A curve is axis 0; a surface has u (0) and v (1). Each operation — insert a knot (with a
multiplicity), remove a knot, elevate or reduce the degree, split, decompose into Bézier form,
reverse — acts on the selected object along ``axis`` and pushes ONE undo step: a
``ReplaceObject`` (a split: a ``ReplaceObject`` and an ``AddObject`` in one macro). An
approximating operation (removal, reduction) shows its deviation and the new shape over the old
*before* it is applied, and is refused above the user's tolerance. Qt only, no pyvista.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

import numpy as np
from PyQt6.QtCore import QObject
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QMessageBox, QWidget

from app.messages import beside_the_view
from app.model.commands import AddObject, RemoveObject, ReplaceObject
from app.model.document import Document
from core import (
    SplineError,
    bezier_form,
    elevate_degree,
    insert_knot,
    reduce_degree,
    remove_knot,
    reverse,
    split,
    to_bezier,
)
from core.design.model import PALETTE, DesignObject, following_colour, with_display
from core.geometry.direction import Direction

from .dialogs import ask_item, ask_knot, ask_number, ask_parameter


def removable_knots(direction: Direction) -> list[float]:
    """Distinct knots a removal may take: inside the domain, or all of one period when closed."""
    p, t = direction.degree, direction.knots
    low, high = direction.domain
    if direction.mode == "closed":
        return [float(v) for v in np.unique(t[p:p + direction.n_user])]
    return [float(v) for v in np.unique(t[(t > low) & (t < high)])]


def geometry(obj: DesignObject) -> Any:
    """The object's curve or surface: the operations of core.ops take either, along an axis."""
    return obj.geometry


def in_direction(obj: DesignObject, axis: int) -> str:
    """" in u" for a surface's axis, "" for a curve: the words that end a command's name."""
    return f" in {'uv'[axis]}" if len(obj.directions) == 2 else ""


class Operations(QObject):
    """Acts on the selected object of ``doc`` along an axis; ``notify`` shows a one-line message,
    ``parent`` owns the dialogs. ``tolerance`` is the largest deviation (model units, relative
    to nothing) a knot removal or degree reduction may cause; *Set Tolerance…* changes it."""

    def __init__(self, doc: Document, undo: QUndoStack, notify: Callable[[str], None], parent: QWidget) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc, self.undo, self.notify, self.parent_widget = doc, undo, notify, parent

    @property
    def tolerance(self) -> float:
        """The document's removal tolerance, shared with the knot rulers."""
        return self.doc.tolerance

    @tolerance.setter
    def tolerance(self, value: float) -> None:
        self.doc.tolerance = float(value)

    # ------------------------------------------------------------------ helpers
    def _selected(self, axis: int) -> tuple[int, DesignObject] | None:
        obj, object_id = self.doc.selected_object(), self.doc.selected_id
        if obj is None or object_id is None or axis >= len(obj.directions):
            self.notify("Select a surface first" if axis else "Select a curve first")
            return None
        return object_id, obj

    def _replace(self, object_id: int, old: DesignObject, geometry: Any, text: str) -> None:
        self.undo.push(ReplaceObject(self.doc, object_id, old, old.with_geometry(geometry), text))
        self.notify(text)

    def _refuse(self, title: str, text: str) -> None:
        self.notify(text)
        QMessageBox(QMessageBox.Icon.Warning, title, text, QMessageBox.StandardButton.Ok, self.parent_widget).exec()

    def _confirm(self, title: str, text: str) -> bool:
        box = QMessageBox(QMessageBox.Icon.Question, title, text,
                          QMessageBox.StandardButton.Ok | QMessageBox.StandardButton.Cancel, self.parent_widget)
        beside_the_view(box, self.parent_widget)            # the preview it asks about stays in sight
        return box.exec() == QMessageBox.StandardButton.Ok

    def _approximation(self, title: str, object_id: int, obj: DesignObject, result: Any,
                       deviation: float, what: str) -> None:
        """Show the deviation, refuse above the tolerance, else show the result and ask."""
        message = f"{what} moves the shape by up to {deviation:.3g} (tolerance {self.tolerance:.3g})"
        self.notify(message)
        if deviation > self.tolerance:
            self._refuse(title, f"{message}: refused. Raise the tolerance to allow it.")
            return
        if deviation > 1e-12 * max(1.0, float(np.abs(obj.points3d()).max())):
            with self.doc.previewing(obj.with_geometry(result)):        # the new shape over the old
                if not self._confirm(title, f"{message}. Apply?"):
                    return
        self._replace(object_id, obj, result, f"{what} (deviation {deviation:.3g})")

    def _run(self, title: str, make: Callable[[], Any]) -> Any:
        try:
            return make()
        except SplineError as error:
            self._refuse(title, str(error))
            return None

    # ------------------------------------------------------------------ operations
    def insert_knot(self, axis: int = 0, value: float | None = None, times: int | None = None) -> None:
        """Insert a knot (A5.1) at ``value`` ``times`` times; asked for when None (the menu), given
        by the view's context menu."""
        selected = self._selected(axis)
        if selected is None:
            return
        object_id, obj = selected
        direction = obj.directions[axis]
        title = f"Insert Knot{in_direction(obj, axis)}"
        if value is None or times is None:
            asked = ask_knot(self.parent_widget, title, direction, value)
            if asked is None:
                return
            value, times = asked
        result = self._run(title, lambda: insert_knot(geometry(obj), value, times=times, axis=axis))
        if result is not None:
            label = f" x{times}" if times > 1 else ""
            self._replace(object_id, obj, result, f"Insert knot {value:.6g}{label}{in_direction(obj, axis)}")

    def remove_knot(self, axis: int = 0) -> None:
        """Remove a knot (A5.8): exact when the shape allows, else the best fit after asking."""
        selected = self._selected(axis)
        if selected is None:
            return
        object_id, obj = selected
        title = f"Remove Knot{in_direction(obj, axis)}"
        knots = removable_knots(obj.directions[axis])
        if not knots:
            self._refuse(title, f"{obj.name} has no interior knot to remove{in_direction(obj, axis)}")
            return
        index = ask_item(self.parent_widget, title, "Knot to remove:", [repr(v) for v in knots])
        if index is None:
            return
        found = self._run(title, lambda: remove_knot(geometry(obj), knots[index], tolerance=None, axis=axis))
        if found is not None:
            result, deviation = found
            self._approximation(title, object_id, obj, result, deviation,
                                f"Remove knot {knots[index]:.6g}{in_direction(obj, axis)}")

    def elevate(self, axis: int = 0) -> None:
        """Raise the degree by one (A5.9, exact)."""
        selected = self._selected(axis)
        if selected is None:
            return
        object_id, obj = selected
        result = self._run("Elevate Degree", lambda: elevate_degree(geometry(obj), axis=axis))
        if result is not None:
            degree = obj.with_geometry(result).directions[axis].degree
            self._replace(object_id, obj, result, f"Elevate degree{in_direction(obj, axis)} to {degree}")

    def reduce(self, axis: int = 0) -> None:
        """Lower the degree by one, showing the deviation first."""
        selected = self._selected(axis)
        if selected is None:
            return
        object_id, obj = selected
        found = self._run("Reduce Degree", lambda: reduce_degree(geometry(obj), axis=axis))
        if found is not None:
            result, deviation = found
            degree = obj.directions[axis].degree - 1
            self._approximation("Reduce Degree", object_id, obj, result, deviation,
                                f"Reduce degree{in_direction(obj, axis)} to {degree}")

    def split(self, axis: int = 0, value: float | None = None) -> None:
        """Cut into two objects at ``value`` (asked for when None)."""
        selected = self._selected(axis)
        if selected is None:
            return
        object_id, obj = selected
        title = f"Split{in_direction(obj, axis)}"
        if value is None:
            value = ask_parameter(self.parent_widget, title, obj.directions[axis], "Cut at")
            if value is None:
                return
        pieces = self._run(title, lambda: split(geometry(obj), value, axis=axis))
        if pieces is None:
            return
        first, second = pieces
        text = f"Split {obj.name}{in_direction(obj, axis)} at {value:.6g}"
        # the second half in the palette colour after the first's, so the halves are told apart
        other = replace(with_display(obj.with_geometry(second), color=following_colour(obj.display.color)),
                        name=self.doc.unique_name(obj.name))
        self.undo.beginMacro(text)
        self.undo.push(ReplaceObject(self.doc, object_id, obj, obj.with_geometry(first), text))
        self.undo.push(AddObject(self.doc, other, text, self.doc.index_of(object_id) + 1))
        self.undo.endMacro()
        self.notify(text)

    def decompose(self, axis: int = 0) -> None:
        """Every knot to multiplicity p (A5.6): the points become each span's Bézier points."""
        selected = self._selected(axis)
        if selected is None:
            return
        object_id, obj = selected
        result = self._run("Bézier Form", lambda: bezier_form(geometry(obj), axis=axis))
        if result is not None:
            direction = obj.with_geometry(result).directions[axis]
            spans = len(np.unique(direction.knots[direction.degree:direction.stored_count + 1])) - 1
            pieces = max(1, spans)
            self._replace(object_id, obj, result, f"Bézier form{in_direction(obj, axis)}: {pieces} segments")

    def explode(self, axis: int = 0) -> None:
        """The curve's Bézier segments (A5.6) as separate objects, each its own palette colour,
        replacing the curve: one undo step."""
        selected = self._selected(axis)
        if selected is None or axis != 0 or len(selected[1].directions) != 1:
            return
        object_id, obj = selected
        pieces = self._run("Explode into Bézier Segments", lambda: to_bezier(geometry(obj)))
        if not pieces:
            return
        text = f"Explode {obj.name} into {len(pieces)} Bézier segments"
        index = self.doc.index_of(object_id)
        self.undo.beginMacro(text)
        self.undo.push(RemoveObject(self.doc, object_id))
        for k, piece in enumerate(pieces):
            colour = PALETTE[(index + k) % len(PALETTE)]
            segment = replace(with_display(obj.with_geometry(piece), color=colour),
                              name=self.doc.unique_name(f"{obj.name} {k + 1}"))
            self.undo.push(AddObject(self.doc, segment, text, index + k))
        self.undo.endMacro()
        self.notify(text)

    def reverse(self, axis: int = 0) -> None:
        selected = self._selected(axis)
        if selected is not None:
            object_id, obj = selected
            self._replace(object_id, obj, reverse(geometry(obj), axis=axis), f"Reverse{in_direction(obj, axis)}")

    def ask_tolerance(self) -> None:
        value = ask_number(self.parent_widget, "Tolerance", "Largest deviation allowed (model units):",
                           self.tolerance, 0.0, 1e9)
        if value is not None:
            self.tolerance = value
            self.notify(f"Tolerance {value:.3g}")
