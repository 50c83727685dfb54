"""Numeric fields that never change a value the user did not change.

* :func:`format_number` writes the shortest text that reads back as the same float, so
  showing a value and pressing Enter is a no-op (a weight of 0.7071067811865476 stays exact).
* :class:`ExactSpinBox` / :class:`IntSpinBox` apply a typed value once, when editing finishes
  (Enter or focus out), not on every keystroke; arrows and the wheel step as usual, and the
  wheel only reaches a field that has the keyboard focus, so scrolling a panel changes nothing.
* A value :class:`ExactSpinBox` cannot take (text that is no number, a number outside its
  range) is *refused*, Blender and Rhino style: the field keeps the typed text so it can be
  corrected, is tinted red (``refusal`` holds the reason, ``refused`` says it to the panel), and
  the value stays what it was. Escape puts the value's text back; a valid value commits.
* :class:`ExactNumberDelegate` gives table cells the same rule: a short display (``.6g``), an
  editor holding the exact value, and no edit at all when the typed value equals the old one.
"""
from __future__ import annotations

import math

import numpy as np
from PyQt6.QtCore import QAbstractItemModel, QLocale, QModelIndex, QObject, Qt, pyqtSignal
from PyQt6.QtGui import QValidator, QWheelEvent
from PyQt6.QtWidgets import (
    QDoubleSpinBox,
    QLineEdit,
    QSpinBox,
    QStyledItemDelegate,
    QStyleOptionViewItem,
    QWidget,
)

from core.arithmetic import parse_number as arithmetic

from .refusing_field import RefusingField

#: Qt's largest number of decimals (DBL_MAX_10_EXP + DBL_DIG): QDoubleSpinBox rounds every
#: value to its decimals, so anything smaller would round the user's values
MAX_DECIMALS = 323
VALUE_ROLE = Qt.ItemDataRole.UserRole


def format_number(value: float) -> str:
    """Shortest text that parses back to exactly ``value`` (positional for everyday magnitudes)."""
    value = float(value)
    if not math.isfinite(value):
        return ""
    if value == 0 or 1e-4 <= abs(value) < 1e12:
        return np.format_float_positional(value, trim="-")
    return repr(value)


def bound_text(value: float) -> str:
    """A field's bound as a person writes it: ``1e-8``, ``1e8``, ``0.5`` (no ``1e-08`` or ``100000000``)."""
    value = float(value)
    if value == 0 or 1e-3 <= abs(value) < 1e5:
        return format_number(value)
    mantissa, exponent = f"{value:.15e}".split("e")
    mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}e{int(exponent)}"


def parse_number(text: str) -> float | None:
    """The float a user typed (``,`` accepted as the decimal mark), or the value of simple
    arithmetic (``2*3``, ``1/3``, ``sqrt(2)``, ``pi``: :func:`core.arithmetic.parse_number`,
    never ``eval``); None when it is neither."""
    body = text.strip()
    try:
        value = float(body.replace(",", "."))
    except ValueError:
        try:
            value = arithmetic(body)
        except ValueError:
            return None
    return value if math.isfinite(value) else None


def why_not_a_number(text: str) -> str:
    """Why ``text`` is refused, in a person's words ("'2*' is not a number: ...")."""
    try:
        arithmetic(text.strip())
    except ValueError as exc:
        return f"'{text.strip()}' is not a number: {exc}"
    return f"'{text.strip()}' is not a finite number"


def _wheel_only_with_focus(widget: QWidget, event: QWheelEvent) -> bool:
    """True when the wheel event is for the widget (it has the focus); else it goes to the panel."""
    if widget.hasFocus():
        return True
    event.ignore()
    return False


