"""The construction's parameter in the basis plot: a vertical line at t, shown while the
construction is drawn, so the basis functions that are non-zero at t (the active span's p + 1)
can be read off where it crosses them."""
from __future__ import annotations

from typing import Any

import pyqtgraph as pg
from PyQt6.QtCore import QObject

LINE_PEN = pg.mkPen((214, 39, 40), width=2)


class ParameterLine(QObject):
    """A line in ``basis_plot.plot`` that follows ``construction`` (a ConstructionOverlay)."""

    def __init__(self, basis_plot: Any, construction: Any) -> None:
        super().__init__(basis_plot)
        self.construction = construction
        self.line = pg.InfiniteLine(angle=90, movable=False, pen=LINE_PEN)
        self.line.setVisible(False)
        basis_plot.plot.addItem(self.line)
        construction.drawn.connect(self._follow)

    def _follow(self, drawn: bool) -> None:
        obj = self.construction.curve_object() if drawn else None
        self.line.setVisible(obj is not None)
        if obj is not None:
            self.line.setValue(self.construction.parameter(obj.curve))
