"""The Document: the design being edited, with narrow Qt signals.

Only commands (``app.commands``) change it, plus the drag preview, which moves points while the
mouse moves and is committed as one command on release. Signals fire only on a real change
(values are compared with ``==``, which is array-aware for geometry).
"""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QObject, pyqtSignal

from core.design import Camera, CurveObject, Design, DesignObject, SurfaceObject


def same_structure(a: DesignObject, b: DesignObject) -> bool:
    """True when only control point coordinates (or weights) differ, so a cached basis stays valid."""
    if isinstance(a, CurveObject) and isinstance(b, CurveObject):
        return a.curve.direction.same_as(b.curve.direction) and \
            a.curve.control_points.shape == b.curve.control_points.shape
    if isinstance(a, SurfaceObject) and isinstance(b, SurfaceObject):
        return all(da.same_as(db) and da.n_user == db.n_user
                   for da, db in zip(a.surface.directions, b.surface.directions))
    return False


class Document(QObject):
    """Objects by id, in display order, plus the selection (which is not undoable)."""

    object_added = pyqtSignal(int)
    object_removed = pyqtSignal(int)
    #: id, and what changed: "geometry", "display" or "name" (several may fire)
    object_changed = pyqtSignal(int, str)
    #: id and the indices of the only control points that moved (drag fast path)
    points_moved = pyqtSignal(int, list)
    selection_changed = pyqtSignal()
    reset = pyqtSignal()

    def __init__(self, design: Design | None = None) -> None:
        super().__init__()
        self._objects: dict[int, DesignObject] = {}
        self._order: list[int] = []
        self._next_id = 1
        self.camera: Camera | None = None
        self.selected_id: int | None = None
        self.selected_point: Any = None
        if design is not None:
            self.load(design)

    # ------------------------------------------------------------------ reading
    def ids(self) -> list[int]:
        return list(self._order)

    def object(self, object_id: int) -> DesignObject:
        return self._objects[object_id]

    def __contains__(self, object_id: Any) -> bool:
        return object_id in self._objects

    def index_of(self, object_id: int) -> int:
        return self._order.index(object_id)

    def names(self) -> set[str]:
        return {o.name for o in self._objects.values()}

    def unique_name(self, base: str) -> str:
        names = self.names()
        if base not in names:
            return base
        k = 2
        while f"{base} {k}" in names:
            k += 1
        return f"{base} {k}"

    def design(self) -> Design:
        return Design(tuple(self._objects[i] for i in self._order), self.camera)

    def selected_object(self) -> DesignObject | None:
        return None if self.selected_id is None else self._objects.get(self.selected_id)

    # ------------------------------------------------------------------ changing (commands only)
    def load(self, design: Design) -> None:
        """Replace everything (New / Open); not undoable."""
        self._objects.clear()
        self._order.clear()
        for obj in design.objects:
            self._objects[self._next_id] = obj
            self._order.append(self._next_id)
            self._next_id += 1
        self.camera = design.camera
        self.selected_id = self._order[0] if self._order else None
        self.selected_point = None
        self.reset.emit()
        self.selection_changed.emit()

    def set_object(self, object_id: int, obj: DesignObject, moved: list[Any] | None = None) -> bool:
        """Replace an object's value; returns whether anything changed."""
        old = self._objects[object_id]
        if old == obj:
            return False
        self._objects[object_id] = obj
        self._clamp_selection(object_id)
        if old.name != obj.name:
            self.object_changed.emit(object_id, "name")
        if old.display != obj.display:
            self.object_changed.emit(object_id, "display")
        geometry_old = old.curve if isinstance(old, CurveObject) else old.surface
        geometry_new = obj.curve if isinstance(obj, CurveObject) else obj.surface
        if geometry_old != geometry_new:
            if moved is not None and same_structure(old, obj):
                self.points_moved.emit(object_id, list(moved))
            else:
                self.object_changed.emit(object_id, "geometry")
        return True

    def insert_object(self, obj: DesignObject, index: int | None = None, object_id: int | None = None) -> int:
        if object_id is None:
            object_id = self._next_id
        self._next_id = max(self._next_id, object_id + 1)
        self._objects[object_id] = obj
        self._order.insert(len(self._order) if index is None else index, object_id)
        self.object_added.emit(object_id)
        return object_id

    def remove_object(self, object_id: int) -> tuple[int, DesignObject]:
        index = self._order.index(object_id)
        obj = self._objects.pop(object_id)
        self._order.remove(object_id)
        if self.selected_id == object_id:
            self.selected_id = self._order[min(index, len(self._order) - 1)] if self._order else None
            self.selected_point = None
            self.selection_changed.emit()
        self.object_removed.emit(object_id)
        return index, obj

    # ------------------------------------------------------------------ selection
    def select(self, object_id: int | None, point: Any = None) -> None:
        if object_id == self.selected_id and point == self.selected_point:
            return
        self.selected_id = object_id
        self.selected_point = point
        self.selection_changed.emit()

    def _clamp_selection(self, object_id: int) -> None:
        if self.selected_id != object_id or self.selected_point is None:
            return
        obj = self._objects[object_id]
        if isinstance(obj, CurveObject):
            if not isinstance(self.selected_point, int) or self.selected_point >= obj.curve.control_points.shape[0]:
                self.select(object_id, None)
        elif isinstance(obj, SurfaceObject):
            nu, nv = obj.surface.control_net.shape[:2]
            i, j = self.selected_point
            if i >= nu or j >= nv:
                self.select(object_id, None)