class ExactSpinBox(RefusingField, QDoubleSpinBox):
    """A double spin box that keeps full precision and commits on Enter / focus out. It takes
    arithmetic (``1/3``). A value it cannot take is refused: the typed text stays (tinted, the
    reason in ``refusal`` and said through ``refused``) and the value does not change; Escape
    puts the value's text back and says ``refused("")``, as does any later value."""

    #: the reason a typed value was refused (not a number, outside the range); "" once it is over
    refused = pyqtSignal(str, arguments=["reason"])

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setDecimals(MAX_DECIMALS)
        self.setKeyboardTracking(False)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.setLocale(QLocale.c())
        self.start_refusing()

    def textFromValue(self, value: float) -> str:
        return format_number(value)

    def valueFromText(self, text: str | None) -> float:
        value = parse_number(self._strip(text or ""))
        return self.value() if value is None else value

    def validate(self, text: str | None, pos: int) -> tuple[QValidator.State, str, int]:
        if self.why_refused(text or "") == "":
            return QValidator.State.Acceptable, text or "", pos
        return QValidator.State.Intermediate, text or "", pos      # still typing, or refused at the end

    def why_refused(self, text: str) -> str:
        """Why the field cannot take ``text`` (in a person's words), "" when it can."""
        body = self._strip(text)
        value = parse_number(body)
        if value is None:
            return why_not_a_number(body)
        if not self.minimum() <= value <= self.maximum():
            return (f"{format_number(value)} is outside {bound_text(self.minimum())} .. "
                    f"{bound_text(self.maximum())}{self.range_note}")
        return ""

    #: words after a range refusal ("; a weight must be > 0")
    range_note = ""

    def _strip(self, text: str) -> str:
        body = text.strip()
        if self.suffix() and body.endswith(self.suffix()):
            body = body[: -len(self.suffix())]
        return body.strip()

    def wheelEvent(self, event: QWheelEvent | None) -> None:
        if event is not None and _wheel_only_with_focus(self, event):
            super().wheelEvent(event)


class IntSpinBox(RefusingField, QSpinBox):
    """An integer spin box that commits on Enter / focus out and takes the wheel only with focus.
    Any text may be typed; a value outside the range, or not a whole number, is refused as in
    :class:`ExactSpinBox` (Qt swallowed the key instead: "11" typed into 1 .. 10 gave 1)."""

    refused = pyqtSignal(str, arguments=["reason"])

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setKeyboardTracking(False)
        self.setFocusPolicy(Qt.FocusPolicy.StrongFocus)
        self.start_refusing()

    def validate(self, text: str | None, pos: int) -> tuple[QValidator.State, str, int]:
        if self.why_refused(text or "") == "":
            return QValidator.State.Acceptable, text or "", pos
        return QValidator.State.Intermediate, text or "", pos

    def valueFromText(self, text: str | None) -> int:
        value = parse_number((text or "").strip())
        return self.value() if value is None or value != int(value) else int(value)

    def why_refused(self, text: str) -> str:
        body = text.strip()
        value = parse_number(body)
        if value is None:
            return why_not_a_number(body)
        if value != int(value):
            return f"'{body}' is not a whole number"
        if not self.minimum() <= value <= self.maximum():
            return f"{format_number(value)} is outside {self.minimum()} .. {self.maximum()}"
        return ""

    def wheelEvent(self, event: QWheelEvent | None) -> None:
        if event is not None and _wheel_only_with_focus(self, event):
            super().wheelEvent(event)


class ExactNumberDelegate(QStyledItemDelegate):
    """Table cells holding floats: the exact value lives in ``VALUE_ROLE``; the cell shows it
    short, the editor shows it exactly, and committing an unchanged value changes nothing."""

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)

    def createEditor(self, parent: QWidget | None, option: QStyleOptionViewItem,
                     index: QModelIndex) -> QWidget | None:
        editor = QLineEdit(parent)
        editor.setFrame(False)
        return editor

    def setEditorData(self, editor: QWidget | None, index: QModelIndex) -> None:
        value = index.data(VALUE_ROLE)
        if isinstance(editor, QLineEdit):
            exact = isinstance(value, float) and math.isfinite(value)
            editor.setText(format_number(value) if exact else str(index.data() or ""))
            editor.selectAll()

    def setModelData(self, editor: QWidget | None, model: QAbstractItemModel | None,
                     index: QModelIndex) -> None:
        if not isinstance(editor, QLineEdit) or model is None:
            return
        text = editor.text()
        old = index.data(VALUE_ROLE)
        typed = parse_number(text)
        if typed is not None and isinstance(old, float) and typed == old:
            return                                   # same value: no edit, no command
        model.setData(index, text, Qt.ItemDataRole.EditRole)
