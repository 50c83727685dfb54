"""The Transform dock: Move, Rotate, Scale and Mirror with typed values, about a pivot.

Every number field takes arithmetic through :func:`core.arithmetic.parse_number` (``2*3``,
``sqrt(2)``, ``pi/4``; never ``eval``) and a relative value (``+0.5``, ``*2``) counts from the
value the field held before. A field that cannot be read, or a map that cannot be made (a zero
scale, a mirror normal of zero length), puts its reason in red beside the form, names the field,
and changes nothing.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np
from PyQt6.QtCore import pyqtSignal
from PyQt6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QStackedWidget,
    QVBoxLayout,
    QWidget,
)

from core.arithmetic import parse_number
from core.errors import SplineError
from core.transforms import TransformError, mirror_matrix, rotation_matrix, scale_matrix, translation_matrix

MODES = ("Move", "Rotate", "Scale", "Mirror")
PIVOTS = ("Selection centre", "Origin", "Point")
ERROR_STYLE = "border: 1px solid #c0392b;"


class FieldError(SplineError):
    """A number field that does not hold a number (its name leads the message)."""

    def __init__(self, field: "NumberField", message: str) -> None:
        super().__init__(f"{field.label}: {message}")
        self.field = field


class NumberField(QLineEdit):
    """A line edit read as arithmetic; a relative entry counts from the last value read."""

    def __init__(self, label: str, value: float) -> None:
        super().__init__(_text(value))
        self.label, self.value = label, float(value)
        self.setObjectName(label)
        self.setToolTip(f"{label}: a number or arithmetic (2*3, sqrt(2), pi/4); +0.5 adds to the last value")

    def read(self) -> float:
        try:
            value = parse_number(self.text(), current=self.value)
        except SplineError as exc:
            raise FieldError(self, str(exc)) from None
        return value

    def accept(self, value: float) -> None:
        """The value read is now the field's (a relative entry counts from it next time)."""
        self.value = value
        self.setText(_text(value))
        self.setStyleSheet("")


def _text(value: float) -> str:
    return np.format_float_positional(float(value), trim="-")


@dataclass
class Request:
    """What Apply asks for: the 4 x 4 matrix and the undo text."""

    matrix: np.ndarray
    text: str


