"""Add › Natural Cubic, Hermite, Catmull-Rom, Cubic Through Four Points: the seeds' classic
cubics through the selected curve's control points (or a gentle wave when no curve is
selected), each added as an editable B-spline in one undo step."""
from __future__ import annotations

from collections.abc import Callable

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QMessageBox, QWidget

from app.model.commands import AddObject
from app.model.document import Document
from core import BSplineCurve, SplineError, catmull_rom, cubic_through_four, hermite, natural_cubic
from core.design.model import CurveObject

#: data points of the constructions when no curve is selected (a gentle wave)
DEFAULT_POINTS = np.array([[0, 0, 0], [1, 1.5, 0], [2, 0.5, 0], [3, 2, 0], [4, 0, 0], [5, 1, 0]], float)
NAMES = {"natural": "Natural cubic", "hermite": "Hermite", "catmull_rom": "Catmull-Rom",
         "four": "Cubic through four points"}


def central_tangents(points: np.ndarray, params: np.ndarray) -> np.ndarray:
    """Finite-difference tangents for the Hermite construction (one-sided at the ends)."""
    return np.gradient(points, params, axis=0)


def construct(kind: str, points: np.ndarray) -> BSplineCurve:
    if kind == "natural":
        return natural_cubic(points)
    if kind == "hermite":
        params = np.linspace(0.0, 1.0, points.shape[0])
        return hermite(points, central_tangents(points, params), params)
    if kind == "catmull_rom":
        return catmull_rom(points, ends="reflected")
    return cubic_through_four(points[:4])


def add_construction(doc: Document, undo: QUndoStack, notify: Callable[[str], None], parent: QWidget,
                     kind: str) -> None:
    obj = doc.selected_object()
    points = obj.geometry.control_points if obj is not None and len(obj.directions) == 1 else DEFAULT_POINTS
    try:
        curve = construct(kind, np.asarray(points, float))
    except SplineError as error:
        notify(str(error))
        QMessageBox(QMessageBox.Icon.Warning, f"Add {NAMES[kind]}", str(error), QMessageBox.StandardButton.Ok,
                    parent).exec()
        return
    name = doc.unique_name(NAMES[kind])
    undo.push(AddObject(doc, CurveObject(name, curve), f"Add {name}"))
    notify(f"Added {name}")
