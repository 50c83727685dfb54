"""The editor context: what every feature of the editor is built from.

A feature (files, edits, operations, exchange, fit, overlays, gallery, view, help) is a function
``build(ctx) -> Feature``. It reads the document, pushes commands on the one undo stack, talks
to the user through ``ctx.messages`` and parents its dialogs to ``ctx.parent``; it returns what it
contributes — its actions (:class:`app.actions.ActionSpec`, declared as data), its docks, its
tools of the 3-D view (:class:`app.interaction.tool.ToolSpec`, built on ``ctx.tools``) and snap
filters, and what to do for a new document (``reset``) and on closing (``close``). The window
builds the context, asks each feature for its contribution and places it; no feature imports
the window, and none reaches the view's dispatcher.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Callable

import numpy as np
from PyQt6.QtCore import QSettings, Qt
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QDockWidget, QMainWindow, QWidget

from .messages import Messages
from .model.document import Document

if TYPE_CHECKING:                       # the scene and the interaction layer import pyvista
    from .actions import ActionSpec, SubmenuSpec
    from .interaction.tool import SnapFilter, ToolContext, ToolSpec
    from .scene.document_scene import DocumentScene
    from .scene.viewport import Viewport


@dataclass
class EditorContext:
    """The document, its undo stack, the 3-D view and its scene, what the view's tools are built
    on (``tools``), the messages, the settings and the widget every dialog and dock belongs to."""

    doc: Document
    undo: QUndoStack
    viewport: "Viewport"
    scene: "DocumentScene"
    tools: "ToolContext"
    messages: Messages
    settings: QSettings
    parent: QMainWindow

    @property
    def plotter(self) -> Any:
        return self.viewport.plotter

    def notify(self, text: str) -> None:
        self.messages.notify(text)

    def visible_points(self) -> np.ndarray | None:
        return self.scene.visible_points()

    def fit_view(self) -> None:
        self.viewport.fit(self.visible_points())


def make_dock(parent: QMainWindow, title: str, widget: QWidget | None = None) -> QDockWidget:
    """A dock holding ``widget`` (or, for now, nothing), named by its title (the window's saved
    layout finds it so)."""
    dock = QDockWidget(title, parent)
    dock.setObjectName(title)
    if widget is not None:
        dock.setWidget(widget)
    return dock


@dataclass
class DockSpec:
    """A dock a feature contributes (made with :func:`make_dock`), placed by the window in
    ``area``; ``tab_with`` names the dock it joins as a tab (which stays in front); ``hidden``
    docks wait to be asked for."""

    dock: QDockWidget
    area: Qt.DockWidgetArea
    hidden: bool = False
    tab_with: str | None = None

    @property
    def title(self) -> str:
        return self.dock.objectName()


@dataclass
class Feature:
    actions: list["ActionSpec"] = field(default_factory=list)
    docks: list[DockSpec] = field(default_factory=list)
    submenus: list["SubmenuSpec"] = field(default_factory=list)
    #: gestures in the 3-D view (asked in priority order) and what a drag's target passes through
    tools: list["ToolSpec"] = field(default_factory=list)
    snaps: list["SnapFilter"] = field(default_factory=list)
    #: a new document was loaded (New, Open, an example, recovery): forget per-document state
    reset: Callable[[], None] | None = None
    #: the window closes: stop timers, disconnect
    close: Callable[[], None] | None = None