class TransformPanel(QWidget):
    """The dock's widget. ``centre()`` gives the selection centre for the pivot; ``applied``
    carries each request the window should apply (the feature connects it)."""

    applied = pyqtSignal(object, arguments=["request"])   # a Request

    def __init__(self, centre: Callable[[], np.ndarray]) -> None:
        super().__init__()
        self.centre = centre
        self.mode = QComboBox()
        self.mode.addItems(MODES)
        self.mode.setToolTip("Which transform Apply makes")
        self.pages = QStackedWidget()
        self.fields: dict[str, NumberField] = {}
        self.defaults: dict[str, dict[str, float]] = {}
        self._page("Move", [("dx", 0.0), ("dy", 0.0), ("dz", 0.0)])
        self._page("Rotate", [("axis x", 0.0), ("axis y", 0.0), ("axis z", 1.0), ("angle°", 90.0)])
        scale = self._page("Scale", [("factor", 2.0), ("sx", 1.0), ("sy", 1.0), ("sz", 1.0)])
        self.uniform = QCheckBox("Uniform")
        self.uniform.setChecked(True)
        self.uniform.setToolTip("Scale every axis by one factor (off: sx, sy, sz)")
        scale.addRow(self.uniform)
        self._page("Mirror", [("normal x", 1.0), ("normal y", 0.0), ("normal z", 0.0)])
        self.pivot = QComboBox()
        self.pivot.addItems(PIVOTS)
        self.pivot.setToolTip("The point the rotation, scale or mirror plane passes through")
        pivot_row = QHBoxLayout()
        for name in ("pivot x", "pivot y", "pivot z"):
            field = self.fields[name] = NumberField(name, 0.0)
            pivot_row.addWidget(field)
        self.apply_button = QPushButton("Apply")
        self.apply_button.setToolTip("Apply the transform to the selected objects or points (one undo step); "
                                     "the button says what it will do, with every value the fields hold")
        self.reset_button = QPushButton("Reset")
        self.reset_button.setToolTip("Put this transform's fields back to their starting values "
                                     "(Move: 0, 0, 0)")
        self.error = QLabel("")
        self.error.setObjectName("transform-error")
        self.error.setStyleSheet("color: #c0392b;")
        self.error.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.addWidget(self.mode)
        layout.addWidget(self.pages)
        form = QFormLayout()
        form.addRow("Pivot", self.pivot)
        form.addRow(pivot_row)
        layout.addLayout(form)
        buttons = QHBoxLayout()
        buttons.addWidget(self.apply_button, 1)
        buttons.addWidget(self.reset_button)
        layout.addLayout(buttons)
        layout.addWidget(self.error)
        layout.addStretch(1)
        self.mode.currentIndexChanged.connect(self.pages.setCurrentIndex)
        self.pivot.currentIndexChanged.connect(self._pivot_changed)
        self.apply_button.clicked.connect(self.apply)
        self.reset_button.clicked.connect(self.reset_fields)
        for field in self.fields.values():
            field.returnPressed.connect(self.apply)
            field.textChanged.connect(self._show_what_apply_does)
        self.mode.currentIndexChanged.connect(self._show_what_apply_does)
        self.pivot.currentIndexChanged.connect(self._show_what_apply_does)
        self.uniform.toggled.connect(self._show_what_apply_does)
        self._pivot_changed()
        self._show_what_apply_does()

    def _page(self, mode: str, names: list[tuple[str, float]]) -> QFormLayout:
        page = QWidget()
        form = QFormLayout(page)
        self.defaults[mode] = dict(names)
        for name, value in names:
            field = self.fields[name] = NumberField(name, value)
            form.addRow(name, field)
        self.pages.addWidget(page)
        return form

    # ------------------------------------------------------------------ use
    def show_mode(self, mode: str) -> None:
        """Switch to ``mode`` and put the keyboard in its first field, text selected."""
        self.mode.setCurrentIndex(MODES.index(mode))
        self.show_centre()
        first = {"Move": "dx", "Rotate": "angle°", "Scale": "factor", "Mirror": "normal x"}[mode]
        field = self.fields[first]
        field.setFocus()
        field.selectAll()

    def reset_fields(self) -> None:
        """The current transform's fields back to their starting values."""
        for name, value in self.defaults[MODES[self.mode.currentIndex()]].items():
            self.fields[name].accept(value)
        self.error.setText("")

    def _show_what_apply_does(self, *_: object) -> None:
        """The Apply button names the transform the fields ask for now ("Apply: Move by (0.5,
        3, 1.5)"), so a value kept from an earlier transform is in sight before it is applied."""
        try:
            request, _read = self.request()
        except SplineError:
            self.apply_button.setText("Apply")
            return
        self.apply_button.setText(f"Apply: {request.text}")

    def _pivot_changed(self) -> None:
        typed = self.pivot.currentText() == "Point"
        for name in ("pivot x", "pivot y", "pivot z"):
            self.fields[name].setEnabled(typed)
        self.show_centre()

    def show_centre(self) -> None:
        """With the selection centre as pivot, its greyed fields show where that centre is now
        (they showed 0, 0, 0); switching to "Point" starts from it."""
        if self.pivot.currentText() != "Selection centre":
            return
        centre = np.asarray(self.centre(), float)
        for name, value in zip(("pivot x", "pivot y", "pivot z"), centre):
            field = self.fields[name]
            field.blockSignals(True)
            field.accept(float(value))
            field.blockSignals(False)

    def pivot_point(self) -> np.ndarray:
        choice = self.pivot.currentText()
        if choice == "Origin":
            return np.zeros(3)
        if choice == "Selection centre":
            return np.asarray(self.centre(), float)
        return np.array([self.fields[n].read() for n in ("pivot x", "pivot y", "pivot z")])

    def request(self) -> tuple[Request, list[tuple[NumberField, float]]]:
        """The request the fields ask for, and the values read (kept when it is applied)."""
        mode = MODES[self.mode.currentIndex()]
        read: list[tuple[NumberField, float]] = []

        def value(name: str) -> float:
            field = self.fields[name]
            v = field.read()
            read.append((field, v))
            return v

        def vec(*names: str) -> np.ndarray:
            return np.array([value(n) for n in names])

        pivot = self.pivot_point()
        if mode == "Move":
            offset = vec("dx", "dy", "dz")
            return Request(translation_matrix(offset), f"Move by {_vec_text(offset)}"), read
        if mode == "Rotate":
            axis, degrees = vec("axis x", "axis y", "axis z"), value("angle°")
            self._guard(self.fields["axis x"], lambda: rotation_matrix(axis, np.radians(degrees), pivot))
            return Request(rotation_matrix(axis, np.radians(degrees), pivot), f"Rotate by {degrees:g}°"), read
        if mode == "Scale":
            if self.uniform.isChecked():
                factors = np.full(3, value("factor"))
                text = f"Scale by {factors[0]:g}"
                field = self.fields["factor"]
            else:
                factors = vec("sx", "sy", "sz")
                text = f"Scale by {_vec_text(factors)}"
                zero = np.flatnonzero(factors == 0)
                field = self.fields[("sx", "sy", "sz")[int(zero[0])]] if len(zero) else self.fields["sx"]
            self._guard(field, lambda: scale_matrix(factors, pivot))
            return Request(scale_matrix(factors, pivot), text), read
        normal = vec("normal x", "normal y", "normal z")
        self._guard(self.fields["normal x"], lambda: mirror_matrix(pivot, normal))
        return Request(mirror_matrix(pivot, normal), f"Mirror in the plane with normal {_vec_text(normal)}"), read

    @staticmethod
    def _guard(field: NumberField, make: Callable[[], np.ndarray]) -> None:
        try:
            make()
        except TransformError as exc:
            raise FieldError(field, str(exc)) from None

    def apply(self) -> None:
        """Read the fields and emit the request; a bad field shows why and nothing is emitted."""
        for field in self.fields.values():
            field.setStyleSheet("")
        try:
            request, read = self.request()
        except FieldError as exc:
            self.error.setText(str(exc))
            exc.field.setStyleSheet(ERROR_STYLE)
            exc.field.setFocus()
            return
        self.error.setText("")
        for field, v in read:
            field.accept(v)
        self.applied.emit(request)


def _vec_text(v: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:g}" for x in v) + ")"
