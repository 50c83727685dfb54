"""Shift+drag on empty space: a rectangle that selects the control points inside it; and the
grid step that Ctrl-snapping rounds dragged points to."""
from __future__ import annotations

import math
from typing import Any

import numpy as np
from PyQt6.QtCore import QPoint, QRect, QSize
from PyQt6.QtWidgets import QRubberBand


def snap_step(points: np.ndarray) -> float:
    """A round grid step (1, 2 or 5 times a power of ten) about 1/20 of the object's size."""
    extent = float(np.max(np.ptp(points, axis=0))) if len(points) > 1 else 0.0
    if not math.isfinite(extent) or extent <= 0:
        return 1.0
    raw = extent / 20.0
    power = 10.0 ** math.floor(math.log10(raw))
    for factor in (1.0, 2.0, 5.0, 10.0):
        if raw <= factor * power * 1.5:
            return factor * power
    return 10.0 * power


class RubberBand:
    """The rectangle, drawn by Qt over the view; positions are VTK display pixels
    (origin bottom-left, device pixels), as the interactor reports them."""

    def __init__(self, widget: Any) -> None:
        self.widget = widget
        self.band: QRubberBand | None = None
        self.start: tuple[float, float] | None = None
        self.corner: tuple[float, float] | None = None

    @property
    def active(self) -> bool:
        return self.start is not None

    def _qt(self, x: float, y: float) -> QPoint:
        ratio = self.widget.devicePixelRatioF()
        return QPoint(int(round(x / ratio)), int(round(self.widget.height() - y / ratio)))

    def begin(self, x: float, y: float) -> None:
        self.start = self.corner = (float(x), float(y))
        if self.band is None:
            self.band = QRubberBand(QRubberBand.Shape.Rectangle, self.widget)
        self.band.setGeometry(QRect(self._qt(x, y), QSize()))
        self.band.show()

    def extend(self, x: float, y: float) -> None:
        if self.start is None or self.band is None:
            return
        self.corner = (float(x), float(y))
        self.band.setGeometry(QRect(self._qt(*self.start), self._qt(x, y)).normalized())

    def end(self) -> tuple[float, float, float, float] | None:
        """(x0, y0, x1, y1) in display pixels, or None for a click without a drag."""
        start, corner = self.start, self.corner
        self.start = self.corner = None
        if self.band is not None:
            self.band.hide()
        if start is None or corner is None or max(abs(start[0] - corner[0]), abs(start[1] - corner[1])) < 3:
            return None
        return (min(start[0], corner[0]), min(start[1], corner[1]), max(start[0], corner[0]),
                max(start[1], corner[1]))
