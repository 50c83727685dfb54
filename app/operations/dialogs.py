"""The small questions of the operations: a knot value and its multiplicity, a parameter, an item
from a list, a number. Values are typed as text and kept exactly (``repr`` of the float, no
rounding to a spin box's decimals); arithmetic is accepted (``1/3``) where the core parser is."""
from __future__ import annotations

from PyQt6.QtWidgets import (
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QInputDialog,
    QLabel,
    QLineEdit,
    QWidget,
)

from app.panels.number_field import IntSpinBox, format_number, parse_number, why_not_a_number
from core.geometry.direction import Direction


class ValueDialog(QDialog):
    """A typed value inside [low, high] (exact), optionally with a multiplicity; OK stays
    disabled, with the reason shown, while the text is not such a value."""

    def __init__(self, parent: QWidget | None, title: str, label: str, value: float, low: float, high: float,
                 max_times: int = 0) -> None:
        super().__init__(parent)
        self.setWindowTitle(title)
        self.low, self.high = low, high
        self.field = QLineEdit(format_number(value))
        self.field.setObjectName("value")
        self.field.setToolTip(f"A number in [{low:g}, {high:g}]; arithmetic such as 1/3 is accepted")
        self.times = IntSpinBox()
        self.times.setObjectName("multiplicity")
        self.times.setRange(1, max(1, max_times))
        self.times.setToolTip("How many times the knot is inserted (its multiplicity grows by this much)")
        self.reason = QLabel("")
        self.reason.setStyleSheet("color: #b00020")
        self.reason.setWordWrap(True)
        form = QFormLayout(self)
        form.addRow(label, self.field)
        if max_times:
            form.addRow("Multiplicity", self.times)
        form.addRow(self.reason)
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        self.buttons.accepted.connect(self.accept)
        self.buttons.rejected.connect(self.reject)
        form.addRow(self.buttons)
        self.field.textChanged.connect(self._check)
        self._check()

    def value(self) -> float | None:
        number = parse_number(self.field.text())
        if number is None or not self.low <= number <= self.high:
            return None
        return number

    def _check(self) -> None:
        number = parse_number(self.field.text())
        if number is None:
            reason = why_not_a_number(self.field.text())
        elif not self.low <= number <= self.high:
            reason = f"{number:g} is outside [{self.low:g}, {self.high:g}]"
        else:
            reason = ""
        self.reason.setText(reason)
        ok = self.buttons.button(QDialogButtonBox.StandardButton.Ok)
        assert ok is not None
        ok.setEnabled(not reason)


def ask_knot(parent: QWidget | None, title: str, direction: Direction, value: float | None = None
             ) -> tuple[float, int] | None:
    """A knot value in the domain and how many times to insert it (up to the degree)."""
    low, high = direction.domain
    dialog = ValueDialog(parent, title, f"Knot value in [{low:g}, {high:g}]:",
                         0.5 * (low + high) if value is None else value, low, high, max_times=direction.degree)
    if dialog.exec() != QDialog.DialogCode.Accepted:
        return None
    number = dialog.value()
    return None if number is None else (number, dialog.times.value())


def ask_parameter(parent: QWidget | None, title: str, direction: Direction, verb: str) -> float | None:
    low, high = direction.domain
    dialog = ValueDialog(parent, title, f"{verb} a parameter in ({low:g}, {high:g}):", 0.5 * (low + high), low, high)
    return dialog.value() if dialog.exec() == QDialog.DialogCode.Accepted else None


def ask_number(parent: QWidget | None, title: str, label: str, value: float, low: float, high: float) -> float | None:
    dialog = ValueDialog(parent, title, label, value, low, high)
    return dialog.value() if dialog.exec() == QDialog.DialogCode.Accepted else None


def ask_item(parent: QWidget | None, title: str, label: str, items: list[str]) -> int | None:
    dialog = QInputDialog(parent)
    dialog.setWindowTitle(title)
    dialog.setLabelText(label)
    dialog.setComboBoxItems(items)
    dialog.setComboBoxEditable(False)
    return items.index(dialog.textValue()) if dialog.exec() else None
