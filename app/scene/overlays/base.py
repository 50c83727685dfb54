"""What every overlay of the selected curve shares: it follows the document's signals, draws
only while switched on and while the selected object is a visible curve, builds its actors
once and updates their meshes in place, and asks the viewport for one coalesced render."""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QObject, pyqtSignal

from app.scene.quality import Detail, follow_detail, forget_detail
from core.design.model import CurveObject


class CurveOverlay(QObject):
    """Base of the overlays: subclasses implement ``_build()`` (create ``self.actors``) and
    ``_update(obj)`` (give the meshes the object's current values)."""

    #: after each refresh: whether the overlay is drawn now
    drawn = pyqtSignal(bool, arguments=["drawn"])
    #: switched on or off (set_enabled with a new state)
    enabled_changed = pyqtSignal(bool, arguments=["enabled"])

    def __init__(self, doc: Any, viewport: Any) -> None:
        super().__init__(viewport)
        self.doc, self.viewport, self.plotter = doc, viewport, viewport.plotter
        self.enabled = False
        self.target: int | None = None            # the id of the curve drawn, None when none
        self.actors: dict[str, Any] = {}
        self._connections = [
            (doc.object_removed, self._sync), (doc.geometry_changed, self._object_changed),
            (doc.display_changed, self._object_changed), (doc.points_moved, self._object_changed),
            (doc.selection_changed, self._sync), (doc.reset, self._sync),
        ]
        for signal, slot in self._connections:
            signal.connect(slot)

    def set_enabled(self, on: bool) -> None:
        changed = bool(on) != self.enabled
        self.enabled = bool(on)
        self._sync()
        if changed:
            self.enabled_changed.emit(self.enabled)

    def close(self) -> None:
        for signal, slot in self._connections:
            signal.disconnect(slot)
        self._connections = []
        self._remove_actors()

    def curve_object(self) -> CurveObject | None:
        """The object drawn: the selected object when it is a visible curve."""
        object_id = self.doc.selected_id
        if object_id is None or object_id not in self.doc:
            return None
        obj = self.doc.object(object_id)
        return obj if isinstance(obj, CurveObject) and obj.display.visible else None

    def shown_object(self) -> Any:
        """The object the overlay draws now (a subclass may accept more kinds than curves)."""
        return self.curve_object()

    def refresh(self) -> None:
        self._sync()

    def _object_changed(self, object_id: int, _keys: Any = None) -> None:
        """Another object's edits and drags do not concern the overlay of the selected one."""
        if object_id == self.doc.selected_id:
            self._sync()

    def _sync(self, *_: object) -> None:
        obj = self.shown_object() if self.enabled else None
        if obj is None:
            had = bool(self.actors)
            self._remove_actors()
            self.target = None
            if had:
                self.viewport.request_render()
            self.drawn.emit(False)
            return
        if not self.actors:
            self._build()
        self.target = self.doc.selected_id
        self._update(obj)
        self.viewport.request_render()
        self.drawn.emit(True)

    #: a drag or camera gesture is on (overlays that call :meth:`_follow_detail`)
    _moving = False

    def _follow_detail(self) -> None:
        """From ``_build``: follow the level of detail of the view's frames (:mod:`app.scene.quality`);
        ``_moving`` then says whether a gesture is on, and :meth:`_detail_changed` is called when
        one starts or ends while the overlay is drawn."""
        self._moving = follow_detail(self.plotter, self._on_detail).moving

    def _on_detail(self, detail: Detail) -> None:
        was_moving, self._moving = self._moving, detail.moving
        if was_moving != detail.moving and self.actors:
            self._detail_changed()

    def _detail_changed(self) -> None:
        """A gesture started or ended (``_moving``): the frame about to be drawn shows what the
        overlay changes here, so it asks for no render of its own."""

    def _remove_actors(self) -> None:
        forget_detail(self.plotter, self._on_detail)
        for actor in self.actors.values():
            self.plotter.remove_actor(actor, render=False)
        self.actors = {}

    def _add(self, name: str, mesh: Any, **style: Any) -> None:
        self.actors[name] = self.plotter.add_mesh(mesh, pickable=False, reset_camera=False, **style)

    # ------------------------------------------------------------------ for subclasses
    def _build(self) -> None:
        raise NotImplementedError

    def _update(self, obj: CurveObject) -> None:
        raise NotImplementedError
