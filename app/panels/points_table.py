"""Editable table of control points: x, y, z, weight (and radius for per-point tubes)."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QItemSelection, QItemSelectionModel, Qt, pyqtSignal
from PyQt6.QtWidgets import QAbstractItemView, QHeaderView, QTableWidget, QTableWidgetItem, QWidget

from .cell_edit import drop_open_edit, open_editor, pending_text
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


def _same(stored: float, value: float) -> bool:
    return bool(stored == value or (np.isnan(stored) and np.isnan(value)))


class PointsTable(QTableWidget):
    """Rows are control points. ``cell_edited(row, column, value)`` fires on a user edit;
    ``rows_selected(rows, current)`` when the user selects rows (Shift / Ctrl for several);
    ``edit_dropped(notice)`` when a refresh had to drop what the user was typing into a cell
    (see :mod:`.cell_edit`)."""

    cell_edited = pyqtSignal(int, int, float)
    rows_selected = pyqtSignal(list, int)
    edit_dropped = pyqtSignal(str)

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
        self._committing = False

    def fill(self, rows: np.ndarray, editable: list[bool] | None = None) -> None:
        self._drop_open_edit()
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
        """Refresh a few rows (during a drag) without touching the others. A cell being typed
        into keeps its editor while its own value stays; if that value changes the edit is dropped."""
        typing = self._typing_cell()
        if typing is not None and typing[0] in rows:
            item = self.item(*typing)
            if item is None or not _same(item.data(Qt.ItemDataRole.UserRole), rows[typing[0]][typing[1]]):
                self._drop_open_edit()
                typing = None
        self.blockSignals(True)
        for r, values in rows.items():
            if r < self.rowCount():
                for c, value in enumerate(values):
                    item = self.item(r, c)
                    if item is not None and (r, c) != typing:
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
                # keep the clicked column current, so F2 or typing edits the cell the user chose
                column = max(self.currentColumn(), 0)
                self.selectionModel().setCurrentIndex(model.index(current, column),
                                                      QItemSelectionModel.SelectionFlag.NoUpdate)
                self.scrollToItem(self.item(current, column))
        self.viewport().update()

    def _typing_cell(self) -> tuple[int, int] | None:
        edit = open_editor(self)
        if self._committing or edit is None or pending_text(self) is None:
            return None
        return edit[0].row(), edit[0].column()

    def _drop_open_edit(self) -> None:
        header = self.horizontalHeaderItem
        notice = drop_open_edit(self, lambda r, c: f"{header(c).text() if header(c) else c} of point {self.label(r)}")
        if notice is not None:
            self.edit_dropped.emit(notice)

    def _changed(self, item: QTableWidgetItem) -> None:
        if self._filling:
            return
        value = parse_number(item.text())
        self._committing = True            # the open editor's own commit: it is not a pending edit
        try:
            self.cell_edited.emit(item.row(), item.column(), float("nan") if value is None else value)
        finally:
            self._committing = False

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
