"""Weight of the selected point: a spin box and a logarithmic slider (weights > 0)."""
from __future__ import annotations

import math

from PyQt6.QtCore import QSize, Qt, pyqtSignal
from PyQt6.QtWidgets import QAbstractSpinBox, QHBoxLayout, QSlider, QStyle, QStyleOptionSpinBox, QWidget

from .number_field import ExactSpinBox
from .signals import signals_blocked

LOG_RANGE = 3.0      # the slider spans 10^-3 .. 10^3
WEIGHT_RANGE = (1e-8, 1e8)   # the spin box: the weights the engine evaluates exactly
STEPS = 100          # slider steps per decade
#: the widest weights the field shows in full: a weight is shown in the shortest text that reads
#: back exactly, up to 17 significant digits (1.1^5 = 1.6105100000000006 after five Shift+wheel
#: notches), across the slider's range and beyond
WIDEST_WEIGHTS = ("0.70710678118654757", "0.0012345678901234567", "1.6105100000000006", "12345678.901234567")


def width_for(spin: QAbstractSpinBox, texts: tuple[str, ...]) -> int:
    """The width at which ``spin`` shows each of ``texts`` whole (its frame and arrows added by
    the style, as Qt's own size hint does for the range's ends)."""
    metrics = spin.fontMetrics()
    text = max(metrics.horizontalAdvance(t + " ") for t in texts) + 2     # Qt adds a space and the cursor
    option = QStyleOptionSpinBox()
    spin.initStyleOption(option)
    style = spin.style()
    assert style is not None
    return style.sizeFromContents(QStyle.ContentsType.CT_SpinBox, option,
                                  QSize(text, spin.sizeHint().height()), spin).width()


class WeightEditor(QWidget):
    """``weight_changed(value, gesture)``: ``gesture`` is a token shared by the events of one
    slider drag, so that they merge into one undo step."""

    weight_changed = pyqtSignal(float, int, arguments=["weight", "gesture"])

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.spin = ExactSpinBox()
        self.spin.setRange(*WEIGHT_RANGE)
        self.spin.range_note = ": a weight must be > 0 (and at most 1e8)"
        self.spin.setSingleStep(0.1)
        self.spin.setToolTip("Weight of the selected control point (> 0); Shift+wheel over a point in the view")
        self.spin.setMinimumWidth(width_for(self.spin, WIDEST_WEIGHTS))
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(int(-LOG_RANGE * STEPS), int(LOG_RANGE * STEPS))
        self.slider.setToolTip("Weight on a logarithmic scale, 0.001 to 1000")
        layout = QHBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.spin)
        layout.addWidget(self.slider, 1)
        self._gesture = 0
        self.spin.valueChanged.connect(self._spin_changed)
        self.slider.valueChanged.connect(self._slider_changed)
        self.slider.sliderPressed.connect(self._new_gesture)
        self.spin.editingFinished.connect(self._new_gesture)

    def _new_gesture(self) -> None:
        self._gesture += 1

    def set_weight(self, weight: float | None) -> None:
        self.setEnabled(weight is not None)
        value = 1.0 if weight is None else weight
        with signals_blocked(self.spin), signals_blocked(self.slider):
            self.spin.setValue(value)
            self.slider.setValue(int(round(math.log10(value) * STEPS)))

    def _spin_changed(self, value: float) -> None:
        with signals_blocked(self.slider):
            self.slider.setValue(int(round(math.log10(max(value, 1e-3)) * STEPS)))
        self.weight_changed.emit(float(value), self._gesture)

    def _slider_changed(self, position: int) -> None:
        value = 10.0 ** (position / STEPS)
        with signals_blocked(self.spin):
            self.spin.setValue(value)
        self.weight_changed.emit(float(value), self._gesture)
