"""The Basis functions dock: a live plot of N_i,p(t) (or the rational R_i,p(t) when the weights
differ) over the domain, knots marked, the selected point's function highlighted.

The plot has a fixed number of pyqtgraph items whatever the number of functions: function i
belongs to colour group ``i % GROUPS`` and each group is one polyline with NaN breaks between
its functions, so a 10,000-point curve costs the same number of items as a seven-point one. It
depends on the knots, the degree and the weights only: a moved control point does not redraw it.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyqtgraph as pg
from PyQt6.QtWidgets import QComboBox, QHBoxLayout, QLabel, QVBoxLayout, QWidget

from app.model.document import Document
from core.design.model import DesignObject
from core.geometry.basis import local_basis
from core.geometry.direction import Direction

#: polyline vertices of all functions together: the drawing cost stays flat as n grows
VERTEX_BUDGET = 24_000
MIN_PER_SPAN, MAX_PER_SPAN = 3, 100
#: colour groups; the supports of N_i and N_{i+GROUPS} never overlap (degree <= 10 < GROUPS)
GROUPS = 12
#: the functions of the selected points other than the current one: bold, below the current one's
OTHERS_PEN = pg.mkPen((40, 40, 40, 200), width=2.5)
KNOT_PEN = pg.mkPen((120, 120, 120), style=pg.QtCore.Qt.PenStyle.DashLine)


class BasisLines:
    """The sampled basis functions of one direction: ``len()`` functions, ``[i]`` the (t, y)
    polyline of function i, ``group(g)`` all functions ``i % GROUPS == g`` in one NaN-broken line."""

    def __init__(self, function: np.ndarray, t: np.ndarray, y: np.ndarray, count: int) -> None:
        self.function, self.t, self.y, self.count = function, t, y, count     # sorted by function
        self._starts = np.searchsorted(function, np.arange(count + 1))

    def __len__(self) -> int:
        return self.count

    def __getitem__(self, i: int) -> tuple[np.ndarray, np.ndarray]:
        if not 0 <= i < self.count:
            raise IndexError(f"basis function {i}: must be in 0..{self.count - 1}")
        rows = slice(self._starts[i], self._starts[i + 1])
        return self.t[rows], self.y[rows]

    def polyline(self, mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The vertices whose function ``mask`` selects, a NaN between consecutive functions."""
        function, t, y = self.function[mask], self.t[mask], self.y[mask]
        breaks = np.flatnonzero(np.diff(function)) + 1
        return np.insert(t, breaks, np.nan), np.insert(y, breaks, np.nan)

    def group(self, g: int) -> tuple[np.ndarray, np.ndarray]:
        return self.polyline(self.function % GROUPS == g)


