"""A right click (without a drag) on a curve in the view opens the operations at the clicked
point: insert a knot there, split there, and the selected curve's other operations (remove a
knot, elevate / reduce the degree, Bézier segments, reverse). A right drag still zooms."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QPoint
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import QMenu

from app.model.document import Document
from app.scene.document_scene import DocumentScene
from app.scene.projection import world_to_display

NEAR_PIXELS = 14.0


class CurveContextMenu:
    """``insert_knot(axis, t)`` and ``split(axis, t)`` act at the clicked parameter; ``actions``
    are the selected curve's other operations (the Curve menu's own QActions)."""

    def __init__(self, doc: Document, scene: DocumentScene, widget: Any, insert_knot: Callable[..., None],
                 split: Callable[..., None], actions: list[QAction]) -> None:
        self.doc, self.scene, self.widget = doc, scene, widget
        self.insert_knot, self.split, self.actions = insert_knot, split, actions

    def curve_at(self, x: float, y: float) -> tuple[int, float] | None:
        """(object id, parameter) of the visible curve sample nearest to display pixel (x, y)."""
        best: tuple[float, int, float] | None = None
        renderer = self.widget.renderer
        for object_id, view in self.scene.views.items():
            obj = view.obj
            if len(obj.directions) != 1 or not (obj.display.visible and obj.display.show_curve):
                continue
            xy = world_to_display(renderer, view.sample_points)
            distance = np.hypot(xy[:, 0] - x, xy[:, 1] - y)
            k = int(np.argmin(distance))
            if distance[k] <= NEAR_PIXELS and (best is None or distance[k] < best[0]):
                best = (float(distance[k]), object_id, float(view.sample_params[k]))
        return None if best is None else (best[1], best[2])

    def build(self, object_id: int, t: float) -> QMenu:
        menu = QMenu(self.widget)
        low, high = next(iter(self.doc.object(object_id).directions)).domain        # a curve's one direction
        inside = low < t < high
        for text, slot in ((f"Insert Knot at t = {t:.6g}", lambda: self.insert_knot(0, t, 1)),
                           (f"Split at t = {t:.6g}", lambda: self.split(0, t))):
            action = menu.addAction(text)
            assert action is not None
            action.setEnabled(inside)
            action.triggered.connect(lambda _checked=False, s=slot: s())
        menu.addSeparator()
        menu.addActions(self.actions)           # remove knot, degree, Bézier, reverse
        return menu

    def open_at(self, x: float, y: float, global_pos: QPoint) -> bool:
        """Show the menu for the curve under display pixel (x, y); False when there is none."""
        hit = self.curve_at(x, y)
        if hit is None:
            return False
        object_id, t = hit
        if self.doc.selected_id != object_id:
            self.doc.select(object_id, None)
        self.menu = self.build(object_id, t)
        self.menu.popup(global_pos)
        return True
