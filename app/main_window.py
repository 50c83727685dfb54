"""The main window: builds the editor context, asks each feature for what it contributes and
places it — the actions (menus, toolbar, shortcuts, from one table), the docks, the status line.
It holds no behaviour of its own; no feature imports it.

Document and undo stack (the model) → the scene, the panels and the status line, which
subscribe to the document themselves → the interaction layer and the features, which push
commands.
"""
from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from PyQt6.QtCore import QSettings, Qt
from PyQt6.QtGui import QCloseEvent, QIcon, QUndoStack
from PyQt6.QtWidgets import QDockWidget, QMainWindow, QWidget

from core.design.model import Design
from core.design.resources import resource

from . import help as help_feature
from .actions import ActionSpec, ActionTable, Std
from .clipboard import feature as clipboard_feature
from .console import feature as console_feature
from .edit import feature as edit_feature
from .editor import DockSpec, EditorContext, Feature, make_dock
from .exchange import feature as exchange_feature
from .files import feature as files_feature
from .fit import feature as fit_feature
from .gallery import feature as gallery_feature
from .inquiry import feature as inquiry_feature
from .interaction import view_tools
from .interaction.context_menu import CurveContextMenu
from .interaction.tools_by_name import ToolsByName
from .interaction.view_events import ViewEvents
from .memory import feature as memory_feature
from .messages import Messages
from .model.document import Document
from .model.recorded_stack import RecordedUndoStack
from .modelling import feature as modelling_feature
from .operations import feature as operations_feature
from .overlays import feature as overlays_feature
from .panels.deferred import AfterFirstFrame, Later
from .panels.properties import PropertiesPanel
from .panels.status import PointStatus
from .rebuild import feature as rebuild_feature
from .results import feature as results_feature
from .scene.document_scene import DocumentScene
from .scene.native_view import make_view
from .scene.viewport import Viewport
from .selection import feature as selection_feature
from .transform import feature as transform_feature
from .transform import shaping as shaping_feature
from .trim import feature as trim_feature
from .view import feature as view_feature

if TYPE_CHECKING:
    from .panels.basis_plot import BasisPlot

ICON = resource("icons", "knotwork.svg")


