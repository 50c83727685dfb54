"""Qt events of the 3-D view that VTK does not see well: keyboard focus, X / Y / Z axis locks,
Escape, the wheel (zoom toward the cursor; Shift+wheel over a point changes its weight)."""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QEvent, QObject, Qt
from PyQt6.QtGui import QKeyEvent, QWheelEvent
from PyQt6.QtWidgets import QAbstractSpinBox, QApplication, QLineEdit

from ..scene.viewport import Viewport
from .drag import PointDragger

AXIS_KEYS = {Qt.Key.Key_X: 0, Qt.Key.Key_Y: 1, Qt.Key.Key_Z: 2}


class ViewEvents(QObject):
    """Event filter installed on the view widget."""

    def __init__(self, viewport: Viewport, dragger: PointDragger, notify: Any) -> None:
        super().__init__(viewport)
        self.viewport, self.dragger, self.notify = viewport, dragger, notify
        widget = viewport.plotter
        widget.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        widget.installEventFilter(self)

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:  # noqa: N802 - Qt's name
        if event is None or watched is not self.viewport.plotter:
            return False
        kind = event.type()
        if kind in (QEvent.Type.Enter, QEvent.Type.MouseButtonPress):
            self._take_focus(kind)
        elif kind == QEvent.Type.Wheel and isinstance(event, QWheelEvent):
            return self._wheel(event)
        elif kind in (QEvent.Type.KeyPress, QEvent.Type.KeyRelease) and isinstance(event, QKeyEvent):
            return self._key(event)
        return False

    def _take_focus(self, kind: QEvent.Type) -> None:
        """The view takes the keyboard while the mouse works in it, so X / Y / Z / Escape reach
        it — but merely passing over it does not steal the focus from a field being typed in."""
        focused = QApplication.focusWidget()
        if kind == QEvent.Type.MouseButtonPress or not isinstance(focused, (QLineEdit, QAbstractSpinBox)):
            self.viewport.plotter.setFocus()

    def _display_xy(self, event: QWheelEvent) -> tuple[float, float]:
        widget = self.viewport.plotter
        ratio = widget.devicePixelRatioF()
        return event.position().x() * ratio, (widget.height() - event.position().y()) * ratio

    def _wheel(self, event: QWheelEvent) -> bool:
        delta = event.angleDelta().y() or event.angleDelta().x()
        if delta == 0:
            return True
        steps = 1 if delta > 0 else -1
        x, y = self._display_xy(event)
        if event.modifiers() & Qt.KeyboardModifier.ShiftModifier:
            return self.dragger.wheel(x, y, steps)
        self.viewport.zoom_at(x, y, steps)
        return True

    def _key(self, event: QKeyEvent) -> bool:
        key = Qt.Key(event.key())
        if key in AXIS_KEYS and not event.isAutoRepeat():
            self.dragger.axis = AXIS_KEYS[key] if event.type() == QEvent.Type.KeyPress else None
            return True
        if key == Qt.Key.Key_Escape and event.type() == QEvent.Type.KeyPress:
            if self.dragger.cancel_drag():
                self.notify("Drag cancelled")
            return True
        return False
