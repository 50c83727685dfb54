"""What the curve and surface property panels share: the refusal lines, the edit funnel, the
control point table (x, y, z, w, ...), the weight of the selected points and the display
toggles. Rows of the table are the object's control points in its flat order
(``obj.flat_of(key)``), so the same code serves both kinds.

A refused edit is said directly under what was edited: ``knots_error`` under the degree, mode
and knots (room reserved), ``weight_error`` under the Weight field, ``table_error`` under the
control point table, ``display_error`` under the display fields; ``error`` is whichever of them
holds a refusal now."""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QCheckBox, QFormLayout, QGroupBox, QVBoxLayout, QWidget

from app.model.document import Document
from core.design.model import DesignObject

from .common import Editor, ErrorLabel, add_display_toggles
from .number_field import ExactSpinBox, IntSpinBox
from .points_table import PointsTable
from .signals import signals_blocked
from .weight_editor import WeightEditor

XYZ = ("x", "y", "z")


class ObjectProperties(QWidget):
    """Base of the property panels. Subclasses say which object kind they show
    (:meth:`shows`), the rows of the table (:meth:`rows`) and how extra columns are edited."""

    DISPLAY_TOGGLES: tuple[tuple[str, str], ...] = ()

    def __init__(self, doc: Document, undo: QUndoStack, headers: list[str], parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc, self.undo = doc, undo
        self.knots_error = ErrorLabel()
        self.editor = Editor(doc, undo, self.knots_error)
        self.weight_error = self.editor.add_label(ErrorLabel(reserve=False))
        self.table_error = self.editor.add_label(ErrorLabel(reserve=False))
        self.display_error = self.editor.add_label(ErrorLabel(reserve=False))
        self.table = PointsTable(headers, label=self.row_label)
        self.weight = WeightEditor()
        self.table.cell_edited.connect(self._cell_edited)
        self.table.rows_selected.connect(self._rows_selected)
        self.table.edit_dropped.connect(self.table_error.show_error)  # a half-typed cell a refresh closed
        self.weight.weight_changed.connect(self._weight_changed)
        self.weight.spin.refused.connect(lambda reason: self.weight_error.show_error(reason and f"Weight: {reason}"))

    @property
    def error(self) -> ErrorLabel:
        """The refusal line showing now (the degree, mode and knots' when none is)."""
        return self.editor.shown()

    def refuse_typed(self, field: ExactSpinBox | IntSpinBox, name: str) -> None:
        """A display field's refusal (typed text it cannot take) under the display fields."""
        field.refused.connect(lambda reason: self.display_error.show_error(reason and f"{name}: {reason}"))

    # ------------------------------------------------------------------ to override
    def shows(self, obj: DesignObject | None) -> bool:
        raise NotImplementedError

    def refresh(self) -> None:
        """Every field from the selected object."""
        raise NotImplementedError

    def rows(self, obj: Any) -> np.ndarray:
        """(n, columns) values of the table: x, y, z, w, then any extra columns."""
        return np.column_stack([obj.points3d(), obj.flat_weights()])

    def edit_extra_column(self, row: int, column: int, value: float) -> bool:
        return False

    def row_label(self, row: int) -> str:
        return str(row)

    # ------------------------------------------------------------------ building
    def display_box(self) -> tuple[QGroupBox, QFormLayout]:
        """The display group: its form (rows added by the caller), the refusal line under it."""
        box = QGroupBox("Display")
        layout = QVBoxLayout(box)
        form = QFormLayout()
        layout.addLayout(form)
        layout.addWidget(self.display_error)
        self.toggles: dict[str, QCheckBox] = add_display_toggles(form, self.editor, self.DISPLAY_TOGGLES)
        return box, form

    def points_layout(self, box: QGroupBox) -> QVBoxLayout:
        """The points group: the Weight field with its refusal line directly under it."""
        layout = QVBoxLayout(box)
        form = QFormLayout()
        form.addRow("Weight", self.weight)
        form.addRow(self.weight_error)
        layout.addLayout(form)
        return layout

    def add_table(self, layout: QVBoxLayout) -> None:
        """The control point table with its refusal line directly under it."""
        layout.addWidget(self.table)
        layout.addWidget(self.table_error)

    # ------------------------------------------------------------------ reading the document
    def current(self) -> Any:
        obj = self.doc.selected_object()
        return obj if self.shows(obj) else None

    def refresh_display(self, obj: Any) -> None:
        for field, check in self.toggles.items():
            with signals_blocked(check):
                check.setChecked(getattr(obj.display, field))

    def refresh_points(self, moved: list[Any]) -> None:
        """Only the rows of the points that moved (the drag path)."""
        obj = self.current()
        if obj is None:
            return
        rows = self.rows(obj)
        flats = range(len(rows)) if len(moved) == len(rows) else [obj.flat_of(k) for k in moved]
        self.table.update_rows({f: rows[f] for f in flats})
        if self.doc.selected_point is not None and self.doc.selected_point in moved:
            self._show_weight(obj)

    def refresh_selection(self) -> None:
        obj = self.current()
        if obj is None:
            return
        self.table.select_rows([obj.flat_of(k) for k in self.doc.selected_points],
                               None if self.doc.selected_point is None else obj.flat_of(self.doc.selected_point))
        self._show_weight(obj)

    def _show_weight(self, obj: Any) -> None:
        keys = self.doc.selected_points
        if not keys:
            self.weight.set_weight(None)
            return
        weights = obj.flat_weights()
        current = self.doc.selected_point if self.doc.selected_point is not None else keys[-1]
        self.weight.set_weight(float(weights[obj.flat_of(current)]))
        many = len(keys) > 1
        self.weight.setToolTip(f"Weight of the {len(keys)} selected points (one value for all)" if many else
                               "Weight of the selected control point (> 0); Shift+wheel over a point in the view")

    # ------------------------------------------------------------------ edits
    def _rows_selected(self, rows: list[int], current: int) -> None:
        obj = self.current()
        if obj is not None and self.doc.selected_id is not None:
            self.doc.select_points(self.doc.selected_id, [obj.key_of(r) for r in rows], obj.key_of(current))

    def _cell_edited(self, row: int, column: int, value: float) -> None:
        obj = self.current()
        if obj is None:
            return
        key = obj.key_of(row)
        if column < 3:
            def edit(o: Any) -> Any:
                point = np.array(o.points3d()[row])
                point[column] = value
                return o.with_points([key], point[None])
            ok = self.editor.apply(f"Edit {XYZ[column]} of {obj.describe(key)}", edit, error=self.table_error)
        elif column == 3:
            ok = self.set_weights([key], value, error=self.table_error)
        else:
            ok = self.edit_extra_column(row, column, value)
        if not ok:
            self.table.restore(row, column)

    def _weight_changed(self, value: float, gesture: int) -> None:
        keys = self.doc.selected_points
        if keys:
            self.set_weights(list(keys), value, ("weight", self.doc.selected_id, keys, gesture), self.weight_error)

    def set_weights(self, keys: list[Any], value: float, merge_key: Any = None,
                    error: ErrorLabel | None = None) -> bool:
        obj = self.current()
        if obj is None:
            return False
        what = obj.describe(keys[0]) if len(keys) == 1 else f"{len(keys)} points"
        return self.editor.apply(f"Weight of {what}", lambda o: o.with_point_weights(keys, [value] * len(keys)),
                                 merge_key=merge_key, error=error or self.weight_error)
