"""The "Curve through points" dock: degree, parameterization, closed, approximation with N
control points (with its maximum residual), Create and Cancel. The panel only holds the
settings; the tool (:mod:`app.fit.fit_tool`) fits and draws."""
from __future__ import annotations

from PyQt6.QtCore import pyqtSignal
from PyQt6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSpinBox,
    QWidget,
)

from .fit_settings import MAX_DEGREE, FitSettings, usable_control_count, usable_degree

PARAMETERIZATION_NAMES = {"uniform": "Uniform", "chord_length": "Chord length", "centripetal": "Centripetal"}


#: the parameterisations in words (the dialogs never show raw identifiers)
PARAMETER_WORDS = {"uniform": "uniform", "chord_length": "chord-length", "centripetal": "centripetal"}


class FitPanel(QWidget):
    settings_changed = pyqtSignal(object, arguments=["settings"])   # a FitSettings
    create_requested = pyqtSignal(arguments=[])
    cancel_requested = pyqtSignal(arguments=[])

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.requested = FitSettings(n_control=None)
        self._requested_degree = self.requested.degree
        self._requested_control = 8
        self.degree = QSpinBox()
        self.degree.setRange(1, MAX_DEGREE)
        self.degree.setValue(self.requested.degree)
        self.parameterization = QComboBox()
        for key, name in PARAMETERIZATION_NAMES.items():
            self.parameterization.addItem(name, key)
        self.parameterization.setCurrentIndex(list(PARAMETERIZATION_NAMES).index(self.requested.parameterization))
        self.closed = QCheckBox("Closed")
        self.approximate = QCheckBox("Approximate with")
        self.control_count = QSpinBox()
        self.control_count.setRange(2, 1_000_000)
        self.control_count.setValue(self._requested_control)
        self.control_count.setSuffix(" control points")
        self.control_count.setEnabled(False)
        self.result = QLabel("Click in the view to place points (Backspace: remove the last)")
        self.result.setWordWrap(True)
        self.create_button = QPushButton("Create")
        self.cancel_button = QPushButton("Cancel")
        self._lay_out()
        self.degree.valueChanged.connect(self._degree_edited)
        self.parameterization.currentIndexChanged.connect(self._edited)
        self.closed.toggled.connect(self._edited)
        self.approximate.toggled.connect(self._edited)
        self.control_count.valueChanged.connect(self._control_count_edited)
        self.create_button.clicked.connect(self.create_requested)
        self.cancel_button.clicked.connect(self.cancel_requested)

    def _lay_out(self) -> None:
        form = QFormLayout(self)
        form.addRow("Degree", self.degree)
        form.addRow("Parameters", self.parameterization)
        form.addRow(self.closed)
        approximate = QHBoxLayout()
        approximate.addWidget(self.approximate)
        approximate.addWidget(self.control_count)
        form.addRow(approximate)
        form.addRow(self.result)
        buttons = QHBoxLayout()
        buttons.addWidget(self.create_button)
        buttons.addWidget(self.cancel_button)
        form.addRow(buttons)

    def _degree_edited(self, value: int) -> None:
        self._requested_degree = value
        self._edited()

    def _control_count_edited(self, value: int) -> None:
        self._requested_control = value
        self._edited()

    def _edited(self) -> None:
        """A user's change: remember what was asked for (a lowered degree comes back when the
        points allow it) and tell the tool."""
        approximating = self.approximate.isChecked()
        self.control_count.setEnabled(approximating)
        if approximating and self.closed.isChecked():   # approximation fits open curves: say so, do not
            self.closed.blockSignals(True)               # keep a hidden "closed" that returns later
            self.closed.setChecked(False)
            self.closed.blockSignals(False)
        self.closed.setEnabled(not approximating)
        self.requested = FitSettings(self._requested_degree, str(self.parameterization.currentData()),
                                     self.closed.isChecked(),
                                     self._requested_control if approximating else None)
        self.settings_changed.emit(self.requested)

    def show_point_count(self, count: int) -> None:
        """Limit the fields to what ``count`` points carry, keeping the requested values."""
        wanted = self.requested
        widgets = (self.degree, self.control_count)
        for widget in widgets:
            widget.blockSignals(True)
        # before there is a curve any degree may be chosen for it
        self.degree.setMaximum(MAX_DEGREE if count < 2 else min(MAX_DEGREE, count - 1))
        self.degree.setValue(wanted.degree if count < 2 else usable_degree(wanted, count))
        control = usable_control_count(FitSettings(wanted.degree, n_control=self._requested_control), count)
        self.control_count.setRange(usable_degree(wanted, count) + 1, max(count, 2))
        self.control_count.setValue(control or 2)
        for widget in widgets:
            widget.blockSignals(False)

    def show_result(self, text: str) -> None:
        self.result.setText(text)

    def settings(self) -> FitSettings:
        return self.requested

    def describe(self, count: int | None = None) -> str:
        """The settings in words, for a fit that does not show the dock (Fit Points from File);
        with the file's point ``count``, what will be made of them, and what of the request
        those points cannot carry (a degree above count - 1, more control points than points)."""
        s = self.requested
        words = PARAMETER_WORDS.get(s.parameterization, s.parameterization.replace("_", "-"))
        shape = "closed" if s.closed else "open"
        if count is None:
            how = f"approximating with {s.n_control} control points" if s.n_control else "through every point"
            return f"degree {s.degree}, {words} parameters, {shape}, {how}"
        degree = usable_degree(s, count)
        control = usable_control_count(s, count)
        notes = []
        if degree != s.degree:
            notes.append(f"degree {s.degree} asked: {count} points carry at most degree {count - 1}")
        if control is not None and control < count:
            how = f"approximating with {control} control points"
            if control != s.n_control:
                notes.append(f"{s.n_control} control points asked: degree {degree} needs at least {degree + 1}")
        else:
            how = "through every point"
            if s.n_control is not None:
                notes.append(f"{s.n_control} control points asked: {count} points allow at most {count}, "
                             "which interpolates")
        told = f" ({'; '.join(notes)})" if notes else ""
        return f"degree {degree}, {words} parameters, {shape}, {how}{told}"
