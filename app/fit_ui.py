"""Wiring of the "Curve through points" tool and "Fit points from file…" into the main window
(issue 11): ``install_fit_tool(window)`` adds both actions to the Curve menu (found by its
title) and the tool's dock (hidden until the mode is on), after the menus are built."""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import Qt
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import QDockWidget

from .fit_file import FileFit
from .interaction.fit_tool import FitTool
from .overlay_ui import menu_named
from .panels.fit_panel import FitPanel


def install_fit_tool(window: Any) -> FitTool:
    """The tool, its panel and dock, and the file fit, for a :class:`MainWindow`."""
    action = QAction("Curve through &points", window)
    action.setCheckable(True)
    action.setStatusTip("Click to place data points; the curve through them follows (Escape ends)")
    panel = FitPanel()
    tool = FitTool(window.plotter, window.viewport, window.doc, window.undo, window.notify, panel, action)
    dock = QDockWidget("Curve through points", window)
    dock.setObjectName("Curve through points")
    dock.setWidget(panel)
    window.addDockWidget(Qt.DockWidgetArea.RightDockWidgetArea, dock)
    dock.hide()
    tool.dock = dock
    tool.file_fit = FileFit(window.doc, window.undo, window.notify, panel.settings, window)
    curve_menu = menu_named(window, "Curve")
    if curve_menu is not None:
        curve_menu.addSeparator()
        curve_menu.addActions([action, tool.file_fit.action])
    return tool
