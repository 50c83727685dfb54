"""The Curvature dock: κ(t) of the selected curve over its domain (``core.analysis.differential.curvature``,
exact rational derivatives), knots as dashed vertical lines, the largest curvature and (once
edits pause) the curve's length in the caption.

One pyqtgraph item draws the graph and one the knots whatever the curve's size: the samples per
span shrink as spans grow (``SAMPLE_BUDGET`` in all), and beyond a sample per pixel the graph
draws each pixel column's extremes. The graph depends on the geometry only: it
redraws on an edit or a drag of the selected curve (at most once per turn of the event loop) and
when another object is selected, never when only the selected point changes; while it is hidden
(its tab behind the basis functions) it only notes that it is stale and redraws when shown.
"""
from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QLabel, QVBoxLayout, QWidget

from app.model.document import Document
from app.panels.lazy_redraw import LazyRedraw
from core.analysis.arclength import arc_length
from core.analysis.differential import curvature, signed_curvature
from core.design.model import CurveObject
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import breakpoint_parameters, span_samples

SAMPLE_BUDGET = 8000
#: the caption's arc length waits until edits pause this long: on a 1000-span curve it costs
#: 22 ms, ten times the graph itself, and a drag does not need it every frame
LENGTH_DELAY_MS = 150
MIN_PER_SPAN, MAX_PER_SPAN = 4, 64
GRAPH_PEN = pg.mkPen((31, 119, 180), width=1)
KNOT_PEN = pg.mkPen((120, 120, 120), style=pg.QtCore.Qt.PenStyle.DashLine)


def sample_parameters(curve: BSplineCurve, budget: int = SAMPLE_BUDGET) -> np.ndarray:
    """The graph's parameters: every breakpoint among them, ``budget`` in all or so."""
    spans = max(1, breakpoint_parameters(curve.direction).size - 1)
    per_span = int(np.clip(budget // spans, MIN_PER_SPAN, MAX_PER_SPAN))
    return span_samples(curve.direction, per_span)


def curvature_samples(curve: BSplineCurve, budget: int = SAMPLE_BUDGET) -> tuple[np.ndarray, np.ndarray]:
    """Parameters (every breakpoint among them) and κ there."""
    t = sample_parameters(curve, budget)
    return t, curvature(curve, t)


def knot_lines(curve: BSplineCurve, top: float, bottom: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Vertical segments from ``bottom`` to ``top`` at the breakpoints, as pairs for ``connect="pairs"``."""
    breaks = breakpoint_parameters(curve.direction)
    return np.repeat(breaks, 2), np.tile([bottom, top], breaks.size)


class CurvaturePlot(LazyRedraw, QWidget):
    """κ(t) of the document's selected curve: ``t`` and ``kappa`` (|κ|); ``plotted`` is what is
    plotted, the signed curvature of a curve in the XY plane."""

    #: a redraw (the samples' curvature, the axes and the graph: 8-10 ms for a 1000-span curve)
    #: at most every other frame of a 30 frames/s drag
    min_interval_s = 0.05

    def __init__(self, doc: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc = doc
        self.plot = pg.PlotWidget()
        self.plot.setToolTip("Curvature κ(t) of the selected curve; dashed lines are its breakpoints")
        self.plot.showGrid(x=True, y=True, alpha=0.2)
        self.plot.setLabel("left", "κ")
        self.plot.setLabel("bottom", "t")
        self.caption = QLabel()
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addWidget(self.caption)
        layout.addWidget(self.plot)
        self.graph = self.plot.plot(pen=GRAPH_PEN)
        # a long curve has more samples than the plot has pixels: pyqtgraph draws each pixel
        # column's lowest and highest value ("peak": the same picture), only those in view
        self.graph.setDownsampling(auto=True, method="peak")
        self.graph.setClipToView(True)
        self.knot_marks = pg.PlotCurveItem(connect="pairs", pen=KNOT_PEN)
        self.plot.addItem(self.knot_marks)
        self.t, self.kappa = np.zeros(0), np.zeros(0)
        self.plotted = self.kappa
        self._shown_id: int | None = None
        self._length_timer = QTimer(self)
        self._length_timer.setSingleShot(True)
        self._length_timer.setInterval(LENGTH_DELAY_MS)
        self._length_timer.timeout.connect(self._show_length)
        self._peak_text = ""
        doc.selection_changed.connect(self._selection_changed)
        doc.geometry_changed.connect(self._edited)
        doc.points_moved.connect(lambda object_id, _keys: self._edited(object_id))
        doc.reset.connect(self.schedule)
        doc.object_removed.connect(lambda _id: self.schedule())
        self.refresh()

    def _selection_changed(self) -> None:
        if self.doc.selected_id != self._shown_id:
            self.schedule()

    def _edited(self, object_id: int) -> None:
        if object_id == self.doc.selected_id:
            self.schedule()

    def refresh(self) -> None:
        self.redrawn()
        obj = self.doc.selected_object()
        self._shown_id = self.doc.selected_id
        if not isinstance(obj, CurveObject):
            self.t, self.kappa = np.zeros(0), np.zeros(0)
            self.plotted = self.kappa
            self.graph.setData([], [])
            self.knot_marks.setData([], [])
            self.caption.setText("Curvature: select a curve")
            return
        curve = obj.curve
        self.t = sample_parameters(curve)
        planar = curve.dimension == 2 or not np.any(curve.control_points[:, 2] - curve.control_points[0, 2])
        if planar:      # a curve in the XY plane turns left (κ > 0) or right (κ < 0): inflections are zeros
            self.plotted = signed_curvature(curve, self.t)
            self.kappa = np.abs(self.plotted)       # one evaluation of the derivatives a drag frame, not two
        else:
            self.kappa = curvature(curve, self.t)
            self.plotted = self.kappa
        top = float(self.kappa.max()) if self.kappa.size else 0.0
        self.graph.setData(self.t, self.plotted)
        low = float(min(0.0, self.plotted.min())) if self.plotted.size else 0.0
        self.knot_marks.setData(*knot_lines(curve, 1.05 * top if top > 0 else 1.0, 1.05 * low))
        peak = int(np.argmax(self.kappa))
        self._peak_text = f"largest |κ| {top:.4g} at t = {self.t[peak]:.4g}"
        what = "signed κ(t) (> 0 turns left)" if planar else "κ(t)"
        self.caption.setText(f"{what} of '{obj.name}': {self._peak_text}")
        self._length_timer.start()

    def _show_length(self) -> None:
        obj = self.doc.selected_object()
        if isinstance(obj, CurveObject) and self.kappa.size:
            self.caption.setText(f"κ(t) of '{obj.name}': length {arc_length(obj.curve):.6g}, {self._peak_text}")