def sample_basis(direction: Direction, weights: np.ndarray | None = None,
                 budget: int = VERTEX_BUDGET) -> BasisLines:
    """Every stored basis function of ``direction`` on its own support, ``weights`` (one per
    stored function) making them rational: R_i = w_i N_i / sum_j w_j N_j (NURBS Book eq. 4.2).

    Each non-empty span of the domain gets the same number of samples, ends included, and each
    sample has exactly p+1 non-zero functions (A2.2), so the polylines are assembled from those
    (sample, function) pairs sorted by function: no loop over functions.
    """
    knots, p = direction.knots, direction.degree
    n = direction.stored_count
    spans = np.arange(p, n)
    spans = spans[knots[spans + 1] > knots[spans]]
    per_span = int(np.clip(budget // max(spans.size * (p + 1), 1), MIN_PER_SPAN, MAX_PER_SPAN))
    fraction = np.linspace(0.0, 1.0, per_span)
    t = (knots[spans, None] + fraction * (knots[spans + 1] - knots[spans])[:, None]).ravel()
    sample_spans = np.repeat(spans, per_span)
    values = local_basis(knots, p, sample_spans, t)                     # (m, p+1), the span's own values
    function = sample_spans[:, None] - p + np.arange(p + 1)
    if weights is not None:
        values = values * weights[function]
        values /= values.sum(axis=1, keepdims=True)
    order = np.argsort(function.ravel(), kind="stable")                 # by function, then by t
    return BasisLines(function.ravel()[order], np.repeat(t, p + 1)[order], values.ravel()[order], n)


def knot_segments(knots: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Vertical segments at the distinct knots, as pairs for one ``connect="pairs"`` item."""
    distinct = np.unique(knots)
    return np.repeat(distinct, 2), np.tile([-0.05, 1.05], distinct.size)


def group_pen(g: int, count: int, alpha: int = 150, width: float = 1.0) -> Any:
    # a 1-pixel cosmetic pen takes Qt's fast path: 4 ms for 24,000 vertices, 1.5 pixels take 500
    return pg.mkPen(pg.intColor(g, hues=max(min(count, GROUPS), 2), alpha=alpha), width=width)


def plotted_weights(obj: DesignObject, axis: int, point: Any) -> np.ndarray | None:
    """The weights that make the plotted functions rational, or None when all are equal: a
    curve's own; for a surface, those of the net column (u) or row (v) through the selected
    point (through index 0 when none is selected)."""
    geometry = obj.geometry
    if not geometry.is_rational:
        return None
    if len(obj.directions) == 1:
        return geometry.wrapped_weights
    other = 0 if point is None else int(point[1 - axis])
    weights = geometry.wrapped_weights
    line = weights[:, other] if axis == 0 else weights[other, :]
    return None if np.all(line == line[0]) else line


class BasisPlot(QWidget):
    def __init__(self, doc: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc = doc
        pg.setConfigOptions(antialias=True, background="w", foreground="k")
        self.plot = pg.PlotWidget()
        self.plot.setToolTip("Basis functions N_i,p(t); dashed lines are knots, the bold coloured curve belongs to "
                             "the current control point, the dark bold ones to the other selected points")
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
        self.groups = [self.plot.plot(connect="finite", pen=group_pen(g, GROUPS)) for g in range(GROUPS)]
        self.others = self.plot.plot(connect="finite", pen=OTHERS_PEN)    # the other selected points'
        self.highlight = self.plot.plot(connect="finite")                   # the current point's, on top
        self.knot_marks = pg.PlotCurveItem(connect="pairs", pen=KNOT_PEN)
        self.plot.addItem(self.knot_marks)
        self.lines = BasisLines(np.zeros(0, np.intp), np.zeros(0), np.zeros(0), 0)
        self._key: tuple | None = None
        doc.selection_changed.connect(self.refresh)
        doc.geometry_changed.connect(lambda _id: self.refresh())
        doc.points_moved.connect(self._points_moved)
        doc.reset.connect(self.refresh)

    def _direction(self, obj: DesignObject | None) -> Direction | None:
        two = obj is not None and len(obj.directions) == 2
        self.axis_choice.setVisible(two)
        if obj is None or not obj.directions:         # a point object has no basis functions
            return None
        return obj.directions[self.axis_choice.currentIndex() if two else 0]

    def _points_moved(self, object_id: int, _moved: list[Any]) -> None:
        """A drag or a weight edit: only a change of the plotted weights redraws the plot."""
        if object_id == self.doc.selected_id:
            self.refresh(highlight=False)

    def refresh(self, highlight: bool = True) -> None:
        obj = self.doc.selected_object()
        direction = self._direction(obj)
        if obj is None or direction is None:
            self._clear()
            return
        axis = self.axis_choice.currentIndex() if len(obj.directions) == 2 else 0
        weights = plotted_weights(obj, axis, self.doc.selected_point)
        key = (direction.knots.tobytes(), direction.degree, direction.mode, direction.n_user,
               None if weights is None else weights.tobytes())
        if key != self._key:
            self._rebuild(direction, weights)
            self._key = key
            highlight = True
        if highlight:
            self._highlight(obj, direction, weights is not None)

    def _clear(self) -> None:
        for item in self.groups + [self.others, self.highlight, self.knot_marks]:
            item.setData([], [])
        self.lines = BasisLines(np.zeros(0, np.intp), np.zeros(0), np.zeros(0), 0)
        self._key = None
        self.caption.setText("No object selected")

    def _rebuild(self, direction: Direction, weights: np.ndarray | None) -> None:
        self.lines = sample_basis(direction, weights)
        count = len(self.lines)
        for g, item in enumerate(self.groups):
            item.setData(*self.lines.group(g))
            item.setPen(group_pen(g, count))
        self.knot_marks.setData(*knot_segments(direction.knots))
        low, high = direction.domain
        self.plot.setXRange(low, high, padding=0.02)

    def _functions_of(self, direction: Direction, index: int) -> list[int]:
        if direction.mode == "closed" and index < direction.degree:
            return [index, index + direction.n_user]              # the wrapped copy is the same point
        return [index]

    def _selected_functions(self, obj: DesignObject, direction: Direction) -> tuple[list[int], list[int]]:
        """The current point's functions, and those of the other selected points (for a surface,
        the index along the plotted direction)."""
        two = len(obj.directions) == 2
        axis = self.axis_choice.currentIndex() if two else 0

        def index(key: Any) -> int:
            return int(key[axis]) if two else int(key)

        point = self.doc.selected_point
        current = [] if point is None else self._functions_of(direction, index(point))
        others = sorted({f for key in self.doc.selected_points for f in self._functions_of(direction, index(key))}
                        - set(current))
        return current, others

    def _highlight(self, obj: DesignObject, direction: Direction, rational: bool) -> None:
        functions, others = self._selected_functions(obj, direction)
        self.others.setData(*self.lines.polyline(np.isin(self.lines.function, others)) if others else ([], []))
        if functions:
            self.highlight.setData(*self.lines.polyline(np.isin(self.lines.function, functions)))
            self.highlight.setPen(group_pen(functions[0] % GROUPS, len(self.lines), alpha=255, width=4))
        else:
            self.highlight.setData([], [])
        axis = self.axis_choice.currentIndex()
        what = f"{'uv'[axis]} direction of the surface" if len(obj.directions) == 2 else "curve"
        name = "R" if rational else "N"
        self.caption.setText(f"{name}_i,{direction.degree}(t) of the {what}, {direction.mode}, "
                             f"{direction.knots.size} knots"
                             + (", rational" if rational else "")
                             + (f" — point {functions[0]} highlighted" if functions else "")
                             + (f" (dark: {len(self.doc.selected_points) - 1} more selected)" if others else ""))
