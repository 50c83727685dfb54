"""Curve › Curve Through Points (a view mode with its dock) and Curve › Fit Points from File…,
declared as two actions of the editor context."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QAction

from app.actions import ALWAYS, ActionSpec
from app.editor import DockSpec, EditorContext, Feature, make_dock
from app.scene.sketch import Sketch
from core.geometry.points import pad3

from .fit_file import FileFit
from .fit_panel import FitPanel
from .fit_tool import FitTool

DOCK_TITLE = "Curve through points"
DATA_COLOUR = "#ff7f0e"             # the data points, as the Curve Through Points tool marks its clicks


class FittedData:
    """The data points of the last file fit, marked in the view while its curve is the
    current object (another selection, New or Open take them away)."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.sketch = Sketch(ctx.plotter)
        self.points: np.ndarray | None = None
        self.object_id: int | None = None
        ctx.doc.selection_changed.connect(self._selection_changed)

    def show(self, points: np.ndarray | None) -> None:
        self.points = None if points is None else pad3(np.asarray(points, float))
        self.object_id = self.ctx.doc.selected_id if points is not None else None
        self.sketch.points("data", self.points, color=DATA_COLOUR, point_size=13, render_points_as_spheres=True)
        self.ctx.viewport.request_render()

    def _selection_changed(self) -> None:
        if self.points is not None and self.ctx.doc.selected_id != self.object_id:
            self.show(None)


def build(ctx: EditorContext) -> tuple[Feature, FitTool]:
    action = QAction("Curve Through &Points", ctx.parent)
    action.setCheckable(True)
    panel = FitPanel()
    tool = FitTool(ctx.plotter, ctx.viewport, ctx.doc, ctx.undo, ctx.notify, panel, action)
    def show_settings() -> None:
        if tool.dock is not None:
            tool.dock.show()
            tool.dock.raise_()

    data = FittedData(ctx)
    tool.file_fit = FileFit(ctx.doc, ctx.undo, ctx.notify, panel.settings, ctx.parent, describe=panel.describe,
                            show_settings=show_settings, fit_view=ctx.fit_view, show_data=data.show)

    tool.dock = make_dock(ctx.parent, DOCK_TITLE, panel)
    specs = [
        ActionSpec("curve.through_points", "Curve", action.text(), qaction=action, enabled_when=ALWAYS,
                   tip="Click in the view to place data points; the curve through them follows (Escape ends)",
                   section="fit"),
        ActionSpec("curve.fit_file", "Curve", "Fit Points from &File…", qaction=tool.file_fit.action,
                   tip="A curve through (or, approximating, near) the x y [z] rows of a text file", section="fit"),
    ]
    dock = DockSpec(tool.dock, Qt.DockWidgetArea.RightDockWidgetArea, hidden=True)
    def reset() -> None:
        tool.cancel()
        data.show(None)

    return Feature(actions=specs, docks=[dock], reset=reset, close=tool.close), tool
