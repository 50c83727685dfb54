"""The "Curve through points" mode: while its action is checked, each left click in
the view places a data point — in the plane z = 0 in a top or 2-D view, otherwise in the plane
through the last point facing the camera — and the curve through them (or near them, with N
control points) is shown live. Backspace removes the last point; Escape, Cancel or unchecking
the action ends the mode leaving the document untouched; Create pushes ONE ``AddObject``.

The tool owns two actors (the markers and the curve), removed when the mode ends. It filters
the view widget's Qt events before VTK sees them, so no click of the mode rotates the camera,
drags a control point or selects anything; the wheel and the middle button still zoom and pan.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Callable

import numpy as np
from PyQt6.QtCore import QEvent, QObject, QPointF, Qt
from PyQt6.QtGui import QAction, QKeyEvent, QMouseEvent, QUndoStack
from PyQt6.QtWidgets import QDockWidget

from app.model.commands import AddObject
from app.model.document import Document
from app.scene.projection import display_ray, ray_plane, view_normal
from app.scene.sketch import Sketch
from core.design.model import CurveObject
from core.errors import SplineError

from .fit_panel import FitPanel
from .fit_settings import Fit, FitSettings, fit_points

if TYPE_CHECKING:
    from .fit_file import FileFit

CLICK_PIXELS = 4          # a press and release further apart is a drag, not a click
CURVE_NAME = "fitted curve"
MAX_SAMPLES = 20_000


class FitTool(QObject):
    def __init__(self, plotter: Any, viewport: Any, doc: Document, undo: QUndoStack,
                 notify: Callable[[str], None], panel: FitPanel, action: QAction) -> None:
        super().__init__(plotter)
        self.plotter, self.viewport, self.doc, self.undo, self.notify = plotter, viewport, doc, undo, notify
        self.panel, self.action = panel, action
        self.points = np.empty((0, 3))
        self.settings = panel.settings()
        self.fit: Fit | None = None
        self.error: str | None = None
        self.sketch = Sketch(plotter)
        self._press: QPointF | None = None
        self.dock: QDockWidget | None = None          # set by app.fit.feature.install_fit_tool
        self.file_fit: FileFit | None = None
        action.toggled.connect(self._toggled)
        panel.settings_changed.connect(self.set_settings)
        panel.create_requested.connect(self.create)
        panel.cancel_requested.connect(self.cancel)
        doc.reset.connect(self.cancel)          # a design opened or new: the points belonged to the old view

    @property
    def active(self) -> bool:
        return self.action.isChecked()

    # ------------------------------------------------------------------ mode
    def _toggled(self, on: bool) -> None:
        if self.dock is not None:
            self.dock.setVisible(on)
        if on:
            self.points = np.empty((0, 3))
            self.plotter.installEventFilter(self)
            self.plotter.setFocus()
            self._refresh()
            self.notify("Curve through points: click to place points, Backspace removes the last, "
                        "Escape ends")
        else:
            self.plotter.removeEventFilter(self)
            self._remove_actors()
            self.points, self.fit, self._press = np.empty((0, 3)), None, None

    def close(self) -> None:
        """The window closes: end the mode and stop a file fit (its thread must not outlive Qt)."""
        self.action.setChecked(False)
        if self.file_fit is not None:
            self.file_fit.stop()

    def cancel(self) -> None:
        """End the mode; the document was never touched."""
        self.action.setChecked(False)

    def create(self) -> bool:
        """Push the fitted curve as one undo step and end the mode."""
        if self.fit is None:
            self.notify("Place at least two points first")
            return False
        name = self.doc.unique_name(CURVE_NAME)
        self.undo.push(AddObject(self.doc, CurveObject(name, self.fit.curve), f"Add {name}"))
        self.notify(f"Added {name} through {len(self.points)} points")
        self.action.setChecked(False)
        return True

    # ------------------------------------------------------------------ points
    def set_settings(self, settings: FitSettings) -> None:
        self.settings = settings
        if self.active:
            self._refresh()

    def add_point(self, world: np.ndarray) -> None:
        world = np.asarray(world, dtype=float).reshape(3)
        if len(self.points) and np.array_equal(world, self.points[-1]):
            self.notify("The same point again: ignored (consecutive points must differ)")
            return
        self.points = np.vstack([self.points, world])
        self._refresh()

    def remove_last(self) -> None:
        if len(self.points):
            self.points = self.points[:-1]
            self._refresh()

    def click_at(self, x: float, y: float) -> None:
        """The data point under display pixel (x, y)."""
        renderer = self.plotter.renderer
        origin, direction = display_ray(renderer, x, y)
        normal = view_normal(renderer)
        if self.viewport.two_d or abs(normal[2]) > 0.999:
            world = ray_plane(origin, direction, np.zeros(3), np.array([0.0, 0.0, 1.0]))
            world[2] = 0.0                   # exactly in the plane, so the curve is 2-D
        else:
            anchor = self.points[-1] if len(self.points) else np.array(renderer.GetActiveCamera().GetFocalPoint())
            world = ray_plane(origin, direction, anchor, normal)
        self.add_point(world)

    # ------------------------------------------------------------------ fit and draw
    def _refresh(self) -> None:
        self.fit, self.error = None, None
        self.panel.show_point_count(len(self.points))
        if len(self.points) >= 2:
            try:
                self.fit = fit_points(self.points, self.settings)
            except SplineError as exc:
                self.error = str(exc)       # shown in the panel; the next click may mend it
        self.panel.show_result(self._describe())
        self.panel.create_button.setEnabled(self.fit is not None)
        self._draw()

    def _describe(self) -> str:
        if self.fit is None:
            return self.error or f"{len(self.points)} point(s): click to place more"
        curve = self.fit.curve
        text = f"{len(self.points)} points, degree {curve.degree}, {curve.control_points.shape[0]} control points"
        if self.fit.max_residual is not None:
            text += f", max residual {self.fit.max_residual:.4g}"
        return text

    def curve_samples(self) -> np.ndarray:
        assert self.fit is not None
        curve = self.fit.curve
        low, high = curve.domain
        count = min(MAX_SAMPLES, 32 * curve.control_points.shape[0] + 1)
        xyz = curve.evaluate(np.linspace(low, high, count))
        return np.column_stack([xyz, np.zeros(count)]) if xyz.shape[1] == 2 else xyz

    def _draw(self) -> None:
        self.sketch.points("markers", np.asarray(self.points, float).reshape(-1, 3),
                           color="#ff7f0e", point_size=11, render_points_as_spheres=True)
        self.sketch.line("curve", self.curve_samples() if self.fit is not None else None,
                         color="#2ca02c", line_width=3)
        self.viewport.request_render()

    def _remove_actors(self) -> None:
        self.sketch.clear()
        self.viewport.request_render()

    # ------------------------------------------------------------------ events of the view
    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if event is None or watched is not self.plotter:
            return False
        if isinstance(event, QKeyEvent) and event.type() == QEvent.Type.ShortcutOverride \
                and event.key() == Qt.Key.Key_Escape:
            event.accept()              # Escape is the tool's while it is on, not Select None's
            return True
        if isinstance(event, QKeyEvent) and event.type() == QEvent.Type.KeyPress:
            return self._key(event)
        if isinstance(event, QMouseEvent):
            return self._mouse(event)
        return False

    def _key(self, event: QKeyEvent) -> bool:
        if event.key() == Qt.Key.Key_Escape:
            self.cancel()
            return True
        if event.key() == Qt.Key.Key_Backspace:
            self.remove_last()
            return True
        return False

    def _mouse(self, event: QMouseEvent) -> bool:
        """Left presses and releases are the tool's (a press without a drag places a point)."""
        kind = event.type()
        if kind == QEvent.Type.MouseButtonPress and event.button() == Qt.MouseButton.LeftButton:
            self.plotter.setFocus()
            self._press = event.position()
            return True
        if kind == QEvent.Type.MouseButtonRelease and event.button() == Qt.MouseButton.LeftButton:
            press, self._press = self._press, None
            if press is not None and (event.position() - press).manhattanLength() <= CLICK_PIXELS:
                ratio = self.plotter.devicePixelRatioF()
                self.click_at(event.position().x() * ratio, (self.plotter.height() - event.position().y()) * ratio)
            return True
        if kind == QEvent.Type.MouseMove and event.buttons() & Qt.MouseButton.LeftButton:
            return True
        return kind == QEvent.Type.MouseButtonDblClick and event.button() == Qt.MouseButton.LeftButton
