"""The options of a modelling dialog, declared as data: a number, a vector ("0, 0, 1"), a whole
number, a choice or a flag. Numbers are typed as text and parsed by the core's safe arithmetic
(``2*pi``, ``1/3``); a field that cannot be read raises a :class:`FieldError` naming it."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from PyQt6.QtWidgets import QCheckBox, QComboBox, QLineEdit, QSpinBox, QWidget

from core import SplineError, parse_number


class FieldError(SplineError):
    """An option's text is not a value of its kind."""


@dataclass(frozen=True)
class Field:
    """One option: ``key`` (its value's name and the widget's object name), the ``label`` a
    person reads, its ``default`` (whose type gives the kind: a float a number, a tuple a vector,
    an int an integer in [``low``, ``high``], a bool a flag, a str one of ``choices``)."""

    key: str
    label: str
    default: Any
    tip: str
    choices: tuple[str, ...] = ()
    low: int = 0
    high: int = 99

    @property
    def kind(self) -> str:
        if isinstance(self.default, bool):
            return "flag"
        if isinstance(self.default, str):
            return "choice"
        if isinstance(self.default, int):
            return "integer"
        return "vector" if isinstance(self.default, (tuple, list)) else "number"


def format_value(value: Any) -> str:
    if isinstance(value, (tuple, list, np.ndarray)):
        return ", ".join(format_value(v) for v in value)
    return repr(float(value)).removesuffix(".0") if float(value) == int(float(value)) else repr(float(value))


def choice_words(choice: str) -> str:
    """A choice as a person reads it: ``rotation_minimizing`` -> "rotation minimizing",
    ``chord_length`` -> "chord length" (a dialog never shows a raw identifier)."""
    return choice.replace("_", " ")


def make_widget(field: Field) -> QWidget:
    widget: QWidget
    if field.kind == "integer":
        spin = QSpinBox()
        spin.setRange(field.low, field.high)
        spin.setValue(int(field.default))
        widget = spin
    elif field.kind == "choice":
        combo = QComboBox()
        for choice in field.choices:                 # words shown, the identifier kept as the item's data
            combo.addItem(choice_words(choice), choice)
        combo.setCurrentIndex(max(0, combo.findData(str(field.default))))
        widget = combo
    elif field.kind == "flag":
        box = QCheckBox()
        box.setChecked(bool(field.default))
        widget = box
    else:
        widget = QLineEdit(format_value(field.default))
    widget.setObjectName(field.key)
    widget.setToolTip(field.tip)
    return widget


def read(field: Field, widget: QWidget) -> Any:
    """The value the widget holds, or :class:`FieldError` naming the field."""
    if isinstance(widget, QSpinBox):
        return int(widget.value())
    if isinstance(widget, QComboBox):
        data = widget.currentData()
        return data if isinstance(data, str) else widget.currentText()
    if isinstance(widget, QCheckBox):
        return widget.isChecked()
    assert isinstance(widget, QLineEdit)
    text = widget.text().strip()
    if field.kind == "number":
        return _number(field, text)
    parts = [p for p in text.replace(";", ",").replace(",", " ").split()]
    if len(parts) not in (2, 3):
        raise FieldError(f"{field.label}: type two or three numbers such as 0, 0, 1; got '{text}'")
    values = [_number(field, p) for p in parts]
    return np.array(values + [0.0] * (3 - len(values)))


def _number(field: Field, text: str) -> float:
    try:
        value = float(parse_number(text))
    except SplineError:
        raise FieldError(f"{field.label}: '{text}' is not a number") from None
    if not np.isfinite(value):
        raise FieldError(f"{field.label}: must be finite, got '{text}'")
    return value


def changed_signal(widget: QWidget) -> Any:
    """The signal a widget emits when a person changes it."""
    if isinstance(widget, QSpinBox):
        return widget.valueChanged
    if isinstance(widget, QComboBox):
        return widget.currentTextChanged
    if isinstance(widget, QCheckBox):
        return widget.toggled
    assert isinstance(widget, QLineEdit)
    return widget.textChanged
