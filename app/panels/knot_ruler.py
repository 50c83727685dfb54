"""The knot ruler: a strip showing the knot vector, where knots are dragged between their
neighbours, inserted by double-click and removed from their context menu."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QPointF, QRectF, Qt, pyqtSignal
from PyQt6.QtGui import QColor, QMouseEvent, QPainter, QPaintEvent, QPen, QPolygonF
from PyQt6.QtWidgets import QMenu, QSizePolicy, QWidget

from core.geometry.knots import continuity_text, reduced_continuity

MARGIN = 14.0
HIT_PIXELS = 7.0
MAX_CONTINUITY_LABELS = 40
SNAP_PIXELS = 6.0      # a double-click this close to a knot inserts that very knot (multiplicity + 1)
CTRL_STEPS = 20        # Ctrl while dragging: the knot snaps to 1/20 of the domain


def round_step(value: float, low: float, high: float, steps: int = CTRL_STEPS) -> float:
    """``value`` rounded to the nearest of ``steps`` equal parts of [low, high]."""
    step = (high - low) / steps
    return low + round((value - low) / step) * step if step > 0 else value


DOT_DIAMETER = 9.0
LEVEL = 9.0            # pixels between the dots of a stack
#: the most dots a stack draws; a higher multiplicity draws this many and "×m" beside them
#: (a clamped degree-6 end has 7 knots: its stack once ran off the ruler's top)
MAX_LEVELS = 4
RULER_HEIGHT = 70      # a full stack, its "×m" and a continuity label above it fit


def _dot_pen(colour: str) -> QPen:
    """A round pen as wide as a knot's dot: ``drawPoints`` then draws filled discs."""
    pen = QPen(QColor(colour), DOT_DIAMETER)
    pen.setCapStyle(Qt.PenCapStyle.RoundCap)
    return pen


