"""Editable table of control points: x, y, z, weight (and radius for per-point tubes)."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QItemSelection, QItemSelectionModel, Qt, pyqtSignal
from PyQt6.QtWidgets import QAbstractItemView, QHeaderView, QTableWidget, QTableWidgetItem, QWidget

from .number_field import ExactNumberDelegate, parse_number
from .signals import signals_blocked


def _text(value: float) -> str:
    return "" if np.isnan(value) else f"{value:.6g}"      # NaN marks a cell with nothing to show


def _item(value: float, editable: bool = True) -> QTableWidgetItem:
    item = QTableWidgetItem(_text(value))
    item.setData(Qt.ItemDataRole.UserRole, float(value))
    if not editable:
        item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
    return item


class PointsTable(QTableWidget):
    """Rows are control points. ``cell_edited(row, column, value)`` fires on a user edit;
    ``rows_selected(rows, current)`` when the user selects rows (Shift / Ctrl for several)."""

    cell_edited = pyqtSignal(int, int, float)
    rows_selected = pyqtSignal(list, int)

    def __init__(self, headers: list[str], parent: QWidget | None = None,
                 label: Callable[[int], str] | None = None) -> None:
        super().__init__(0, len(headers), parent)
        self.setHorizontalHeaderLabels(headers)
        self.label = label or str
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.verticalHeader().setDefaultSectionSize(22)
        self.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.setMinimumHeight(140)
        self.setItemDelegate(ExactNumberDelegate(self))     # exact values in the cell editor
        self.itemChanged.connect(self._changed)
        self.itemSelectionChanged.connect(self._selected)
        self._filling = False

    def fill(self, rows: np.ndarray, editable: list[bool] | None = None) -> None:
        self._filling = True
        self.blockSignals(True)
        self.setRowCount(rows.shape[0])
        self.setVerticalHeaderLabels([self.label(i) for i in range(rows.shape[0])])
        for r, row in enumerate(rows):
            for c, value in enumerate(row):
                self.setItem(r, c, _item(value, True if editable is None else editable[c]))
        self.blockSignals(False)
        self._filling = False

    def update_rows(self, rows: dict[int, np.ndarray]) -> None:
        """Refresh a few rows (during a drag) without touching the others."""
        self.blockSignals(True)
        for r, values in rows.items():
            if r < self.rowCount():
                for c, value in enumerate(values):
                    item = self.item(r, c)
                    if item is not None:
                        item.setText(_text(value))
                        item.setData(Qt.ItemDataRole.UserRole, float(value))
        self.blockSignals(False)

    def select_rows(self, rows: list[int], current: int | None) -> None:
        """Show the selection of the document (no signal back)."""
        with signals_blocked(self, self.selectionModel()):
            self.clearSelection()
            model = self.model()
            selection = QItemSelection()
            for row in rows:
                if 0 <= row < self.rowCount():
                    selection.select(model.index(row, 0), model.index(row, self.columnCount() - 1))
            self.selectionModel().select(selection, QItemSelectionModel.SelectionFlag.Select)
            if current is not None and 0 <= current < self.rowCount():
                self.scrollToItem(self.item(current, 0))
        self.viewport().update()

    def _changed(self, item: QTableWidgetItem) -> None:
        if self._filling:
            return
        value = parse_number(item.text())
        self.cell_edited.emit(item.row(), item.column(), float("nan") if value is None else value)

    def _selected(self) -> None:
        rows = sorted({i.row() for i in self.selectedIndexes()})
        if rows:
            current = self.currentRow()
            self.rows_selected.emit(rows, current if current in rows else rows[-1])

    def restore(self, row: int, column: int) -> None:
        """Put back the stored value of a refused edit."""
        item: Any = self.item(row, column)
        if item is not None:
            self.blockSignals(True)
            item.setText(_text(item.data(Qt.ItemDataRole.UserRole)))
            self.blockSignals(False)
