"""The main window: builds the rooms and connects them; it holds no behaviour of its own.

Document and undo stack (the model) → the scene, the panels and the status line, which
subscribe to the document themselves → the interaction layer and the panels, which push
commands. The window places the widgets, builds the menus and keeps the title.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

from PyQt6.QtCore import QSettings, Qt
from PyQt6.QtGui import QCloseEvent, QIcon, QUndoStack
from PyQt6.QtWidgets import QDockWidget, QMainWindow, QWidget
from pyvistaqt import QtInteractor

from core.design.model import Design
from core.design.resources import resource

from .actions import MenuTargets, build_menus
from .document import Document
from .exchange_actions import ExchangeActions
from .files import FileController
from .help import show_about, show_help
from .interaction.context_menu import CurveContextMenu
from .interaction.drag import PointDragger
from .interaction.view_events import ViewEvents
from .messages import Messages
from .object_edits import ObjectEdits
from .operations import CurveOperations
from .fit_ui import install_fit_tool
from .overlay_ui import install_overlay_ui
from .surface_operations import SurfaceOperations
from .panels.basis_plot import BasisPlot
from .panels.objects import ObjectsPanel
from .panels.properties import PropertiesPanel
from .panels.status import PointStatus
from .recovery import Recovery
from .scene.document_scene import DocumentScene
from .scene.viewport import Viewport

ICON = resource("icons", "knotwork.svg")


class MainWindow(QMainWindow):
    def __init__(self, settings: QSettings | None = None, recovery_folder: Path | None = None) -> None:
        super().__init__()
        self.settings = settings or QSettings("Knotwork", "Knotwork")
        self.doc = Document()
        self.undo = QUndoStack(self)
        self.messages = Messages(self)
        self.notify = self.messages.notify
        self._build_view()
        self.files = FileController(self.doc, self.undo, self, self.settings, self.viewport, self.messages)
        self.edits = ObjectEdits(self.doc, self.undo, self.messages, self, self.scene.visible_points, self.fit_view)
        self.exchange = ExchangeActions(self.doc, self.undo, self.files, self.messages, self)
        self.operations = CurveOperations(self.doc, self.undo, self.messages.notify, lambda: self)
        self.surface_operations = SurfaceOperations(self.doc, self.undo, self.messages.notify, lambda: self)
        self.view_events = ViewEvents(self.viewport, self.dragger, self.messages.notify,
                                      CurveContextMenu(self.doc, self.scene, self.operations, self.plotter))
        self._build_docks()
        self.menus = build_menus(self, MenuTargets(
            self.files, self.undo, self.edits, self.exchange, self.operations, self.surface_operations,
            self.objects_panel, self, self.docks,
            about=lambda: show_about(self), show_help=lambda: show_help(self)))
        self.two_d_action, self.recent_menu = self.menus.two_d, self.menus.recent
        self.overlay_ui = install_overlay_ui(self)          # construction at t, comb, strong hull, gallery
        self.menus.by_menu["&View"] += list(self.overlay_ui.actions.values())
        self.menus.by_menu["&Help"].insert(0, self.overlay_ui.gallery_action)
        self.fit_tool = install_fit_tool(self)              # Curve › Curve through points, fit from a file
        assert self.fit_tool.file_fit is not None           # install_fit_tool makes it
        self.menus.by_menu["&Curve"] += [self.fit_tool.action, self.fit_tool.file_fit.action]
        self.recovery = Recovery(self.undo, self.files.current_design, lambda: self.files.path, self.notify,
                                 recovery_folder, parent=self)
        self.hover_label = PointStatus(self.doc)
        status_bar = self.statusBar()
        assert status_bar is not None
        status_bar.addPermanentWidget(self.hover_label, 1)
        self.undo.cleanChanged.connect(self._update_title)
        self.files.path_changed.connect(self._update_title)
        self.setWindowIcon(QIcon(str(ICON)))
        self.resize(1280, 860)
        self._update_title()

    # ------------------------------------------------------------------ building
    def _build_view(self) -> None:
        self.plotter = QtInteractor(self, auto_update=False, lighting="three lights", multi_samples=0)
        self.plotter.iren.clear_key_event_callbacks()           # no VTK/pyvista single-key actions
        self.plotter.renderer.SetUseFXAA(True)      # as enable_anti_aliasing("fxaa"), without its throwaway window
        self.setCentralWidget(self.plotter)
        self.viewport = Viewport(self.plotter)
        self.scene = DocumentScene(self.doc, self.viewport)
        self.hover_actor, self.hover_mesh = self.viewport.hover_actor, self.viewport.hover_mesh
        self.dragger = PointDragger(self.plotter, self.doc, self.undo, self.scene.pick_actors, self.messages.notify,
                                    self._hover, self.viewport.request_render)

    def _build_docks(self) -> None:
        self.objects_panel = ObjectsPanel(self.doc, self.undo, self.messages.notify)
        self.objects_panel.add_requested.connect(self.edits.add_object_dialog)
        self.properties = PropertiesPanel(self.doc, self.undo)
        self.curve_properties, self.surface_properties = self.properties.curve, self.properties.surface
        self.basis_plot = BasisPlot(self.doc)
        self.docks: list[QDockWidget] = []
        for title, widget, area in (("Objects", self.objects_panel, Qt.DockWidgetArea.LeftDockWidgetArea),
                                    ("Properties", self.properties, Qt.DockWidgetArea.RightDockWidgetArea),
                                    ("Basis functions", self.basis_plot, Qt.DockWidgetArea.BottomDockWidgetArea)):
            self.docks.append(self._dock(title, widget, area))
        self.docks[1].setMinimumWidth(400)
        self.setCorner(Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)
        self.setCorner(Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        self.resizeDocks([self.docks[2]], [210], Qt.Orientation.Vertical)
        self.resizeDocks([self.docks[0], self.docks[1]], [200, 430], Qt.Orientation.Horizontal)

    def _dock(self, title: str, widget: QWidget, area: Qt.DockWidgetArea) -> QDockWidget:
        dock = QDockWidget(title, self)
        dock.setObjectName(title)
        dock.setWidget(widget)
        self.addDockWidget(area, dock)
        return dock

    def _hover(self, object_id: int | None, key: Any) -> None:
        self.scene.hover(object_id, key)
        self.hover_label.set_hovered(object_id, key)

    # ------------------------------------------------------------------ view (menu targets)
    def set_view(self, name: str) -> None:
        self.viewport.set_view(name, self.scene.visible_points())

    def fit_view(self) -> None:
        self.viewport.fit(self.scene.visible_points())

    def set_two_d(self, on: bool) -> None:
        self.dragger.two_d = bool(on)
        self.viewport.set_two_d(on, self.scene.visible_points())

    def set_grid(self, on: bool) -> None:
        self.viewport.set_grid(on)

    # ------------------------------------------------------------------ shortcuts for callers
    def properties_widget(self) -> QWidget:
        return self.properties.current()

    def load_design(self, design: Design, modified: bool = False) -> None:
        self.files.load(design, None, modified)

    def current_design(self) -> Design:
        return self.files.current_design()

    def delete_selected_point(self) -> None:
        self.edits.delete_selected_points()

    def add_object(self, kind: str) -> None:
        self.edits.add_object(kind)

    def add_curve(self) -> None:
        self.edits.add_object("Curve")

    def view_size(self) -> tuple[int, int]:
        return self.viewport.view_size()

    def _update_title(self, *_: object) -> None:
        name = self.files.path.name if self.files.path else "untitled"
        self.setWindowTitle(f"{name}[*] — Knotwork")
        self.setWindowModified(not self.undo.isClean())

    def closeEvent(self, event: QCloseEvent | None) -> None:  # noqa: N802
        if event is None:
            return
        if self.files.confirm_discard():
            self.recovery.close()
            self.overlay_ui.close()
            self.fit_tool.close()
            self.scene.close()
            self.plotter.close()
            event.accept()
        else:
            event.ignore()
