"""The Basis functions dock: a live plot of N_i,p(t) over the domain (pyqtgraph), knots marked,
the selected point's function highlighted."""
from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PyQt6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QVBoxLayout, QWidget

from core.basis import basis_functions
from core.design import CurveObject, DesignObject, SurfaceObject
from core.direction import Direction

from ..document import Document

SAMPLES = 400


def direction_basis(direction: Direction, samples: int = SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """Parameters and the dense (samples, n_stored) matrix of basis values over the domain."""
    low, high = direction.domain
    t = np.linspace(low, high, samples)
    return t, basis_functions(direction.knots, direction.degree, t).toarray()


class BasisPlot(QWidget):
    def __init__(self, doc: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc = doc
        pg.setConfigOptions(antialias=True, background="w", foreground="k")
        self.plot = pg.PlotWidget()
        self.plot.setToolTip("Basis functions N_i,p(t); dashed lines are knots, the bold curve belongs to "
                             "the selected control point")
        self.plot.showGrid(x=True, y=True, alpha=0.2)
        self.plot.setYRange(-0.05, 1.05)
        self.caption = QLabel()
        self.axis_choice = QComboBox()
        self.axis_choice.addItems(["u direction", "v direction"])
        self.axis_choice.setToolTip("Which direction of the surface to plot")
        self.axis_choice.currentIndexChanged.connect(lambda _: self.refresh())
        header = QHBoxLayout()
        header.addWidget(self.caption, 1)
        header.addWidget(self.axis_choice)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addLayout(header)
        layout.addWidget(self.plot)
        self.lines: list[pg.PlotDataItem] = []
        self._key: tuple | None = None
        doc.selection_changed.connect(self.refresh)
        doc.object_changed.connect(lambda _id, aspect: self.refresh() if aspect == "geometry" else None)
        doc.reset.connect(self.refresh)

    def _direction(self, obj: DesignObject | None) -> Direction | None:
        self.axis_choice.setVisible(isinstance(obj, SurfaceObject))
        if isinstance(obj, CurveObject):
            return obj.curve.direction
        if isinstance(obj, SurfaceObject):
            return obj.surface.directions[self.axis_choice.currentIndex()]
        return None

    def refresh(self) -> None:
        obj = self.doc.selected_object()
        direction = self._direction(obj)
        if direction is None:
            self.plot.clear()
            self.lines = []
            self._key = None
            self.caption.setText("No object selected")
            return
        key = (direction.knots.tobytes(), direction.degree, direction.mode, direction.n_user)
        if key != self._key:
            self._rebuild(direction)
            self._key = key
        self._highlight(obj, direction)

    def _rebuild(self, direction: Direction) -> None:
        self.plot.clear()
        t, values = direction_basis(direction)
        count = values.shape[1]
        self.lines = []
        for i in range(count):
            colour = pg.intColor(i, hues=max(count, 2), alpha=200)
            self.lines.append(self.plot.plot(t, values[:, i], pen=pg.mkPen(colour, width=1.5)))
        for knot in np.unique(direction.knots):
            self.plot.addItem(pg.InfiniteLine(pos=float(knot), angle=90,
                                              pen=pg.mkPen((120, 120, 120), style=pg.QtCore.Qt.PenStyle.DashLine)))
        low, high = direction.domain
        self.plot.setXRange(low, high, padding=0.02)

    def _highlight(self, obj: DesignObject | None, direction: Direction) -> None:
        point = self.doc.selected_point
        axis = self.axis_choice.currentIndex()
        if isinstance(obj, SurfaceObject) and point is not None:
            point = point[axis]
        columns = set()
        if point is not None:
            columns = {point}
            if direction.mode == "closed" and point < direction.degree:
                columns.add(point + direction.n_user)
        for i, line in enumerate(self.lines):
            colour = pg.intColor(i, hues=max(len(self.lines), 2), alpha=255 if i in columns else 150)
            line.setPen(pg.mkPen(colour, width=4 if i in columns else 1.5))
        what = f"{'uv'[axis]} direction of the surface" if isinstance(obj, SurfaceObject) else "curve"
        self.caption.setText(f"N_i,{direction.degree}(t) of the {what}, {direction.mode}, "
                             f"{direction.knots.size} knots"
                             + (f" — point {point} highlighted" if point is not None else ""))
