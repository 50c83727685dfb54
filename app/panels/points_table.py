"""Editable table of control points: x, y, z, weight (and radius for per-point tubes).

A QTableView over :class:`.points_model.PointsModel`, so that a design of 10,000 points fills
in a model reset and only the cells on screen are ever formatted. A refused cell (text that is
no number, or a value the engine refuses) keeps the cell's value and, when Return refused it,
opens again holding the typed text, tinted, to be corrected (Escape gives up), as the number
fields of the panel do. :class:`Cell` and the few
item-style methods of :class:`PointsTable` (``item``, ``selectedItems``, ``editItem`` ...) keep
the interface callers and :mod:`.cell_edit` used when this was a QTableWidget.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QItemSelection, QItemSelectionModel, QModelIndex, QRect, pyqtSignal
from PyQt6.QtWidgets import (
    QAbstractItemDelegate,
    QAbstractItemView,
    QHeaderView,
    QTableView,
    QWidget,
)

from .cell_edit import drop_open_edit, open_editor, pending_text, reopen_refused
from .number_field import ExactNumberDelegate, parse_number, why_not_a_number
from .points_model import PointsModel
from .signals import signals_blocked


def _same(stored: float, value: float) -> bool:
    return bool(stored == value or (np.isnan(stored) and np.isnan(value)))


class Cell:
    """One cell of a :class:`PointsTable`, with the part of QTableWidgetItem's interface that
    callers use: ``row``, ``column``, ``text``, ``setText`` (a user edit) and ``data``."""

    def __init__(self, model: PointsModel, row: int, column: int) -> None:
        self.model, self._row, self._column = model, row, column

    def index(self) -> QModelIndex:
        return self.model.index(self._row, self._column)

    def row(self) -> int:
        return self._row

    def column(self) -> int:
        return self._column

    def text(self) -> str:
        return str(self.model.data(self.index()))

    def setText(self, text: str) -> None:
        self.model.setData(self.index(), text)

    def data(self, role: int) -> Any:
        return self.model.data(self.index(), role)


#: more moved rows than this are given to the model in one block (one dataChanged)
BULK_ROWS = 16


class PointsTable(QTableView):
    """Rows are control points. ``cell_edited(row, column, value)`` fires on a user edit;
    ``rows_selected(rows, current)`` when the user selects rows (Shift / Ctrl for several);
    ``edit_dropped(notice)`` when a refresh had to drop what the user was typing into a cell
    (see :mod:`.cell_edit`)."""

    cell_edited = pyqtSignal(int, int, float, arguments=["row", "column", "value"])
    rows_selected = pyqtSignal(list, int, arguments=["rows", "current"])
    edit_dropped = pyqtSignal(str, arguments=["notice"])

    def __init__(self, headers: list[str], parent: QWidget | None = None,
                 label: Callable[[int], str] | None = None) -> None:
        super().__init__(parent)
        self.label = label or str
        self.points = PointsModel(headers, lambda row: self.label(row), self)
        self.setModel(self.points)
        self.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        vertical, horizontal = self.verticalHeader(), self.horizontalHeader()
        assert vertical is not None and horizontal is not None
        vertical.setDefaultSectionSize(22)
        horizontal.setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.setMinimumHeight(140)
        self.setItemDelegate(ExactNumberDelegate(self))     # exact values in the cell editor
        self.points.edited.connect(self._changed)
        self.selection().selectionChanged.connect(self._selected)
        self._committing = False
        self._typed: tuple[int, int, str] | None = None        # the cell being committed, its text

    def fill(self, rows: np.ndarray, editable: list[bool] | None = None, reasons: list[str] | None = None) -> None:
        self._drop_open_edit()
        with signals_blocked(self.selection()):
            self.points.set_rows(rows, editable, reasons)

    def edit(self, index: Any, trigger: Any = None, event: Any = None) -> bool:  # type: ignore[override]
        """Open a cell's editor; a read-only column that says why (a 2-D curve's z) answers a
        double-click, F2 or a typed key with its reason instead of doing nothing."""
        if trigger is None:
            super().edit(index)
            return True
        reason = self.points.locked_reason(index.column()) if index.isValid() else ""
        user = QAbstractItemView.EditTrigger
        if reason and trigger in (user.DoubleClicked, user.EditKeyPressed, user.AnyKeyPressed):
            self.edit_dropped.emit(reason)
            return False
        return bool(super().edit(index, trigger, event))

    def update_rows(self, rows: dict[int, np.ndarray]) -> None:
        """Refresh a few rows (during a drag) without touching the others. A cell being typed
        into keeps its editor while its own value stays; if that value changes the edit is dropped."""
        typing = self._typing_cell()
        if typing is not None and typing[0] in rows:
            if not _same(self.points.values[typing], rows[typing[0]][typing[1]]):
                self._drop_open_edit()
                typing = None
        if typing is None and len(rows) > BULK_ROWS:          # many rows (a whole curve moved): one signal
            self.points.set_many(np.fromiter(rows.keys(), int, len(rows)), np.array(list(rows.values())))
            return
        for r, values in rows.items():
            if 0 <= r < self.points.rowCount():
                self.points.set_row(r, values, keep=typing[1] if typing is not None and typing[0] == r else None)

    def select_rows(self, rows: list[int], current: int | None) -> None:
        """Show the selection of the document (no signal back)."""
        with signals_blocked(self, self.selection()):
            self.clearSelection()
            model, last = self.points, self.points.columnCount() - 1
            selection = QItemSelection()
            for row in rows:
                if 0 <= row < model.rowCount():
                    selection.select(model.index(row, 0), model.index(row, last))
            self.selection().select(selection, QItemSelectionModel.SelectionFlag.Select)
            if current is not None and 0 <= current < model.rowCount():
                # keep the clicked column current, so F2 or typing edits the cell the user chose
                index = model.index(current, max(self.currentColumn(), 0))
                self.selection().setCurrentIndex(index, QItemSelectionModel.SelectionFlag.NoUpdate)
                self.executeDelayedItemsLayout()        # right after a fill the scroll range is not set yet
                self.scrollTo(index)
        viewport = self.viewport()
        if viewport is not None:
            viewport.update()

    def selection(self) -> QItemSelectionModel:
        """The selection model (set with the model in the constructor: never None)."""
        model = self.selectionModel()
        assert model is not None
        return model

    def restore(self, row: int, column: int) -> None:
        """Put back the stored value of a refused edit; refused while Return committed it, the
        cell opens again with the typed text (:func:`.cell_edit.reopen_refused`)."""
        if 0 <= row < self.points.rowCount():
            self.points.refresh_cell(row, column)
            typed = self._typed
            if typed is not None and typed[:2] == (row, column):
                reopen_refused(self, row, column, typed[2])

    # ------------------------------------------------------------------ QTableWidget's item interface
    def rowCount(self) -> int:
        return self.points.rowCount()

    def columnCount(self) -> int:
        return self.points.columnCount()

    def currentRow(self) -> int:
        return self.currentIndex().row()

    def currentColumn(self) -> int:
        return self.currentIndex().column()

    def item(self, row: int, column: int) -> Cell | None:
        inside = 0 <= row < self.rowCount() and 0 <= column < self.columnCount()
        return Cell(self.points, row, column) if inside else None

    def selectedItems(self) -> list[Cell]:
        return [Cell(self.points, i.row(), i.column()) for i in self.selectedIndexes()]

    def setCurrentItem(self, cell: Cell) -> None:
        self.setCurrentIndex(cell.index())

    def editItem(self, cell: Cell) -> None:
        self.edit(cell.index())

    def scrollToItem(self, cell: Cell) -> None:
        self.scrollTo(cell.index())

    def visualItemRect(self, cell: Cell) -> QRect:
        return self.visualRect(cell.index())

    # ------------------------------------------------------------------ edits
    def _typing_cell(self) -> tuple[int, int] | None:
        edit = open_editor(self)
        if self._committing or edit is None or pending_text(self) is None:  # type: ignore[arg-type]
            return None
        return edit[0].row(), edit[0].column()

    def _drop_open_edit(self) -> None:
        header = self.points.headers
        notice = drop_open_edit(self, lambda r, c: f"{header[c]} of point {self.label(r)}")  # type: ignore[arg-type]
        if notice is not None:
            self.edit_dropped.emit(notice)

    def closeEditor(self, editor: QWidget | None, hint: QAbstractItemDelegate.EndEditHint) -> None:
        """Escape on a refused cell gives up: the value stays, the reason goes."""
        refused = editor is not None and bool(editor.property("refused"))
        super().closeEditor(editor, hint)
        if refused and hint == QAbstractItemDelegate.EndEditHint.RevertModelCache:
            self.edit_dropped.emit("")

    def _changed(self, row: int, column: int, text: str) -> None:
        value = parse_number(text)
        self._typed = (row, column, text)
        try:
            if value is None:                  # said in words, the cell keeps its value
                self.edit_dropped.emit(f"{self.points.headers[column]} of point {self.label(row)}: "
                                       f"{why_not_a_number(text)}")
                self.restore(row, column)
                return
            self._committing = True            # the open editor's own commit: it is not a pending edit
            try:
                self.cell_edited.emit(row, column, float("nan") if value is None else value)
            finally:
                self._committing = False
        finally:
            self._typed = None

    def _selected(self) -> None:
        rows = sorted({i.row() for i in self.selectedIndexes()})
        if rows:
            current = self.currentRow()
            self.rows_selected.emit(rows, current if current in rows else rows[-1])
