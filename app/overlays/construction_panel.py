"""The "Construction at t" panel: a parameter slider with Play (a QTimer stepping it), the
parameter's value, and the curvature comb's scale and density; plus the checkable actions that
switch the overlays on and off (for the View menu)."""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import Qt, QTimer
from PyQt6.QtGui import QAction
from PyQt6.QtWidgets import (
    QDoubleSpinBox,
    QFormLayout,
    QFrame,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QScrollArea,
    QSizePolicy,
    QSlider,
    QSpinBox,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from app.panels.signals import signals_blocked

from .blending_panel import BlendingMatrixView

SLIDER_STEPS = 1000      # slider positions over the domain
PLAY_INTERVAL_MS = 30    # one Play step per timer tick (about 33 frames a second)
PLAY_STEP = 4            # slider positions per tick: the whole domain in about 7.5 s
#: the widest texts the value label shows (``t`` in ``.4g``: at most a sign, four digits and a
#: three-digit exponent); the label is that wide whatever it shows, so the slider never moves
WIDEST_VALUES = ("t = -8.888e-308", "t = -0.0008888", "0.888 of the domain")


def overlay_actions(overlays: Any, parent: Any) -> dict[str, QAction]:
    """Checkable actions "Construction at t", "Curvature comb", "Strong convex hull", "Knots and
    continuity", "Local support", "Rational view (homogeneous)" that switch the overlays
    (``install_overlays``'s result) on and off."""
    actions = {}
    for key, text, overlay in (("construction", "Construction at t", overlays.construction),
                               ("comb", "Curvature comb", overlays.comb),
                               ("strong_hull", "Strong convex hull", overlays.strong_hull),
                               ("knot_labels", "Knots and continuity", overlays.knot_labels),
                               ("local_support", "Local support", overlays.local_support),
                               ("rational_view", "Rational view (homogeneous)", overlays.rational_view)):
        action = QAction(text, parent)
        action.setCheckable(True)
        action.setChecked(overlay.enabled)
        action.toggled.connect(overlay.set_enabled)
        actions[key] = action
    return actions


class ConstructionPanel(QWidget):
    """Controls of the construction (``overlays.construction``) and the comb (``overlays.comb``);
    ``show_action`` (optional) is the construction's toggle, shown as a button here too."""

    def __init__(self, overlays: Any, show_action: QAction | None = None, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.construction, self.comb = overlays.construction, overlays.comb
        self.slider = QSlider(Qt.Orientation.Horizontal)
        self.slider.setRange(0, SLIDER_STEPS)
        self.slider.setToolTip("The parameter t of the construction, over the curve's domain")
        self.value_label = QLabel()
        metrics = self.value_label.fontMetrics()
        self.value_label.setFixedWidth(max(metrics.horizontalAdvance(t) for t in WIDEST_VALUES) + 4)
        self.value_label.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        self.play_button = QPushButton("Play")
        self.play_button.setCheckable(True)
        self.timer = QTimer(self)
        self.timer.setInterval(PLAY_INTERVAL_MS)
        self.scale = QDoubleSpinBox()
        self.scale.setDecimals(4)
        self.scale.setRange(1e-4, 1e6)
        self.scale.setValue(self.comb.scale)
        self.scale.setToolTip("Comb: tooth length = scale × curvature")
        self.density = QSpinBox()
        self.density.setRange(1, 256)
        self.density.setValue(self.comb.density)
        self.density.setToolTip("Comb: teeth per knot span")
        fit = QPushButton("Fit")
        fit.setToolTip("Scale the comb so its longest tooth is a fifth of the curve's size")
        self.blending = BlendingMatrixView(self.construction)
        self.room: Any = None                   # the dock's DockRoom, once placed in a window
        self._layout(show_action, fit)
        self.slider.valueChanged.connect(self._slider_moved)
        self.play_button.toggled.connect(self.set_playing)
        self.timer.timeout.connect(self._step)
        self.scale.valueChanged.connect(self.comb.set_scale)
        self.density.valueChanged.connect(self.comb.set_density)
        fit.clicked.connect(self.comb.fit_scale)
        self.comb.scale_changed.connect(self._show_scale)
        self.construction.parameter_changed.connect(self._show_fraction)
        self._show_fraction(self.construction.fraction)

    def _layout(self, show_action: QAction | None, fit: QPushButton) -> None:
        """Buttons, then the slider beside its fixed-width value, the comb's fields and the
        blending text, all in a scroll area: at the default window the dock is short, and a
        squashed field or a cut matrix is worse than a scroll bar."""
        buttons = QHBoxLayout()
        if show_action is not None:
            toggle = QToolButton()
            toggle.setDefaultAction(show_action)
            buttons.addWidget(toggle)
        buttons.addStretch(1)
        buttons.addWidget(self.play_button)
        row = QHBoxLayout()
        row.addWidget(self.slider, 1)
        row.addWidget(self.value_label)
        comb = QHBoxLayout()
        comb.addWidget(self.scale, 1)
        comb.addWidget(fit)
        form = QFormLayout()
        form.setFieldGrowthPolicy(QFormLayout.FieldGrowthPolicy.AllNonFixedFieldsGrow)
        form.addRow("Comb scale", comb)
        form.addRow("Comb teeth per span", self.density)
        self.blending.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Minimum)
        content = QWidget()
        inner = QVBoxLayout(content)
        inner.addLayout(buttons)
        inner.addLayout(row)
        inner.addLayout(form)
        inner.addWidget(self.blending)
        inner.addStretch(1)
        self.scroller = QScrollArea()
        self.scroller.setWidget(content)
        self.scroller.setWidgetResizable(True)
        self.scroller.setFrameShape(QFrame.Shape.NoFrame)
        self.scroller.setHorizontalScrollBarPolicy(Qt.ScrollBarPolicy.ScrollBarAlwaysOff)   # the text wraps
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(self.scroller)

    def set_playing(self, on: bool) -> None:
        with signals_blocked(self.play_button):
            self.play_button.setChecked(on)
        self.play_button.setText("Pause" if on else "Play")
        if on:
            self.timer.start()
        else:
            self.timer.stop()

    def _step(self) -> None:
        self.slider.setValue((self.slider.value() + PLAY_STEP) % (SLIDER_STEPS + 1))

    def _slider_moved(self, position: int) -> None:
        self.construction.set_fraction(position / SLIDER_STEPS)

    def _show_fraction(self, fraction: float) -> None:
        with signals_blocked(self.slider):
            self.slider.setValue(int(round(fraction * SLIDER_STEPS)))
        obj = self.construction.curve_object()
        if obj is None:
            self.value_label.setText(f"{fraction:.3f} of the domain")
        else:
            self.value_label.setText(f"t = {self.construction.parameter(obj.curve):.4g}")

    def _show_scale(self, scale: float) -> None:
        with signals_blocked(self.scale):
            self.scale.setValue(scale)
