"""Qt events of the 3-D view that VTK does not see well: keyboard focus, X / Y / Z axis locks,
Escape (cancels a drag or a waiting tool; otherwise it is left to Edit › Select None, the
selection feature's action), the wheel (the tools first: Shift+wheel over a point changes its
weight, the proportional radius; else zoom toward the cursor), and a right click without a drag
(the operations at the clicked point of a curve)."""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QEvent, QObject, QPointF, Qt
from PyQt6.QtGui import QKeyEvent, QMouseEvent, QWheelEvent
from PyQt6.QtWidgets import QAbstractSpinBox, QApplication, QLineEdit

from app.scene.viewport import Viewport

from .view_tools import ViewTools

AXIS_KEYS = {Qt.Key.Key_X: 0, Qt.Key.Key_Y: 1, Qt.Key.Key_Z: 2}


class ViewEvents(QObject):
    """Event filter installed on the view widget."""

    def __init__(self, viewport: Viewport, tools: ViewTools, notify: Any, context_menu: Any = None) -> None:
        super().__init__(viewport)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.viewport, self.tools, self.notify = viewport, tools, notify
        self.context_menu = context_menu
        self._right_press: QPointF | None = None
        widget = viewport.plotter
        widget.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        widget.installEventFilter(self)

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if event is None or watched is not self.viewport.plotter:
            return False
        kind = event.type()
        if kind in (QEvent.Type.Enter, QEvent.Type.MouseButtonPress):
            self._take_focus(kind)
        if isinstance(event, QMouseEvent) and event.button() == Qt.MouseButton.RightButton:
            self._right_click(event)
        elif kind == QEvent.Type.Wheel and isinstance(event, QWheelEvent):
            return self._wheel(event)
        elif kind == QEvent.Type.ShortcutOverride and isinstance(event, QKeyEvent) \
                and event.key() == Qt.Key.Key_Escape:
            # Escape cancels the view's drag or waiting tool first; with none, it is Select None's
            if self.tools.cancel():
                event.accept()
                return True
            return False
        elif kind in (QEvent.Type.KeyPress, QEvent.Type.KeyRelease) and isinstance(event, QKeyEvent):
            return self._key(event)
        return False

    def _take_focus(self, kind: QEvent.Type) -> None:
        """The view takes the keyboard while the mouse works in it, so X / Y / Z / Escape reach
        it — but merely passing over it does not steal the focus from a field being typed in."""
        focused = QApplication.focusWidget()
        if kind == QEvent.Type.MouseButtonPress or not isinstance(focused, (QLineEdit, QAbstractSpinBox)):
            self.viewport.plotter.setFocus()

    def _right_click(self, event: QMouseEvent) -> None:
        """A right press and release within a few pixels: the context menu (a right drag zooms)."""
        if event.type() == QEvent.Type.MouseButtonPress:
            self._right_press = event.position()
        elif event.type() == QEvent.Type.MouseButtonRelease and self._right_press is not None:
            moved = (event.position() - self._right_press).manhattanLength()
            self._right_press = None
            if moved <= 4 and self.context_menu is not None:
                x, y = self._display_xy(event)
                self.context_menu.open_at(x, y, event.globalPosition().toPoint())

    def _display_xy(self, event: QWheelEvent | QMouseEvent) -> tuple[float, float]:
        widget = self.viewport.plotter
        ratio = widget.devicePixelRatioF()
        return event.position().x() * ratio, (widget.height() - event.position().y()) * ratio

    def _wheel(self, event: QWheelEvent) -> bool:
        delta = event.angleDelta().y() or event.angleDelta().x()
        if delta == 0:
            return True
        steps = 1 if delta > 0 else -1
        x, y = self._display_xy(event)
        alt = bool(event.modifiers() & Qt.KeyboardModifier.AltModifier)
        shift = bool(event.modifiers() & Qt.KeyboardModifier.ShiftModifier)
        if self.tools.wheel(x, y, steps, shift, alt):
            return True                     # a weight, the proportional-editing radius
        if shift:
            return False
        self.viewport.zoom_at(x, y, steps)
        return True

    def _key(self, event: QKeyEvent) -> bool:
        key = Qt.Key(event.key())
        if key in AXIS_KEYS and not event.isAutoRepeat():
            self.tools.axis = AXIS_KEYS[key] if event.type() == QEvent.Type.KeyPress else None
            return True
        if key == Qt.Key.Key_Escape and event.type() == QEvent.Type.KeyPress:
            return self.tools.cancel()       # Select None disabled (nothing selected): a drag may still cancel
        return False
