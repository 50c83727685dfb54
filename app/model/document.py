"""The Document: the design being edited, with narrow Qt signals.

Only commands (``app.model.commands``) change it, plus the drag preview, which moves points while the
mouse moves and is committed as one command on release. Signals fire only on a real change
(values are compared with ``==``, which is array-aware for geometry).
"""
from __future__ import annotations

from contextlib import contextmanager
from typing import Any, Iterator

from PyQt6.QtCore import QObject, pyqtSignal

from core.design.model import Camera, Design, DesignObject, moved_keys
from core.errors import SplineError


class Document(QObject):
    """Objects by id, in display order, plus the selection (which is not undoable)."""

    object_added = pyqtSignal(int, arguments=["object_id"])
    object_removed = pyqtSignal(int, arguments=["object_id"])
    #: what changed of an object, each its own signal (several may fire for one edit): the
    #: geometry beyond a move of some points (degree, knots, mode, point count...), the display
    #: settings (a toggle re-evaluates nothing), the name
    geometry_changed = pyqtSignal(int, arguments=["object_id"])
    display_changed = pyqtSignal(int, arguments=["object_id"])
    name_changed = pyqtSignal(int, arguments=["object_id"])
    #: id and the keys of the only control points that moved or were re-weighted (the drag
    #: fast path); the document works them out by comparing the old value with the new one
    points_moved = pyqtSignal(int, list, arguments=["object_id", "keys"])
    selection_changed = pyqtSignal(arguments=[])
    #: a proposed value of an object shown over it while the user decides (None: no preview);
    #: never part of the design, never undoable
    preview_changed = pyqtSignal(arguments=[])
    reset = pyqtSignal(arguments=[])

    def __init__(self, design: Design | None = None) -> None:
        super().__init__()
        self._objects: dict[int, DesignObject] = {}
        self._order: list[int] = []
        self._next_id = 1
        self.camera: Camera | None = None
        self.description = ""                   # the design's one-line description (kept, not edited)
        self.selected_id: int | None = None        # the current object (panels, points, operations)
        self.selected_ids: tuple[int, ...] = ()     # every selected object, the current one last
        self.selected_point: Any = None            # the point clicked last (the "current" one)
        self.selected_points: tuple[Any, ...] = ()  # every selected point of the selected object
        self.preview: DesignObject | None = None
        #: the largest deviation (model units) a knot removal or degree reduction may cause, from
        #: the Curve menu or a knot ruler alike (Curve › Set Tolerance…); an editor setting, not saved
        self.tolerance = 1e-3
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
        return Design(tuple(self._objects[i] for i in self._order), self.camera, self.description)

    def edited_signals(self) -> tuple[Any, ...]:
        """Every signal that says an object's value changed (any aspect, moves included), for
        listeners that show a little of everything (the status line, a refusal to clear)."""
        return (self.geometry_changed, self.display_changed, self.name_changed, self.points_moved)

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
        self.description = design.description
        self.selected_id = self._order[0] if self._order else None
        self.selected_ids = (self.selected_id,) if self.selected_id is not None else ()
        self.selected_point, self.selected_points = None, ()
        self.reset.emit()
        self.selection_changed.emit()

    def set_object(self, object_id: int, obj: DesignObject) -> bool:
        """Replace an object's value; returns whether anything changed."""
        old = self._objects[object_id]
        if old == obj:
            return False
        self._objects[object_id] = obj
        self._clamp_selection(object_id)
        if old.name != obj.name:
            self.name_changed.emit(object_id)
        if old.display != obj.display:
            self.display_changed.emit(object_id)
        if old.geometry != obj.geometry or _trim_of(old) != _trim_of(obj):
            # a 2-D curve made 3-D (moved out of its plane) changes its samples' shape: rebuild it
            same_dimension = _dimension(old) == _dimension(obj)
            moved = moved_keys(old, obj) if same_dimension else None
            if moved is not None:
                self.points_moved.emit(object_id, moved)
            else:
                self.geometry_changed.emit(object_id)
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
        if object_id in self.selected_ids:
            self.selected_ids = tuple(i for i in self.selected_ids if i != object_id)
            if self.selected_id != object_id:
                self.selection_changed.emit()
        if self.selected_id == object_id:
            self.selected_id = self._order[min(index, len(self._order) - 1)] if self._order else None
            if self.selected_id is not None and not self.selected_ids:
                self.selected_ids = (self.selected_id,)
            self.selected_point, self.selected_points = None, ()
            self.selection_changed.emit()
        self.object_removed.emit(object_id)
        return index, obj

    # ------------------------------------------------------------------ preview
    @contextmanager
    def previewing(self, obj: DesignObject) -> Iterator[None]:
        """Show ``obj`` as a preview (e.g. the curve after a knot removal) during the ``with``
        block, typically while a question is open; the design itself does not change."""
        self.preview = obj
        self.preview_changed.emit()
        try:
            yield
        finally:
            self.preview = None
            self.preview_changed.emit()

    # ------------------------------------------------------------------ selection
    def select(self, object_id: int | None, point: Any = None) -> None:
        """Select an object and one of its points (or none)."""
        self.select_points(object_id, () if point is None else (point,), point)

    def select_points(self, object_id: int | None, points: Any, current: Any = None) -> None:
        """Select several points of one object; ``current`` (default: the last) is the one the
        status bar and the weight field describe."""
        keys = tuple(dict.fromkeys(_key(p) for p in points))
        current = _key(current) if current is not None else (keys[-1] if keys else None)
        if current is not None and current not in keys:
            keys += (current,)
        ids = self.selected_ids if object_id in self.selected_ids else ((object_id,) if object_id is not None else ())
        ids = tuple(i for i in ids if i != object_id) + ((object_id,) if object_id is not None else ())
        if (object_id, current, keys, ids) == (self.selected_id, self.selected_point, self.selected_points,
                                               self.selected_ids):
            return
        self.selected_id, self.selected_point, self.selected_points = object_id, current, keys
        self.selected_ids = ids
        self.selection_changed.emit()

    def select_objects(self, object_ids: Any, current: int | None = None) -> None:
        """Select several objects (no points); ``current`` (default: the last) is the one the
        panels show. An empty selection selects nothing."""
        ids = tuple(dict.fromkeys(int(i) for i in object_ids if i in self._objects))
        if current is not None and current in self._objects and current not in ids:
            ids += (current,)
        if current is not None and current in ids:
            ids = tuple(i for i in ids if i != current) + (current,)
        now = ids[-1] if ids else None
        if (ids, now) == (self.selected_ids, self.selected_id) and not self.selected_points:
            return
        self.selected_ids, self.selected_id = ids, now
        self.selected_point, self.selected_points = None, ()
        self.selection_changed.emit()

    def selected_objects(self) -> list[DesignObject]:
        """The selected objects, in selection order (the current one last)."""
        return [self._objects[i] for i in self.selected_ids if i in self._objects]

    def toggle_point(self, object_id: int, point: Any) -> None:
        """Shift+click: add the point to the selection, or take it out."""
        if object_id != self.selected_id:
            self.select(object_id, point)
            return
        key = _key(point)
        if key in self.selected_points:
            rest = tuple(k for k in self.selected_points if k != key)
            self.select_points(object_id, rest, rest[-1] if rest else None)
        else:
            self.select_points(object_id, self.selected_points + (key,), key)

    def _clamp_selection(self, object_id: int) -> None:
        """Drop selected points the object no longer has (after a point or row was deleted)."""
        if self.selected_id != object_id or not self.selected_points:
            return
        obj = self._objects[object_id]
        kept = []
        for key in self.selected_points:
            try:
                obj.flat_of(key)
            except SplineError:
                continue
            kept.append(key)
        if len(kept) != len(self.selected_points):
            self.select_points(object_id, kept, self.selected_point if self.selected_point in kept else None)


def _key(point: Any) -> Any:
    """Point keys as plain hashable values: an int, or an (i, j) tuple."""
    if isinstance(point, (tuple, list)) or hasattr(point, "__len__"):
        return tuple(int(k) for k in point)
    return int(point)


def _trim_of(obj: DesignObject) -> tuple[Any, ...]:
    """A trimmed surface's loops (a trim edit changes the drawing, not the surface)."""
    return (type(obj), getattr(obj, "outer", None), getattr(obj, "inner", ()))


def _dimension(obj: DesignObject) -> int:
    """2 for a planar (2-D) curve, else 3."""
    points = getattr(obj.geometry, "control_points", None)
    return 3 if points is None else int(points.shape[-1])
