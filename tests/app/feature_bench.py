"""A bench for one feature of the editor: an :class:`app.editor.EditorContext` on a bare window (a
document, the undo stack, the 3-D view with its scene and tools, messages, settings) and the
feature's own actions as QActions in their menus, without the other features, docks and panels
the whole window builds. Use it where the whole window is not the point of a test."""
from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

from PyQt6.QtCore import QSettings
from PyQt6.QtGui import QAction, QUndoStack
from PyQt6.QtWidgets import QMainWindow

from app.actions import ActionTable
from app.editor import EditorContext, Feature
from app.interaction import view_tools
from app.messages import Messages
from app.model.document import Document
from app.scene.document_scene import DocumentScene
from app.scene.native_view import make_view
from app.scene.viewport import Viewport


class FeatureBench(QMainWindow):
    """``build(ctx)`` gives the feature under test (a :class:`Feature`, or a tuple whose first item
    is one, as most features' ``build`` return); :attr:`made` holds the whole return value."""

    def __init__(self, settings_file: Path, build: Callable[[EditorContext], Any]) -> None:
        super().__init__()
        self.doc = Document()
        self.undo = QUndoStack(self)
        self.messages = Messages(self)
        self.plotter = make_view(self, lighting="three lights")
        self.setCentralWidget(self.plotter)
        self.viewport = Viewport(self.plotter)
        self.scene = DocumentScene(self.doc, self.viewport)
        self.view_tools = view_tools.install(self.viewport, self.doc, self.undo, self.scene.pick_actors,
                                             self.messages.notify, lambda *_: None)
        settings = QSettings(str(settings_file), QSettings.Format.IniFormat)
        self.ctx = EditorContext(self.doc, self.undo, self.viewport, self.scene, self.view_tools.context,
                                 self.messages, settings, self)
        self.made = build(self.ctx)
        self.feature: Feature = self.made[0] if isinstance(self.made, tuple) else self.made
        self.table = ActionTable(self, self.doc, self.feature.actions, self.feature.submenus)
        for tool in self.feature.tools:
            self.view_tools.add(tool)
        self.resize(800, 600)

    def action(self, action_id: str) -> QAction:
        return self.table.action(action_id)

    def close_bench(self) -> None:
        if self.feature.close is not None:
            self.feature.close()
        self.plotter.close()
