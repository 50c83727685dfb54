"""The main window: wires the Document, the undo stack, the 3-D view, the panels and menus."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from PyQt6.QtCore import QEvent, QObject, QSettings, Qt, QTimer
from PyQt6.QtGui import QCloseEvent, QIcon, QKeyEvent, QUndoStack, QWheelEvent
from PyQt6.QtWidgets import (
    QAbstractSpinBox,
    QApplication,
    QDockWidget,
    QLabel,
    QLineEdit,
    QMainWindow,
    QMessageBox,
    QScrollArea,
    QStackedWidget,
)
import pyvista as pv
from pyvistaqt import QtInteractor

from core.curve import BSplineCurve
from core.design import PALETTE
from core.design import CurveObject, Design, DesignObject, SurfaceObject
from core.editing import remove_point
from core.errors import SplineError
from core.examples import SEVEN
from core.resources import resource

from .actions import build_menus
from .commands import AddObject, ReplaceObject
from .document import Document
from .files import FileController, camera_of
from .interaction.drag import PointDragger
from .recovery import Recovery
from .object_points import describe_key, point_of, points3d, weight_of
from .panels.basis_plot import BasisPlot
from .panels.curve_properties import CurveProperties
from .panels.add_dialog import AddDialog, build_object, offset
from .panels.objects import ObjectsPanel
from .panels.surface_properties import SurfaceProperties
from .scene import Scene, apply_view, style
from .scene.render import default_view

ICON = resource("icons", "knotwork.svg")
AXIS_KEYS = {Qt.Key.Key_X: 0, Qt.Key.Key_Y: 1, Qt.Key.Key_Z: 2}
HELP = """<b>Mouse</b><br>
Click a control point to select it, drag it to move it in the plane facing you.<br>
Hold X, Y or Z while dragging to move along that axis.<br>
Shift+wheel over a point changes its weight.<br>
Ctrl+click on the control polygon inserts a point, elsewhere appends one.<br>
Drag on empty space rotates the camera (pans in 2-D mode); wheel zooms; middle button pans.<br>
<b>Keys</b><br>Delete removes the selected point, Escape cancels a drag, F fits the view,
Ctrl+Z / Ctrl+Shift+Z undo and redo."""


class MainWindow(QMainWindow):
    def __init__(self, settings: QSettings | None = None, recovery_folder: Path | None = None) -> None:
        super().__init__()
        self.settings = settings or QSettings("Knotwork", "Knotwork")
        self.doc = Document()
        self.undo = QUndoStack(self)
        self.plotter = QtInteractor(self, auto_update=False, lighting="three lights")
        self.plotter.iren.clear_key_event_callbacks()           # no VTK/pyvista single-key actions
        self.plotter.enable_anti_aliasing("fxaa")
        self.setCentralWidget(self.plotter)
        self.scene = Scene(self.plotter)
        self.hover_mesh = pv.PolyData(np.zeros((1, 3)))
        self.hover_actor = self.plotter.add_mesh(
            self.hover_mesh, color=style.HOVER_COLOR, point_size=style.SELECTED_SIZE,
            render_points_as_spheres=True, pickable=False, reset_camera=False)
        self.hover_actor.SetVisibility(False)
        self._render_pending = False
        self.dragger = PointDragger(self.plotter, self.doc, self.undo, self.pick_actors, self.notify, self.on_hover)
        self.files = FileController(self, self.settings)
        self.recovery = Recovery(self, recovery_folder)
        self._build_docks()
        build_menus(self)
        self.hover_label = QLabel()
        self.statusBar().addPermanentWidget(self.hover_label)
        self._connect()
        self.plotter.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.plotter.installEventFilter(self)
        self.setWindowIcon(QIcon(str(ICON)))
        self.resize(1280, 860)
        self._update_title()

    # ------------------------------------------------------------------ layout
    def _build_docks(self) -> None:
        self.objects_panel = ObjectsPanel(self.doc, self.undo)
        self.objects_panel.add_requested.connect(self.add_object_dialog)
        self.curve_properties = CurveProperties(self.doc, self.undo)
        self.surface_properties = SurfaceProperties(self.doc, self.undo)
        self.properties_stack = QStackedWidget()
        self.no_selection = QLabel("Select an object to edit its properties.")
        self.no_selection.setAlignment(Qt.AlignmentFlag.AlignTop)
        self.properties_stack.addWidget(self.no_selection)
        self.properties_stack.addWidget(self.curve_properties)
        self.properties_stack.addWidget(self.surface_properties)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(self.properties_stack)
        self.basis_plot = BasisPlot(self.doc)
        self.docks = []
        for title, widget, area in (("Objects", self.objects_panel, Qt.DockWidgetArea.LeftDockWidgetArea),
                                    ("Properties", scroll, Qt.DockWidgetArea.RightDockWidgetArea),
                                    ("Basis functions", self.basis_plot, Qt.DockWidgetArea.BottomDockWidgetArea)):
            dock = QDockWidget(title, self)
            dock.setObjectName(title)
            dock.setWidget(widget)
            self.addDockWidget(area, dock)
            self.docks.append(dock)
        self.docks[1].setMinimumWidth(380)
        self.setCorner(Qt.Corner.BottomLeftCorner, Qt.DockWidgetArea.LeftDockWidgetArea)
        self.setCorner(Qt.Corner.BottomRightCorner, Qt.DockWidgetArea.RightDockWidgetArea)
        self.resizeDocks([self.docks[2]], [210], Qt.Orientation.Vertical)
        self.resizeDocks([self.docks[0], self.docks[1]], [220, 400], Qt.Orientation.Horizontal)

    def _connect(self) -> None:
        d = self.doc
        d.object_added.connect(self._object_added)
        d.object_removed.connect(self._object_removed)
        d.object_changed.connect(self._object_changed)
        d.points_moved.connect(self._points_moved)
        d.selection_changed.connect(self._selection_changed)
        d.reset.connect(self._reset)
        self.undo.cleanChanged.connect(self._update_title)
        self.files.path_changed.connect(self._update_title)
        self.files.recent_changed.connect(self._rebuild_recent)
        self._rebuild_recent()

    # ------------------------------------------------------------------ document -> view
    def _object_added(self, object_id: int) -> None:
        self.scene.add(object_id, self.doc.object(object_id))
        self.request_render()

    def _object_removed(self, object_id: int) -> None:
        self.scene.remove(object_id)
        self.request_render()

    def _object_changed(self, object_id: int, aspect: str) -> None:
        self.scene.update(object_id, self.doc.object(object_id))
        if object_id == self.doc.selected_id:
            self._refresh_properties()
        self.request_render()

    def _points_moved(self, object_id: int, moved: list[Any]) -> None:
        self.scene.update(object_id, self.doc.object(object_id), moved)
        if object_id == self.doc.selected_id:
            self.properties_widget().refresh_points(moved)
            self._show_point_status(object_id, self.doc.selected_point)
        self.request_render()

    def _selection_changed(self) -> None:
        for object_id, view in self.scene.views.items():
            view.set_selected(self.doc.selected_point if object_id == self.doc.selected_id else None)
        self._refresh_properties()
        self._show_point_status(self.doc.selected_id, self.doc.selected_point)
        self.request_render()

    def _reset(self) -> None:
        self.scene.clear()
        for object_id in self.doc.ids():
            self.scene.add(object_id, self.doc.object(object_id))
        cam = self.doc.camera
        if cam is not None:
            self.plotter.camera_position = [cam.position, cam.focal_point, cam.view_up]
        else:
            self.set_view(default_view(self.doc.design()))
        self.request_render()

    def properties_widget(self) -> Any:
        return self.properties_stack.currentWidget()

    def _refresh_properties(self) -> None:
        obj = self.doc.selected_object()
        widget = (self.curve_properties if isinstance(obj, CurveObject) else
                  self.surface_properties if isinstance(obj, SurfaceObject) else self.no_selection)
        self.properties_stack.setCurrentWidget(widget)
        if widget is not self.no_selection:
            widget.refresh()

    def request_render(self) -> None:
        """Coalesce redraws: many changes in one event-loop turn cost one render."""
        if not self._render_pending:
            self._render_pending = True
            QTimer.singleShot(0, self._render)

    def _render(self) -> None:
        self._render_pending = False
        self.plotter.render()

    # ------------------------------------------------------------------ picking support
    def pick_actors(self) -> dict[Any, int]:
        out = {}
        for object_id, view in self.scene.views.items():
            d = view.obj.display
            if d.visible and d.show_points:
                out[view.pick_actor] = object_id
        return out

    def on_hover(self, object_id: int | None, key: Any) -> None:
        """The point under the mouse: an orange marker and the status bar."""
        shown = object_id is not None and object_id in self.doc
        was = bool(self.hover_actor.GetVisibility())
        if shown:
            self.hover_mesh.points = point_of(self.doc.object(object_id), key)[None]  # type: ignore[arg-type]
            self._show_point_status(object_id, key, hovered=True)
        else:
            self._show_point_status(self.doc.selected_id, self.doc.selected_point)
        self.hover_actor.SetVisibility(shown)
        if shown or was:
            self.request_render()

    def _show_point_status(self, object_id: int | None, key: Any, hovered: bool = False) -> None:
        if object_id is None or key is None or object_id not in self.doc:
            self.hover_label.setText("")
            return
        obj = self.doc.object(object_id)
        xyz = point_of(obj, key)
        text = (f"{'hover' if hovered else 'selected'}: {obj.name} {describe_key(obj, key)}  "
                f"({xyz[0]:.4g}, {xyz[1]:.4g}, {xyz[2]:.4g})  w={weight_of(obj, key):.4g}")
        if isinstance(obj, CurveObject):
            c = obj.curve
            greville = float(np.mean(c.knots[int(key) + 1: int(key) + c.degree + 1]))
            text += f"  t*={greville:.4g} (Greville)"
        self.hover_label.setText(text)

    # ------------------------------------------------------------------ keys
    def eventFilter(self, watched: QObject, event: QEvent) -> bool:  # noqa: N802
        if watched is self.plotter and event.type() in (QEvent.Type.Enter, QEvent.Type.MouseButtonPress):
            # the view takes the keyboard while the mouse works in it, so X / Y / Z / Escape reach it
            focused = QApplication.focusWidget()
            if event.type() == QEvent.Type.MouseButtonPress or not isinstance(focused, (QLineEdit, QAbstractSpinBox)):
                self.plotter.setFocus()
        if watched is self.plotter and event.type() == QEvent.Type.Wheel:
            wheel: QWheelEvent = event  # type: ignore[assignment]
            if wheel.modifiers() & Qt.KeyboardModifier.ShiftModifier:
                steps = 1 if (wheel.angleDelta().y() or wheel.angleDelta().x()) > 0 else -1
                ratio = self.plotter.devicePixelRatioF()
                x = wheel.position().x() * ratio
                y = (self.plotter.height() - wheel.position().y()) * ratio
                if self.dragger.wheel(x, y, steps):
                    return True
        if watched is self.plotter and event.type() in (QEvent.Type.KeyPress, QEvent.Type.KeyRelease):
            key_event: QKeyEvent = event  # type: ignore[assignment]
            key = Qt.Key(key_event.key())
            if key in AXIS_KEYS and not key_event.isAutoRepeat():
                self.dragger.axis = AXIS_KEYS[key] if event.type() == QEvent.Type.KeyPress else None
                return True
            if key == Qt.Key.Key_Escape and event.type() == QEvent.Type.KeyPress:
                if self.dragger.cancel_drag():
                    self.notify("Drag cancelled")
                return True
        return super().eventFilter(watched, event)

    # ------------------------------------------------------------------ edits
    def delete_selected_point(self) -> None:
        obj, key = self.doc.selected_object(), self.doc.selected_point
        if isinstance(obj, SurfaceObject):
            self.notify("On a surface, delete a whole row or column (Properties › Control net)")
            return
        if not isinstance(obj, CurveObject) or key is None:
            self.notify("Select a control point to delete")
            return
        try:
            new = obj.with_geometry(remove_point(obj.curve, int(key)))
        except SplineError as exc:
            self.notify(str(exc))
            return
        object_id = self.doc.selected_id
        assert object_id is not None
        self.undo.push(ReplaceObject(self.doc, object_id, obj, new, f"Delete point {key}"))
        self.doc.select(object_id, None)

    def add_curve(self) -> None:
        self.add_object("Curve")

    def add_object(self, kind: str, obj: DesignObject | None = None) -> None:
        """Add a new object of ``kind`` (see ``KINDS``) beside what the scene already shows."""
        if obj is None:
            base = "curve" if kind == "Curve" else kind.split(" (")[0].lower()
            obj = build_object(kind, self.doc.unique_name(base), PALETTE[len(self.doc.ids()) % len(PALETTE)])
        views = list(self.scene.views.values())
        if views:
            existing = np.vstack([v.bounds_points() for v in views])
            new_points = points3d(obj)
            shift = np.array([existing[:, 0].max() - new_points[:, 0].min() + 1.5, 0.0, 0.0])
            obj = offset(obj, shift)
        self.undo.push(AddObject(self.doc, obj, f"Add {kind.lower()}"))
        self.fit_view()

    def add_object_dialog(self) -> None:
        dialog = AddDialog(self, len(self.doc.ids()))
        if dialog.exec() != AddDialog.DialogCode.Accepted:
            return
        kind = dialog.kind.currentText()
        base = "curve" if kind == "Curve" else kind.split(" (")[0].lower()
        try:
            obj = dialog.result_object(self.doc.unique_name(base))
        except SplineError as exc:
            self.show_error("Cannot add the object", [str(exc)])
            return
        self.add_object(kind, obj)

    # ------------------------------------------------------------------ view
    def set_view(self, name: str) -> None:
        apply_view(self.plotter, name)
        self.request_render()

    def fit_view(self) -> None:
        self.plotter.reset_camera(render=False)
        self.request_render()

    def set_two_d(self, on: bool) -> None:
        self.dragger.two_d = bool(on)
        if on:
            self.plotter.view_xy(render=False)
            self.plotter.enable_parallel_projection()
        else:
            self.plotter.disable_parallel_projection()
        self.plotter.reset_camera(render=False)
        self.request_render()

    def set_grid(self, on: bool) -> None:
        if on:
            self.plotter.show_grid(color="#888888")
        else:
            self.plotter.remove_bounds_axes()
        self.request_render()

    def view_size(self) -> tuple[int, int]:
        w, h = self.plotter.window_size
        return int(w), int(h)

    def screenshot(self, path: Path, scale: int, transparent: bool) -> None:
        """PNG of the view at ``scale`` times its size; a gradient background cannot be
        transparent, so a plain one stands in while the image is taken."""
        if transparent:
            self.plotter.set_background("white")
        try:
            self.plotter.render()
            self.plotter.screenshot(str(path), transparent_background=transparent, scale=scale)
        finally:
            if transparent:
                self.plotter.set_background(style.BACKGROUND, top=style.BACKGROUND_TOP)
                self.request_render()

    # ------------------------------------------------------------------ files
    def default_new_design(self) -> Design:
        return Design((CurveObject("curve", BSplineCurve(SEVEN[:5], 3)),))

    def load_design(self, design: Design, modified: bool = False) -> None:
        """Show ``design`` (New, Open, recovery); ``modified`` marks it unsaved."""
        self.undo.clear()
        self.doc.load(design)
        if modified:
            self.undo.resetClean()
        else:
            self.undo.setClean()
        self._update_title()

    def current_design(self) -> Design:
        design = self.doc.design()
        return Design(design.objects, camera_of(self.plotter))

    def _rebuild_recent(self) -> None:
        menu = getattr(self, "recent_menu", None)
        if menu is None:
            return
        menu.clear()
        for path in self.files.recent():
            action = menu.addAction(Path(path).name, lambda p=path: self.files.open(p))
            action.setToolTip(path)
        menu.setEnabled(bool(self.files.recent()))

    def _update_title(self, *_: object) -> None:
        name = self.files.path.name if self.files.path else "untitled"
        self.setWindowTitle(f"{name}[*] — Knotwork")
        self.setWindowModified(not self.undo.isClean())

    # ------------------------------------------------------------------ messages
    def notify(self, text: str) -> None:
        self.statusBar().showMessage(text, 6000)

    def show_error(self, title: str, lines: list[str]) -> None:
        box = QMessageBox(QMessageBox.Icon.Warning, title, lines[0] if lines else title, parent=self)
        if len(lines) > 1:
            box.setDetailedText("\n".join(lines))
        box.open()
        self.notify(f"{title}: {lines[0] if lines else ''}")

    def about(self) -> None:
        QMessageBox.about(self, "About Knotwork", "<b>Knotwork</b><br>B-spline, NURBS and Bézier curves and "
                          "surfaces.<br>Algorithms after Piegl &amp; Tiller, <i>The NURBS Book</i>.")

    def show_help(self) -> None:
        QMessageBox.information(self, "Mouse and Keys", HELP)

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802
        if self.files.confirm_discard():
            self.recovery.discard()
            self.plotter.close()
            event.accept()
        else:
            event.ignore()



