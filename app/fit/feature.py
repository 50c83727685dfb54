"""Curve › Curve Through Points (a view mode with its dock) and Curve › Fit Points from File…,
declared as two actions of the editor context (issue 11)."""
from __future__ import annotations

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QAction

from app.actions import ALWAYS, ActionSpec
from app.editor import DockSpec, EditorContext, Feature, make_dock

from .fit_file import FileFit
from .fit_panel import FitPanel
from .fit_tool import FitTool

DOCK_TITLE = "Curve through points"


def build(ctx: EditorContext) -> tuple[Feature, FitTool]:
    action = QAction("Curve Through &Points", ctx.parent)
    action.setCheckable(True)
    panel = FitPanel()
    tool = FitTool(ctx.plotter, ctx.viewport, ctx.doc, ctx.undo, ctx.notify, panel, action)
    def show_settings() -> None:
        if tool.dock is not None:
            tool.dock.show()
            tool.dock.raise_()

    tool.file_fit = FileFit(ctx.doc, ctx.undo, ctx.notify, panel.settings, ctx.parent, describe=panel.describe,
                            show_settings=show_settings, fit_view=ctx.fit_view)

    tool.dock = make_dock(ctx.parent, DOCK_TITLE, panel)
    specs = [
        ActionSpec("curve.through_points", "Curve", action.text(), qaction=action, enabled_when=ALWAYS,
                   tip="Click in the view to place data points; the curve through them follows (Escape ends)",
                   section="fit"),
        ActionSpec("curve.fit_file", "Curve", "Fit Points from &File…", qaction=tool.file_fit.action,
                   tip="A curve through (or, approximating, near) the x y [z] rows of a text file", section="fit"),
    ]
    dock = DockSpec(tool.dock, Qt.DockWidgetArea.RightDockWidgetArea, hidden=True)
    return Feature(actions=specs, docks=[dock], reset=tool.cancel, close=tool.close), tool