def knot_columns(knots: np.ndarray, domain: tuple[float, float],
                 x_of: Callable[[np.ndarray], np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The pixel columns where knots are drawn: their x, the height of the stack there (the
    highest multiplicity of the knot values falling into that column, not their sum: distinct
    knots a pixel apart are not a repeated knot) and whether any of them lies in ``domain``."""
    values, multiplicity = np.unique(knots, return_counts=True)
    pixel = np.round(x_of(values)).astype(np.int64)
    columns, column_of = np.unique(pixel, return_inverse=True)
    height = np.zeros(columns.size, np.int64)
    np.maximum.at(height, column_of, multiplicity)
    inside = np.zeros(columns.size, bool)
    np.logical_or.at(inside, column_of, (values >= domain[0]) & (values <= domain[1]))
    return columns.astype(float), height, inside


class KnotRuler(QWidget):
    knot_dragging = pyqtSignal(int, float, arguments=["index", "value"])           # a preview
    knot_dropped = pyqtSignal(int, float, float, arguments=["index", "start", "end"])
    insert_requested = pyqtSignal(float, arguments=["value"])
    remove_requested = pyqtSignal(int, arguments=["index"])

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.knots = np.zeros(0)
        self.domain = (0.0, 1.0)
        self.continuity: list[tuple[float, int, int]] = []
        self.selected_span: tuple[float, float] | None = None
        self._stack: list[int] = []
        self._dragging: int | None = None
        self._drag_value: float | None = None          # shown beside the knot while it is dragged
        self._press_value = 0.0
        self.setMinimumHeight(RULER_HEIGHT)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.setMouseTracking(True)
        self.setToolTip("Knot ruler: drag a knot between its neighbours (Ctrl: round steps), double-click "
                        "to insert a knot (the shape is kept; on a knot: raise its multiplicity), "
                        "right-click a knot to remove it")

    def set_knots(self, knots: np.ndarray, domain: tuple[float, float], degree: int | None = None) -> None:
        """Show ``knots``; with ``degree``, repeated interior knots are labelled with the
        continuity left there (C^(p−s))."""
        self.knots = np.asarray(knots, float)
        self.domain = domain
        self.continuity = [] if degree is None else reduced_continuity(self.knots, degree, domain)
        self.update()

    # ------------------------------------------------------------------ geometry
    def _range(self) -> tuple[float, float]:
        lo, hi = float(self.knots.min()), float(self.knots.max())
        return (lo, hi) if hi > lo else (lo - 1, hi + 1)

    def x_of(self, value: Any) -> Any:
        """The pixel column of a knot value (or of an array of them)."""
        lo, hi = self._range()
        return MARGIN + (value - lo) / (hi - lo) * (self.width() - 2 * MARGIN)

    def value_of(self, x: float) -> float:
        lo, hi = self._range()
        return lo + (x - MARGIN) / max(self.width() - 2 * MARGIN, 1.0) * (hi - lo)

    def knot_at(self, x: float) -> list[int]:
        """Indices of the knots drawn at pixel column x (a stack when repeated)."""
        if self.knots.size == 0:
            return []
        xs = self.x_of(self.knots)
        nearest = int(np.argmin(np.abs(xs - x)))
        if abs(xs[nearest] - x) > HIT_PIXELS:
            return []
        return [int(i) for i in np.flatnonzero(self.knots == self.knots[nearest])]

    # ------------------------------------------------------------------ painting
    def paintEvent(self, event: QPaintEvent) -> None:  # type: ignore[override]
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        base = self.height() - 16.0
        painter.fillRect(self.rect(), QColor("#fafafa"))
        if self.knots.size == 0:
            return
        lo, hi = self.domain
        painter.fillRect(QRectF(QPointF(self.x_of(lo), base - 4), QPointF(self.x_of(hi), base + 4)),
                         QColor("#cfe3f7"))
        painter.setPen(QPen(QColor("#555555"), 1.5))
        painter.drawLine(QPointF(MARGIN, base), QPointF(self.width() - MARGIN, base))
        self._draw_stacks(painter, base)
        painter.setPen(QColor("#333333"))
        painter.drawText(QRectF(0, base + 2, self.width(), 14), Qt.AlignmentFlag.AlignLeft,
                         f" {self.knots[0]:g}")
        painter.drawText(QRectF(0, base + 2, self.width() - 2, 14), Qt.AlignmentFlag.AlignRight,
                         f"{self.knots[-1]:g} ")
        painter.setPen(QColor("#7a1f1f"))
        for value, s, k in self.continuity[:MAX_CONTINUITY_LABELS]:   # less smooth than the degree
            painter.drawText(QRectF(self.x_of(value) - 20, self.dot_y(base, min(s, MAX_LEVELS)) - 18, 40, 12),
                             Qt.AlignmentFlag.AlignCenter, continuity_text(k))
        if self._drag_value is not None:                  # the value of the knot being dragged
            painter.drawText(QRectF(self.x_of(self._drag_value) - 40, 0, 80, 14), Qt.AlignmentFlag.AlignCenter,
                             f"{self._drag_value:.4g}")

    @staticmethod
    def dot_y(base: float, level: int) -> float:
        """The centre of a stack's dot at ``level`` (0 on the axis)."""
        return base - LEVEL - LEVEL * level

    def _draw_stacks(self, painter: QPainter, base: float) -> None:
        """One dot per knot, repeated knots stacked upwards, at most ``MAX_LEVELS`` high with the
        multiplicity written beside a taller stack. Thousands of knots share a few hundred pixel
        columns, so the stacks are drawn per column (its highest multiplicity) and per level,
        each level of each colour in one ``drawPoints`` call."""
        columns, height, inside = knot_columns(self.knots, self.domain, self.x_of)
        for level in range(min(int(height.max(initial=0)), MAX_LEVELS)):
            y = self.dot_y(base, level)
            for colour, where in (("#1f4e79", inside), ("#9a9a9a", ~inside)):
                xs = columns[where & (height > level)]
                if xs.size:
                    painter.setPen(_dot_pen(colour))
                    painter.drawPoints(QPolygonF([QPointF(float(x), y) for x in xs]))
        painter.setPen(QColor("#1f4e79"))
        top = self.dot_y(base, MAX_LEVELS - 1)
        for x, m in zip(columns[height > MAX_LEVELS].tolist(), height[height > MAX_LEVELS].tolist()):
            right = x + 30 <= self.width()             # beside the stack, inwards at the right end
            box = QRectF(x + 6, top - 7, 26, 14) if right else QRectF(x - 32, top - 7, 26, 14)
            painter.drawText(box, Qt.AlignmentFlag.AlignVCenter | (
                Qt.AlignmentFlag.AlignLeft if right else Qt.AlignmentFlag.AlignRight), f"×{m}")
        if self._dragging is not None and 0 <= self._dragging < self.knots.size:
            i = self._dragging
            level = i - int(np.searchsorted(self.knots, self.knots[i], side="left"))
            painter.setPen(_dot_pen("#d62728"))
            painter.drawPoint(QPointF(self.x_of(float(self.knots[i])), self.dot_y(base, min(level, MAX_LEVELS - 1))))

    # ------------------------------------------------------------------ mouse
    def mousePressEvent(self, event: QMouseEvent) -> None:  # type: ignore[override]
        if event.button() != Qt.MouseButton.LeftButton:
            return
        self._stack = self.knot_at(event.position().x())
        if self._stack:
            self._press_value = float(self.knots[self._stack[0]])

    def mouseMoveEvent(self, event: QMouseEvent) -> None:  # type: ignore[override]
        if not self._stack:
            return
        value = self.value_of(event.position().x())
        if self._dragging is None:
            # from a stack of equal knots, the right-most moves right and the left-most left
            self._dragging = self._stack[-1] if value > self._press_value else self._stack[0]
        i = self._dragging
        if i == 0 or i == self.knots.size - 1:
            return
        if event.modifiers() & Qt.KeyboardModifier.ControlModifier:
            value = round_step(value, *self.domain)
        value = float(np.clip(value, self.knots[i - 1], self.knots[i + 1]))
        self._drag_value = value
        self.knot_dragging.emit(i, value)
        self.update()

    def mouseReleaseEvent(self, event: QMouseEvent) -> None:  # type: ignore[override]
        if self._dragging is not None:
            i = self._dragging
            self.knot_dropped.emit(i, self._press_value, float(self.knots[i]))
        self._dragging = None
        self._drag_value = None
        self._stack = []
        self.update()

    def insertion_value(self, x: float) -> float:
        """The knot a double-click at pixel ``x`` inserts: an existing knot within a few pixels
        (raising its multiplicity, as a teacher shows), else the value under the mouse."""
        if self.knots.size:
            xs = self.x_of(self.knots)
            nearest = int(np.argmin(np.abs(xs - x)))
            if abs(xs[nearest] - x) <= SNAP_PIXELS:
                return float(self.knots[nearest])
        return self.value_of(x)

    def mouseDoubleClickEvent(self, event: QMouseEvent) -> None:  # type: ignore[override]
        value = self.insertion_value(event.position().x())
        lo, hi = self.domain
        if lo < value < hi:
            self.insert_requested.emit(float(value))

    def contextMenuEvent(self, event) -> None:
        stack = self.knot_at(event.pos().x())
        if not stack:
            return
        menu = QMenu(self)
        action = menu.addAction(f"Remove knot {self.knots[stack[-1]]:g}")
        if menu.exec(event.globalPos()) is action:
            self.remove_requested.emit(stack[-1])
