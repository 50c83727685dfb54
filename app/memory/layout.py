"""The window's layout kept in the settings between runs.

On the window's first show the layout it was built with is kept as the default (View › Reset
Layout goes back to it), then the saved one is restored: the geometry (``saveGeometry``), the
docks and toolbar (``saveState``), and the checked state of the View menu's toggles (overlays,
grid, 2-D mode; the dock toggles are the dock layout's). On closing, all of it is saved.
"""
from __future__ import annotations

import json

from PyQt6.QtCore import QByteArray, QEvent, QObject, QSettings
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import QDockWidget, QMainWindow

GEOMETRY, STATE, TOGGLES = "window/geometry", "window/state", "window/toggles"
#: bump when the docks change so much that an old saved state would misplace them
STATE_VERSION = 1


class LayoutMemory(QObject):
    def __init__(self, window: QMainWindow, settings: QSettings) -> None:
        super().__init__(window)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.window, self.settings = window, settings
        self.default_geometry: QByteArray | None = None
        self.default_state: QByteArray | None = None
        window.installEventFilter(self)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type the filter as Self

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if watched is self.window and event is not None and event.type() == QEvent.Type.Show \
                and self.default_state is None:
            self.default_geometry = self.window.saveGeometry()
            self.default_state = self.window.saveState(STATE_VERSION)
            self.restore()
        return False

    def toggles(self) -> dict[str, QAction]:
        """The View menu's checkable actions that are not a dock's own toggle."""
        docks = {d.toggleViewAction() for d in self.window.findChildren(QDockWidget)}
        return {a.objectName(): a for a in self.window.actions()
                if a.objectName().startswith("view.") and a.isCheckable() and a not in docks}

    def save(self) -> None:
        self.settings.setValue(GEOMETRY, self.window.saveGeometry())
        self.settings.setValue(STATE, self.window.saveState(STATE_VERSION))
        self.settings.setValue(TOGGLES, json.dumps({k: a.isChecked() for k, a in self.toggles().items()}))
        self.settings.sync()

    def restore(self) -> None:
        geometry, state = self.settings.value(GEOMETRY), self.settings.value(STATE)
        if isinstance(geometry, QByteArray):
            self.window.restoreGeometry(geometry)
        if isinstance(state, QByteArray):
            self.window.restoreState(state, STATE_VERSION)
        try:
            toggles = json.loads(str(self.settings.value(TOGGLES, "{}")))
        except ValueError:
            toggles = {}
        actions = self.toggles()
        for key, checked in (toggles.items() if isinstance(toggles, dict) else ()):
            action = actions.get(key)
            if action is not None and action.isEnabled() and action.isChecked() != bool(checked):
                action.trigger()

    def reset(self) -> None:
        """View › Reset Layout: the docks, toolbar and size the window was built with."""
        if self.default_geometry is not None and self.default_state is not None:
            self.window.restoreGeometry(self.default_geometry)
            self.window.restoreState(self.default_state, STATE_VERSION)
