"""The numbers behind the control point table: a Qt table model over one numpy array.

A QTableWidget holds one QTableWidgetItem per cell, so filling it costs a Python call and a
formatted string per value: a visible pause for a thousand points (benchmarks/README.md). This model
keeps the rows as one ``(n, columns)`` float array and formats a value only when the view asks
for it, i.e. for the cells on screen: filling is a model reset, whatever the number of points.

Roles: the display and edit roles give the short text (``.6g``, empty for NaN, a cell with
nothing to show); ``VALUE_ROLE`` gives the exact float for the :class:`ExactNumberDelegate`.
A typed value is not stored here: it is handed on through :attr:`PointsModel.edited`, and the
document's answer (an update of the row, or a refusal that keeps the old value) decides what
the cell shows.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QAbstractTableModel, QModelIndex, QObject, QPersistentModelIndex, Qt, pyqtSignal

from .number_field import VALUE_ROLE

Index = QModelIndex | QPersistentModelIndex
TEXT_ROLES = (Qt.ItemDataRole.DisplayRole, Qt.ItemDataRole.EditRole)


def cell_text(value: float, scale: float = 0.0) -> str:
    """What a cell shows: six significant digits, nothing for NaN; "0" for -0 and for rounding
    noise (below 1e-12 of ``scale``, the largest magnitude of the table: 1.46958e-16 beside 4.2)."""
    if np.isnan(value):
        return ""
    if value == 0 or abs(value) <= 1e-12 * scale:
        return "0"
    return f"{value:.6g}"


class PointsModel(QAbstractTableModel):
    """Rows of control point values; ``edited(row, column, text)`` when the user commits a cell."""

    edited = pyqtSignal(int, int, str, arguments=["row", "column", "text"])

    def __init__(self, headers: list[str], label: Callable[[int], str], parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.headers = list(headers)
        self.label = label
        self.values = np.zeros((0, len(headers)))
        self.scale = 0.0                            # the largest magnitude shown (what noise is measured by)
        self.editable = [True] * len(headers)
        self.reasons = [""] * len(headers)          # why a read-only column cannot be typed into

    # ------------------------------------------------------------------ filling
    def set_rows(self, rows: np.ndarray, editable: list[bool] | None = None,
                 reasons: list[str] | None = None) -> None:
        """Show new rows: one reset, nothing formatted until the view asks. ``reasons`` says
        for each read-only column why (its cells' and header's tooltip, and the refusal a
        double-click gets)."""
        self.beginResetModel()
        self.values = np.array(rows, dtype=float).reshape(-1, len(self.headers))
        finite = self.values[np.isfinite(self.values)]
        self.scale = float(np.abs(finite).max(initial=0.0))
        self.editable = [True] * len(self.headers) if editable is None else list(editable)
        self.reasons = [""] * len(self.headers) if reasons is None else list(reasons)
        self.endResetModel()

    def locked_reason(self, column: int) -> str:
        """Why ``column`` cannot be edited ("" when it can, or when nothing says why)."""
        if 0 <= column < len(self.headers) and not self.editable[column]:
            return self.reasons[column]
        return ""

    def set_row(self, row: int, values: np.ndarray, keep: int | None = None) -> None:
        """New values for one row; column ``keep`` (a cell being typed into) keeps its own."""
        new = np.asarray(values, dtype=float)
        last = len(self.headers) - 1
        if keep is None:
            self.values[row] = new
            self.dataChanged.emit(self.index(row, 0), self.index(row, last))
            return
        # the view hands changed data to an open editor in the changed range: leave its cell out
        others = np.arange(last + 1) != keep
        self.values[row, others] = new[others]
        for first, end in ((0, keep - 1), (keep + 1, last)):
            if first <= end:
                self.dataChanged.emit(self.index(row, first), self.index(row, end))

    def set_many(self, rows: np.ndarray, values: np.ndarray) -> None:
        """New values for many rows at once, one ``dataChanged`` over their span (the view
        formats only the rows it shows)."""
        keep = (rows >= 0) & (rows < len(self.values))
        rows = rows[keep]
        if not len(rows):
            return
        self.values[rows] = np.asarray(values, dtype=float)[keep]
        self.dataChanged.emit(self.index(int(rows.min()), 0), self.index(int(rows.max()), len(self.headers) - 1))

    def refresh_cell(self, row: int, column: int) -> None:
        """Ask the view to show the stored value again (after a refused edit)."""
        index = self.index(row, column)
        self.dataChanged.emit(index, index)

    # ------------------------------------------------------------------ Qt's model interface
    def rowCount(self, parent: Index = QModelIndex()) -> int:  # noqa: B008 - Qt's name and default
        return 0 if parent.isValid() else int(self.values.shape[0])

    def columnCount(self, parent: Index = QModelIndex()) -> int:  # noqa: B008
        return 0 if parent.isValid() else len(self.headers)

    def data(self, index: Index, role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if not index.isValid():
            return None
        value = float(self.values[index.row(), index.column()])
        if role in TEXT_ROLES:
            return cell_text(value, self.scale)
        if role == VALUE_ROLE:
            return value
        if role == Qt.ItemDataRole.ToolTipRole:
            return self.locked_reason(index.column()) or None
        return None

    def headerData(self, section: int, orientation: Qt.Orientation,
                   role: int = Qt.ItemDataRole.DisplayRole) -> Any:
        if role == Qt.ItemDataRole.ToolTipRole and orientation == Qt.Orientation.Horizontal:
            return self.locked_reason(section) or None
        if role != Qt.ItemDataRole.DisplayRole:
            return None
        if orientation == Qt.Orientation.Horizontal:
            return self.headers[section] if 0 <= section < len(self.headers) else None
        return self.label(section)

    def flags(self, index: Index) -> Qt.ItemFlag:
        if not index.isValid():
            return Qt.ItemFlag.NoItemFlags
        flags = Qt.ItemFlag.ItemIsSelectable | Qt.ItemFlag.ItemIsEnabled
        return flags | Qt.ItemFlag.ItemIsEditable if self.editable[index.column()] else flags

    def setData(self, index: Index, value: Any, role: int = Qt.ItemDataRole.EditRole) -> bool:
        # the view opens no editor on a read-only column; a caller setting text is obeyed, as
        # QTableWidgetItem.setText was
        if not index.isValid() or role not in TEXT_ROLES:
            return False
        self.edited.emit(index.row(), index.column(), str(value))
        return True
