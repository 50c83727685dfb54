"""Applying an affine map to what is selected: the selected control points of the current
object when points are selected, else every selected object — one undo step either way.

The maps are exact (core.transforms: control points mapped, weights and knots kept, The NURBS
Book §3.2 P3.6 / §4.2 P4.6). A whole curve's tube radii follow :func:`core.transforms.radius_scale`.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtGui import QUndoStack

from app.model.commands import ReplaceObject
from app.model.document import Document
from core.design.model import DesignObject, PointObject, with_display
from core.transforms import map_points, radius_scale, transform, transform_points


def targets(doc: Document) -> tuple[list[int], tuple[Any, ...]]:
    """(object ids, point keys): the current object and its selected points when points are
    selected, else the selected objects and no keys."""
    if doc.selected_id is not None and doc.selected_points:
        return [doc.selected_id], tuple(doc.selected_points)
    return [i for i in doc.selected_ids if i in doc], ()


def has_targets(doc: Document) -> bool:
    ids, _ = targets(doc)
    return bool(ids)


def selection_points(doc: Document) -> np.ndarray:
    """The 3-D points (n, 3) a transform would move (selected points, or all points of the
    selected objects)."""
    ids, keys = targets(doc)
    if not ids:
        return np.zeros((0, 3))
    if keys:
        obj = doc.object(ids[0])
        points = obj.points3d()
        if len(keys) == len(points) and len(obj.directions) == 1:     # every point (Ctrl+A)
            return points
        return points[[obj.flat_of(k) for k in keys]]
    return np.vstack([doc.object(i).points3d() for i in ids])


def selection_centre(doc: Document) -> np.ndarray:
    """The centre of the selection's bounding box (the origin when nothing is selected)."""
    pts = selection_points(doc)
    if not len(pts):
        return np.zeros(3)
    return 0.5 * (pts.min(axis=0) + pts.max(axis=0))


def mapped_object(obj: DesignObject, matrix: np.ndarray, keys: tuple[Any, ...]) -> DesignObject:
    if isinstance(obj, PointObject):      # its one point, mapped as a control point is
        return obj.with_location(map_points(obj.points3d(), matrix)[0])
    geometry: Any = obj.geometry          # a curve or a surface: the maps keep the kind
    if keys:
        indices = [obj.key_of(obj.flat_of(k)) for k in keys]
        return obj.with_geometry(transform_points(geometry, indices, matrix))
    new: DesignObject = obj.with_geometry(transform(geometry, matrix))
    display = new.display
    factor = radius_scale(matrix)
    if getattr(display, "tube_radius", 0.0) and factor != 1.0:
        radii = display.radii  # type: ignore[union-attr]
        new = with_display(new, tube_radius=display.tube_radius * factor,  # type: ignore[union-attr]
                           radii=None if radii is None else tuple(r * factor for r in radii))
    return new


def apply_matrix(doc: Document, undo: QUndoStack, matrix: np.ndarray, text: str) -> int:
    """Map the selection by ``matrix`` as one undo step; returns how many objects changed.
    Every new object is made before anything is pushed, so a refused map changes nothing."""
    ids, keys = targets(doc)
    changes = [(i, doc.object(i), mapped_object(doc.object(i), matrix, keys)) for i in ids]
    if not changes:
        return 0
    if len(changes) == 1:
        i, old, new = changes[0]
        undo.push(ReplaceObject(doc, i, old, new, text))
        return 1
    undo.beginMacro(text)
    try:
        for i, old, new in changes:
            undo.push(ReplaceObject(doc, i, old, new, text))
    finally:
        undo.endMacro()
    return len(changes)
