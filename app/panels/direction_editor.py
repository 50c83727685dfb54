"""Degree, mode and knots of one parametric direction (a curve's, or a surface's u or v):
spin box, mode list, knot ruler, knot table and the Uniform / Clamped resets.

The widget knows only its axis; what an edit of that direction means is core's
(:mod:`core.edit.axis_edits`), so curves and both surface directions share this widget.
"""
from __future__ import annotations

from typing import Callable

import numpy as np
from PyQt6.QtWidgets import (
    QAbstractItemDelegate,
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QMessageBox,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from app.messages import beside_the_view
from app.model.commands import ReplaceObject
from core.design.model import DesignObject
from core.edit.axis_edits import (
    direction_of,
    insert_knot_along,
    remove_knot_along,
    with_degree_along,
    with_knot_moved,
    with_knots_along,
    with_mode_along,
)
from core.errors import SplineError
from core.geometry.knots import MODES

from .cell_edit import drop_open_edit, reopen_refused
from .common import Editor
from .knot_ruler import KnotRuler
from .number_field import VALUE_ROLE, ExactNumberDelegate, IntSpinBox, format_number, parse_number, why_not_a_number
from .points_model import cell_text
from .signals import signals_blocked

#: knot rows the table shows without scrolling (a clamped cubic with three interior knots has 5)
KNOT_ROWS_SHOWN = 6


def table_height(table: QTableWidget, rows: int) -> int:
    """The height that shows the header and ``rows`` rows of ``table`` in full."""
    header = table.horizontalHeader()
    assert header is not None
    vertical = table.verticalHeader()
    assert vertical is not None
    return header.sizeHint().height() + rows * vertical.defaultSectionSize() + 2 * table.frameWidth()


class DirectionEditor(QGroupBox):
    def __init__(self, axis: int, name: str, editor: Editor, parent: QWidget | None = None) -> None:
        """``axis`` 0 for a curve (``name`` "") or a surface's u, 1 for its v."""
        suffix = f" in {name}" if name else ""
        super().__init__(f"Degree, mode, knots{suffix}", parent)
        self.axis, self.name, self.editor = axis, name, editor
        self.doc, self.undo = editor.doc, editor.undo
        self._drag_start: DesignObject | None = None
        self._committing = False
        self._shown_id: int | None = None
        self.degree = IntSpinBox()
        self.degree.setRange(1, 10)
        self.degree.setToolTip(f"Degree{suffix} (1–10); needs at least degree + 1 control points{suffix}")
        self.mode = QComboBox()
        self.mode.addItems(MODES)
        self.mode.setToolTip("open: uniform knots, does not reach the end points; clamped: through the end "
                             "points; closed: a smooth loop")
        self.ruler = KnotRuler()
        self.table = QTableWidget(0, 2)
        self.table.setHorizontalHeaderLabels(["knot", "mult."])
        header, mult_header = self.table.horizontalHeader(), self.table.horizontalHeaderItem(1)
        assert header is not None and mult_header is not None
        mult_header.setToolTip("multiplicity of the knot value")
        header.setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.setToolTip("The full knot vector (n + p + 1 entries); edit a value to move that knot")
        self.table.setFixedHeight(table_height(self.table, KNOT_ROWS_SHOWN))
        knots = ExactNumberDelegate(self.table)
        self.table.setItemDelegateForColumn(0, knots)
        knots.closeEditor.connect(self._editor_closed)
        self.uniform_button = QPushButton("Uniform")
        self.uniform_button.setToolTip("Regenerate uniform knots for the current mode")
        self.clamped_button = QPushButton("Clamped")
        self.clamped_button.setToolTip("Switch to clamped: p + 1 repeated end knots")
        form = QFormLayout()
        form.addRow("Degree", self.degree)
        form.addRow("Mode", self.mode)
        buttons = QHBoxLayout()
        buttons.addWidget(self.uniform_button)
        buttons.addWidget(self.clamped_button)
        layout = QVBoxLayout(self)
        layout.addLayout(form)
        layout.addWidget(self.ruler)
        layout.addLayout(buttons)
        layout.addWidget(self.table)
        self.degree.valueChanged.connect(self._degree_changed)
        self.degree.refused.connect(lambda reason: self.editor.error.show_error(reason and f"Degree{suffix}: {reason}"))
        self.mode.currentTextChanged.connect(
            lambda m: self._apply(f"Mode {m}{suffix}", lambda o: with_mode_along(o, axis, m)))
        self.uniform_button.clicked.connect(
            lambda: self._apply(f"Uniform knots{suffix}", lambda o: with_knots_along(o, axis, None)))
        self.clamped_button.clicked.connect(
            lambda: self._apply(f"Clamped knots{suffix}", lambda o: with_mode_along(o, axis, "clamped")))
        self.ruler.knot_dragging.connect(self._knot_dragging)
        self.ruler.knot_dropped.connect(self._knot_dropped)
        self.ruler.insert_requested.connect(
            lambda v: self._apply(f"Insert knot {v:.6g}{suffix}", lambda o: insert_knot_along(o, axis, v)))
        self.ruler.remove_requested.connect(self._remove_knot)
        self.table.itemChanged.connect(self._cell_edited)

    @property
    def suffix(self) -> str:
        return f" in {self.name}" if self.name else ""

    def refresh(self, obj: DesignObject) -> None:
        d = direction_of(obj, self.axis)
        with signals_blocked(self.degree, self.mode):
            self.degree.setValue(d.degree)
            self.mode.setCurrentText(d.mode)
        self.ruler.set_knots(d.knots, d.domain, d.degree)
        dropped = drop_open_edit(self.table, lambda row, _column: f"the knot {self._row_value(row)}{self.suffix}")
        if dropped is not None and not self._committing:      # a refused commit says its own reason
            self.editor.error.show_error(dropped)
        # one row per distinct knot with its multiplicity (each copy once made 0 0 0 0 rows), in
        # the points table's six digits; the cell's editor holds the exact value
        values, counts = np.unique(d.knots, return_counts=True)
        shown = (self._shown_id, self.axis)
        with signals_blocked(self.table):
            self.table.setRowCount(values.size)
            for i, (value, count) in enumerate(zip(values.tolist(), counts.tolist())):
                item = QTableWidgetItem(cell_text(value))
                item.setData(VALUE_ROLE, float(value))
                self.table.setItem(i, 0, item)
                mult = QTableWidgetItem(str(count))
                mult.setFlags(mult.flags() & ~mult.flags().ItemIsEditable)
                self.table.setItem(i, 1, mult)
        if shown != (self.doc.selected_id, self.axis):         # another object: start at the top
            self.table.scrollToTop()
        self._shown_id = self.doc.selected_id

    def _row_value(self, row: int) -> str:
        item = self.table.item(row, 0)
        value = None if item is None else item.data(VALUE_ROLE)
        return format_number(value) if isinstance(value, float) else f"in row {row + 1}"

    def _apply(self, text: str, edit: Callable[[DesignObject], DesignObject]) -> bool:
        ok = self.editor.apply(text, edit)
        obj = self.doc.selected_object()
        if not ok and obj is not None:
            self.refresh(obj)
        return ok

    def _degree_changed(self, p: int) -> None:
        obj = self.doc.selected_object()
        if obj is None:
            return
        d = direction_of(obj, self.axis)
        if d.n_user < p + 1:
            # the refused value stays in the field beside its reason until the user changes it
            self.editor.error.show_error(
                f"Degree {p}{self.suffix} needs at least {p + 1} control points{self.suffix}; there are "
                f"{d.n_user}. Add points first.")
            return
        self._apply(f"Degree {p}{self.suffix}", lambda o: with_degree_along(o, self.axis, p))

    def _move(self, obj: DesignObject, index: int, value: float) -> DesignObject:
        return with_knot_moved(obj, self.axis, index, value)

    def _remove_knot(self, index: int) -> None:
        obj = self.doc.selected_object()
        if obj is None:
            return
        value = float(direction_of(obj, self.axis).knots[index])
        try:
            new, deviation = remove_knot_along(obj, self.axis, index)
        except SplineError as exc:
            self.editor.error.show_error(str(exc))
            return
        size = float(np.max(np.ptp(obj.points3d(), axis=0))) or 1.0
        if deviation > self.doc.tolerance:          # the Curve menu's rule, the same tolerance
            self.editor.error.show_error(
                f"Removing knot {value:.6g}{self.suffix} moves the shape by up to {deviation:.3g}, above the "
                f"tolerance {self.doc.tolerance:.3g}: refused (Curve › Set Tolerance… allows more)")
            return
        if deviation > 1e-9 * size:
            with self.doc.previewing(new):                               # the new shape over the old
                accepted = self._confirm_deviation(value, deviation, size)
            if not accepted:
                return
        self._apply(f"Remove knot {value:.6g}{self.suffix}", lambda o: new)

    def _confirm_deviation(self, value: float, deviation: float, size: float) -> bool:
        """A knot that is not removable changes the shape: say by how much before doing it."""
        box = QMessageBox(
            QMessageBox.Icon.Question, "Remove knot", f"Knot {value:.6g}{self.suffix} is not removable exactly: the "
            f"best fit without it moves the shape by up to {deviation:.4g} ({100 * deviation / size:.2g} % of its "
            "size). Remove it?", QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.Cancel, self)
        box.setDefaultButton(QMessageBox.StandardButton.Cancel)
        beside_the_view(box, self)                  # the preview it asks about stays in sight
        return box.exec() == QMessageBox.StandardButton.Yes

    def _cell_edited(self, item: QTableWidgetItem) -> None:
        """A typed knot; refused (no number, out of order), the cell opens again holding it."""
        self._committing = True            # the editor's own commit: its text is no dropped edit
        try:
            self._commit(item)
        finally:
            self._committing = False

    def _commit(self, item: QTableWidgetItem) -> None:
        typed, row = item.text(), item.row()
        value = parse_number(typed)
        old = item.data(VALUE_ROLE)
        if value is None or not isinstance(old, float):
            self.editor.error.show_error(f"Knot{self.suffix}: {why_not_a_number(typed)}")
            obj = self.doc.selected_object()
            if obj is not None:
                self.refresh(obj)
            reopen_refused(self.table, row, 0, typed)
            return
        text = f"Move knot {format_number(old)} to {format_number(value)}"
        if not self._apply(text + self.suffix, lambda o: self._move_all(o, old, value)) and value != old:
            reopen_refused(self.table, row, 0, typed)

    def _editor_closed(self, editor: QWidget | None, hint: QAbstractItemDelegate.EndEditHint) -> None:
        """Escape on a refused knot gives up: the value stays, the reason goes."""
        revert = hint == QAbstractItemDelegate.EndEditHint.RevertModelCache
        if editor is not None and editor.property("refused") and revert:
            self.editor.error.show_error("")

    def _move_all(self, obj: DesignObject, old: float, value: float) -> DesignObject:
        """Every copy of the knot ``old`` to ``value`` (its multiplicity kept), one move at a time
        from the copy nearest the move's direction, so each step keeps the knots in order."""
        indices = np.flatnonzero(direction_of(obj, self.axis).knots == old)
        for index in (indices[::-1] if value > old else indices):
            obj = self._move(obj, int(index), value)
        return obj

    def _knot_dragging(self, index: int, value: float) -> None:
        object_id, obj = self.doc.selected_id, self.doc.selected_object()
        if object_id is None or obj is None:
            return
        if self._drag_start is None:
            self._drag_start = obj
        try:
            new = self._move(obj, index, value)
        except SplineError as exc:
            self.editor.error.show_error(str(exc))
            return
        self.doc.set_object(object_id, new)            # drag preview; one command on release
        d = direction_of(new, self.axis)
        self.ruler.set_knots(d.knots, d.domain, d.degree)

    def _knot_dropped(self, index: int, start: float, end: float) -> None:
        begin, self._drag_start = self._drag_start, None
        object_id = self.doc.selected_id
        if begin is None or object_id is None:
            return
        final = self.doc.object(object_id)
        if final != begin:
            text = f"Move knot {start:.6g} to {end:.4g}{self.suffix}"
            self.undo.push(ReplaceObject(self.doc, object_id, begin, final, text))
        self.refresh(final)
