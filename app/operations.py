"""The Curve menu's geometry operations (issue 11) and the Add menu's cubic constructions, as
QActions. Each applied operation pushes ONE undo step through :mod:`app.commands`: a
``ReplaceObject`` (or, for a split, a ``ReplaceObject`` and an ``AddObject`` inside one macro).

The maths is :mod:`core`; this module asks for the values (a typed knot, the knot to remove),
shows the deviation of an approximating operation *before* applying it, refuses it above the
user's tolerance, and reports through ``notify`` (the status bar). Qt only, no pyvista.

Wiring (in the main window)::

    ops = CurveOperations(doc, undo, notify=statusBar().showMessage, parent_widget=lambda: window)
    curve_menu = menuBar().addMenu("&Curve"); curve_menu.addActions(ops.curve_actions())
    add_menu.addActions(ops.add_actions())
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np
from PyQt6.QtCore import QObject
from PyQt6.QtGui import QAction, QUndoStack
from PyQt6.QtWidgets import QInputDialog, QMessageBox, QWidget

from core import (
    BSplineCurve,
    SplineError,
    bezier_form,
    catmull_rom,
    cubic_through_four,
    elevate_degree,
    hermite,
    insert_knot,
    natural_cubic,
    reduce_degree,
    remove_knot,
    reverse,
    split,
)
from core.design.model import CurveObject

from .commands import AddObject, ReplaceObject
from .document import Document

#: data points of the Add constructions when no curve is selected (a gentle wave)
DEFAULT_POINTS = np.array([[0, 0, 0], [1, 1.5, 0], [2, 0.5, 0], [3, 2, 0], [4, 0, 0], [5, 1, 0]], float)


def removable_knots(curve: BSplineCurve) -> list[float]:
    """Distinct knots a removal may take: inside the domain, or all of one period when closed."""
    p, t = curve.degree, curve.knots
    low, high = curve.domain
    if curve.mode == "closed":
        return [float(v) for v in np.unique(t[p:p + curve.control_points.shape[0]])]
    return [float(v) for v in np.unique(t[(t > low) & (t < high)])]


def central_tangents(points: np.ndarray, params: np.ndarray) -> np.ndarray:
    """Finite-difference tangents for the Hermite construction (one-sided at the ends)."""
    return np.gradient(points, params, axis=0)


class CurveOperations(QObject):
    """Builds the actions; each acts on the selected curve of ``doc``.

    ``notify`` shows a one-line message (status bar); ``parent_widget`` returns the widget the
    dialogs belong to. ``tolerance`` is the largest deviation (model units) a knot removal or
    degree reduction may cause; *Set Tolerance…* changes it.
    """

    def __init__(self, doc: Document, undo: QUndoStack, notify: Callable[[str], None],
                 parent_widget: Callable[[], QWidget | None], tolerance: float = 1e-3) -> None:
        super().__init__()
        self.doc, self.undo, self.notify, self.parent_widget = doc, undo, notify, parent_widget
        self.tolerance = tolerance
        self.actions: dict[str, QAction] = {}
        for key, text, slot, tip in (
            ("insert_knot", "&Insert Knot…", self.insert_knot, "Insert a knot at a typed value (shape kept)"),
            ("remove_knot", "&Remove Knot…", self.remove_knot, "Remove a knot, showing the deviation first"),
            ("elevate", "&Elevate Degree", self.elevate, "Raise the degree by one (shape kept)"),
            ("reduce", "Re&duce Degree…", self.reduce, "Lower the degree by one, showing the deviation first"),
            ("split", "&Split at…", self.split, "Cut the curve in two objects at a typed parameter"),
            ("bezier", "Decompose into &Bézier Segments", self.decompose,
             "Every knot to multiplicity p: the control points become the Bézier points of each span"),
            ("reverse", "Re&verse", self.reverse, "Traverse the curve the other way (shape kept)"),
            ("tolerance", "Set &Tolerance…", self.ask_tolerance, "Largest deviation a removal or reduction may cause"),
            ("add_natural", "&Natural Cubic", lambda: self.add_construction("natural"),
             "Natural cubic spline through the selected curve's points"),
            ("add_hermite", "&Hermite", lambda: self.add_construction("hermite"),
             "Hermite cubic through the selected curve's points, tangents by finite differences"),
            ("add_catmull_rom", "&Catmull-Rom", lambda: self.add_construction("catmull_rom"),
             "Catmull-Rom spline through the selected curve's points"),
            ("add_four", "Cubic Through &Four Points", lambda: self.add_construction("four"),
             "The cubic through the selected curve's first four points at u = 0, 1/3, 2/3, 1"),
        ):
            action = QAction(text, self)
            action.setStatusTip(tip)
            action.triggered.connect(lambda _=False, s=slot: s())
            self.actions[key] = action
        doc.selection_changed.connect(self.update_enabled)
        doc.object_changed.connect(lambda *_: self.update_enabled())
        doc.reset.connect(self.update_enabled)
        self.update_enabled()

    # ------------------------------------------------------------------ menus
    def curve_actions(self) -> list[QAction]:
        keys = ("insert_knot", "remove_knot", "elevate", "reduce", "split", "bezier", "reverse", "tolerance")
        return [self.actions[k] for k in keys]

    def add_actions(self) -> list[QAction]:
        return [self.actions[k] for k in ("add_natural", "add_hermite", "add_catmull_rom", "add_four")]

    def update_enabled(self) -> None:
        has_curve = isinstance(self.doc.selected_object(), CurveObject)
        for action in self.curve_actions()[:-1]:
            action.setEnabled(has_curve)

    # ------------------------------------------------------------------ helpers
    def _selected(self) -> tuple[int, CurveObject] | None:
        obj = self.doc.selected_object()
        if not isinstance(obj, CurveObject) or self.doc.selected_id is None:
            self.notify("Select a curve first")
            return None
        return self.doc.selected_id, obj

    def _replace(self, object_id: int, old: CurveObject, curve: BSplineCurve, text: str) -> None:
        self.undo.push(ReplaceObject(self.doc, object_id, old, old.with_geometry(curve), text))
        self.notify(text)

    def _ask_number(self, title: str, label: str, value: float, low: float, high: float) -> float | None:
        dialog = QInputDialog(self.parent_widget())
        dialog.setWindowTitle(title)
        dialog.setLabelText(label)
        dialog.setInputMode(QInputDialog.InputMode.DoubleInput)
        dialog.setDoubleDecimals(6)
        dialog.setDoubleRange(low, high)
        dialog.setDoubleValue(value)
        return dialog.doubleValue() if dialog.exec() else None

    def _ask_item(self, title: str, label: str, items: list[str]) -> int | None:
        dialog = QInputDialog(self.parent_widget())
        dialog.setWindowTitle(title)
        dialog.setLabelText(label)
        dialog.setComboBoxItems(items)
        dialog.setComboBoxEditable(False)
        return items.index(dialog.textValue()) if dialog.exec() else None

    def _confirm(self, title: str, text: str) -> bool:
        box = QMessageBox(QMessageBox.Icon.Question, title, text,
                          QMessageBox.StandardButton.Ok | QMessageBox.StandardButton.Cancel, self.parent_widget())
        return box.exec() == QMessageBox.StandardButton.Ok

    def _refuse(self, title: str, text: str) -> None:
        self.notify(text)
        QMessageBox(QMessageBox.Icon.Warning, title, text, QMessageBox.StandardButton.Ok, self.parent_widget()).exec()

    def _approximation(self, title: str, object_id: int, obj: CurveObject, result: BSplineCurve,
                       deviation: float, what: str) -> None:
        """Show the deviation, refuse above the tolerance, else ask and apply."""
        message = f"{what} moves the curve by up to {deviation:.3g} (tolerance {self.tolerance:.3g})"
        self.notify(message)
        if deviation > self.tolerance:
            self._refuse(title, f"{message}: refused. Raise the tolerance to allow it.")
        else:
            with self.doc.previewing(obj.with_geometry(result)):        # the new curve over the old
                accepted = self._confirm(title, f"{message}. Apply?")
            if accepted:
                self._replace(object_id, obj, result, f"{what} (deviation {deviation:.3g})")

    def _curve_and_parameter(self, title: str, prompt: str, value: float | None
                             ) -> tuple[int, CurveObject, float] | None:
        """The selected curve and a parameter of it: ``value``, or asked for (``prompt`` may name
        the domain as ``{low}`` / ``{high}``); None when there is no curve or the user cancels."""
        selected = self._selected()
        if selected is None:
            return None
        object_id, obj = selected
        low, high = obj.curve.domain
        if value is None:
            value = self._ask_number(title, prompt.format(low=low, high=high), 0.5 * (low + high), low, high)
        return None if value is None else (object_id, obj, value)

    # ------------------------------------------------------------------ operations
    def insert_knot(self, value: float | None = None) -> None:
        """Insert a knot at ``value`` (asked for when None: the menu; given: the view's context menu)."""
        chosen = self._curve_and_parameter("Insert Knot", "Knot value in [{low:g}, {high:g}]:", value)
        if chosen is None:
            return
        object_id, obj, value = chosen
        try:
            curve = insert_knot(obj.curve, value)
        except SplineError as error:
            self._refuse("Insert Knot", str(error))
            return
        self._replace(object_id, obj, curve, f"Insert knot {value:.4g}")

    def remove_knot(self) -> None:
        selected = self._selected()
        if selected is None:
            return
        object_id, obj = selected
        knots = removable_knots(obj.curve)
        if not knots:
            self._refuse("Remove Knot", "This curve has no interior knot to remove")
            return
        index = self._ask_item("Remove Knot", "Knot to remove:", [f"{v:.6g}" for v in knots])
        if index is None:
            return
        try:
            curve, deviation = remove_knot(obj.curve, knots[index], tolerance=None)
        except SplineError as error:
            self._refuse("Remove Knot", str(error))
            return
        self._approximation("Remove Knot", object_id, obj, curve, deviation, f"Remove knot {knots[index]:.4g}")

    def elevate(self) -> None:
        selected = self._selected()
        if selected is None:
            return
        object_id, obj = selected
        try:
            curve = elevate_degree(obj.curve)
        except SplineError as error:
            self._refuse("Elevate Degree", str(error))
            return
        self._replace(object_id, obj, curve, f"Elevate degree to {curve.degree}")

    def reduce(self) -> None:
        selected = self._selected()
        if selected is None:
            return
        object_id, obj = selected
        try:
            curve, deviation = reduce_degree(obj.curve)
        except SplineError as error:
            self._refuse("Reduce Degree", str(error))
            return
        self._approximation("Reduce Degree", object_id, obj, curve, deviation, f"Reduce degree to {curve.degree}")

    def split(self, value: float | None = None) -> None:
        """Cut the selected curve in two objects at ``value`` (asked for when None)."""
        chosen = self._curve_and_parameter("Split", "Cut at a parameter in ({low:g}, {high:g}):", value)
        if chosen is None:
            return
        object_id, obj, value = chosen
        try:
            left, right = split(obj.curve, value)
        except SplineError as error:
            self._refuse("Split", str(error))
            return
        second = replace(obj.with_geometry(right), name=self.doc.unique_name(obj.name))
        text = f"Split {obj.name} at {value:.4g}"
        self.undo.beginMacro(text)
        self.undo.push(ReplaceObject(self.doc, object_id, obj, obj.with_geometry(left), text))
        self.undo.push(AddObject(self.doc, second, text, self.doc.index_of(object_id) + 1))
        self.undo.endMacro()
        self.notify(text)

    def decompose(self) -> None:
        selected = self._selected()
        if selected is not None:
            object_id, obj = selected
            curve = bezier_form(obj.curve)
            pieces = (curve.control_points.shape[0] - 1) // curve.degree
            self._replace(object_id, obj, curve, f"Decompose into {pieces} Bézier segments")

    def reverse(self) -> None:
        selected = self._selected()
        if selected is not None:
            object_id, obj = selected
            self._replace(object_id, obj, reverse(obj.curve), "Reverse")

    def ask_tolerance(self) -> None:
        value = self._ask_number("Tolerance", "Largest deviation allowed (model units):", self.tolerance, 0.0, 1e9)
        if value is not None:
            self.tolerance = value
            self.notify(f"Tolerance {value:.3g}")

    # ------------------------------------------------------------------ constructions
    def add_construction(self, kind: str) -> None:
        obj = self.doc.selected_object()
        points = obj.curve.control_points if isinstance(obj, CurveObject) else DEFAULT_POINTS
        names = {"natural": "Natural cubic", "hermite": "Hermite", "catmull_rom": "Catmull-Rom",
                 "four": "Cubic through four points"}
        try:
            curve = self._construct(kind, np.asarray(points, float))
        except SplineError as error:
            self._refuse(f"Add {names[kind]}", str(error))
            return
        name = self.doc.unique_name(names[kind])
        self.undo.push(AddObject(self.doc, CurveObject(name, curve), f"Add {name}"))
        self.notify(f"Added {name}")

    @staticmethod
    def _construct(kind: str, points: np.ndarray) -> BSplineCurve:
        if kind == "natural":
            return natural_cubic(points)
        if kind == "hermite":
            params = np.linspace(0.0, 1.0, points.shape[0])
            return hermite(points, central_tangents(points, params), params)
        if kind == "catmull_rom":
            return catmull_rom(points, ends="reflected")
        return cubic_through_four(points[:4])