class MainWindow(QMainWindow):
    def __init__(self, settings: QSettings | None = None, recovery_folder: Path | None = None) -> None:
        super().__init__()
        self.settings = settings or QSettings("Knotwork", "Knotwork")
        self.doc = Document()
        self.undo: QUndoStack = RecordedUndoStack(self.doc, self)   # says what each step did (the console's echo)
        self.messages = Messages(self)
        self.notify = self.messages.notify
        self.ctx = self._build_context()
        self.features = self._build_features(recovery_folder)
        specs = [spec for feature in self.features for spec in feature.actions]
        specs.append(ActionSpec("file.quit", "File", "&Quit", self.close, Std.Quit, "Quit Knotwork", section="quit"))
        self.table = ActionTable(self, self.doc, specs, [s for f in self.features for s in f.submenus])
        self._place_docks([d for feature in self.features for d in feature.docks])
        for feature in self.features:                   # the view's tools and snap filters
            for tool in feature.tools:
                self.view_tools.add(tool)
            self.ctx.tools.snaps.extend(feature.snaps)
        self.view_events = ViewEvents(self.viewport, self.view_tools, self.notify, CurveContextMenu(
            self.doc, self.scene, self.plotter, self.operations.insert_knot, self.operations.split,
            [self.table.action(f"curve.{key}") for key in ("remove_knot", "elevate", "reduce", "bezier", "reverse")]))
        self.hover_label = PointStatus(self.doc)
        self.scene.hover_changed.connect(self.hover_label.set_hovered)       # the scene's hover is the truth
        status_bar = self.statusBar()
        assert status_bar is not None
        status_bar.addPermanentWidget(self.hover_label, 1)
        self.doc.reset.connect(self._reset_features)
        self.undo.cleanChanged.connect(self._update_title)
        self.files.path_changed.connect(self._update_title)
        self.files.path_changed.connect(self.table.update_enabled)
        self.setWindowIcon(QIcon(str(ICON)))
        self.resize(1280, 860)
        self._update_title()

    # ------------------------------------------------------------------ building
    def _build_context(self) -> EditorContext:
        self.plotter = make_view(self, lighting="three lights")   # VTK's own widget on X11
        self.plotter.iren.clear_key_event_callbacks()           # no VTK/pyvista single-key actions
        # FXAA (as enable_anti_aliasing("fxaa"), without its throwaway window) from the second frame:
        # the first one, which shows the design, comes some 20 ms sooner (its shader is compiled then)
        self.plotter.renderer.SetUseFXAA(False)
        self.setCentralWidget(self.plotter)
        self.viewport = Viewport(self.plotter)
        self.after_first_frame = AfterFirstFrame(self.plotter.ren_win, self)
        self.scene = DocumentScene(self.doc, self.viewport)
        self.hover_actor, self.hover_mesh = self.viewport.hover_actor, self.viewport.hover_mesh
        self.view_tools = view_tools.install(self.viewport, self.doc, self.undo, self.scene.pick_actors,
                                             self.notify, self._hover)
        self.dragger = ToolsByName(self.view_tools)       # the tools by name, for tests and the profiler
        self.after_first_frame.call(self._antialias)
        return EditorContext(self.doc, self.undo, self.viewport, self.scene, self.view_tools.context, self.messages,
                             self.settings, self)

    def _antialias(self) -> None:
        self.view_tools.quality.set_fxaa(True)
        self.viewport.request_render()

    def _build_features(self, recovery_folder: Path | None) -> list[Feature]:
        """Each feature from the context, in menu order; a feature that needs another's result
        (the gallery opens files and switches overlays on) is handed that result."""
        ctx = self.ctx
        files, self.files, self.recovery = files_feature.build(ctx, recovery_folder)
        exchange, self.exchange = exchange_feature.build(ctx, files=self.files)
        edit, self.edits, self.objects_panel = edit_feature.build(ctx)
        selection, self.selection = selection_feature.build(ctx)
        clipboard, self.clipboard = clipboard_feature.build(ctx, self.edits.delete_selected_points)
        operations, self.operations = operations_feature.build(ctx)
        transform, self.transform_tool = transform_feature.build(ctx)
        shaping, self.shaping = shaping_feature.build(ctx)
        fit, self.fit_tool = fit_feature.build(ctx)
        modelling, self.modelling, self.curve_checks = modelling_feature.build(ctx)
        trim, self.trim_edits = trim_feature.build(ctx)
        results, self.results = results_feature.build(ctx)
        rebuild, self.rebuild = rebuild_feature.build(ctx)
        inquiry, self.inquiry = inquiry_feature.build(ctx)
        panels = self._build_panels()
        view, self.view_control = view_feature.build(ctx)
        overlays, self.overlay_ui = overlays_feature.build(ctx, self.basis_later, self.after_first_frame)
        gallery, self.examples = gallery_feature.build(ctx, self.files, self.overlay_ui.show)
        memory, self.layout_memory, self.history = memory_feature.build(ctx)
        console, self.console = console_feature.build(ctx)
        helps = help_feature.build(ctx, lambda: self.table.keys_page())
        return [files, exchange, edit, selection, clipboard, operations, transform, shaping, fit, modelling, trim,
                panels, results, rebuild, inquiry, view, overlays, gallery, memory, console, helps]

    def _build_panels(self) -> Feature:
        """The Properties and Basis functions docks (the Objects dock is the edit feature's); the
        basis plot is built after the first frame (``app/panels/deferred.py``)."""
        self.properties = PropertiesPanel(self.doc, self.undo)
        self.curve_properties, self.surface_properties = self.properties.curve, self.properties.surface
        self.properties_dock = make_dock(self, "Properties", self.properties)
        self.properties_dock.setMinimumWidth(400)
        self.basis_dock = make_dock(self, "Basis functions")
        self.basis_later = self.after_first_frame.add(Later(self.basis_dock, self._make_basis_plot))
        return Feature(docks=[DockSpec(self.properties_dock, Qt.DockWidgetArea.RightDockWidgetArea),
                              DockSpec(self.basis_dock, Qt.DockWidgetArea.BottomDockWidgetArea)])

    def _make_basis_plot(self) -> "BasisPlot":
        from .panels.basis_plot import BasisPlot

        plot = BasisPlot(self.doc)
        plot.refresh()
        return plot

    @property
    def basis_plot(self) -> "BasisPlot":
        """The Basis functions plot (built now if the first frame has not come yet)."""
        return self.basis_later.get()

    def _place_docks(self, specs: list[DockSpec]) -> None:
        self.docks: list[QDockWidget] = []
        placed: dict[str, QDockWidget] = {}
        panels = self.table.menus["View"].addMenu("&Panels")
        assert panels is not None
        for spec in specs:
            self.addDockWidget(spec.area, spec.dock)
            placed[spec.title] = spec.dock
            if spec.tab_with in placed:
                self.tabifyDockWidget(placed[spec.tab_with], spec.dock)
                placed[spec.tab_with].raise_()
            if spec.hidden:
                spec.dock.hide()
            if spec.title in ("Objects", "Properties", "Basis functions"):
                self.docks.append(spec.dock)
                toggle = spec.dock.toggleViewAction()
                assert toggle is not None
                toggle.setToolTip(f"Show or hide the {spec.title} panel")
                panels.addAction(toggle)
        # a dock dragged by its title bar goes beside the others, never on top of one as a tab: a
        # drag begun a pixel below the splitter between two docks hid the Properties behind a tab
        # (the tabs the window itself makes, Basis functions and its neighbours, stay)
        self.setDockOptions(QMainWindow.DockOption.AnimatedDocks | QMainWindow.DockOption.AllowNestedDocks)
        self.setCorner(Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)
        self.setCorner(Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        self.resizeDocks([placed["Basis functions"]], [210], Qt.Orientation.Vertical)
        self.resizeDocks([placed["Objects"], placed["Properties"]], [200, 430], Qt.Orientation.Horizontal)

    def _hover(self, object_id: int | None, key: Any) -> None:
        self.scene.hover(object_id, key)

    def _reset_features(self) -> None:
        for feature in self.features:
            if feature.reset is not None:
                feature.reset()

    # ------------------------------------------------------------------ shortcuts for callers (tests, main)
    def set_view(self, name: str) -> None:
        self.view_control.set_view(name)

    def fit_view(self) -> None:
        self.ctx.fit_view()

    def properties_widget(self) -> QWidget:
        return self.properties.current()

    def load_design(self, design: Design, modified: bool = False) -> None:
        self.files.load(design, None, modified)

    def current_design(self) -> Design:
        return self.files.current_design()

    def add_curve(self) -> None:
        self.edits.add_object("Curve")

    def view_size(self) -> tuple[int, int]:
        return self.viewport.view_size()

    def _update_title(self, *_: object) -> None:
        name = self.files.path.name if self.files.path else "untitled"
        self.setWindowTitle(f"{name}[*] — Knotwork")
        self.setWindowModified(not self.undo.isClean())

    def closeEvent(self, event: QCloseEvent | None) -> None:
        if event is None:
            return
        if self.files.confirm_discard():
            for feature in self.features:
                if feature.close is not None:
                    feature.close()
            self.scene.close()
            self.plotter.close()
            event.accept()
        else:
            event.ignore()
