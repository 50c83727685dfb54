"""Degree, mode and knots of one parametric direction (a curve's, or a surface's u or v):
spin box, mode list, knot ruler, knot table and the Uniform / Clamped resets.

What "change the degree of this direction" means for the object is given by a
:class:`DirectionAccess`, so curves and both surface directions share this widget.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
from PyQt6.QtWidgets import (
    QComboBox,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QPushButton,
    QSpinBox,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from core.design import DesignObject
from core.direction import Direction
from core.editing import moved_knots
from core.errors import SplineError
from core.knots import MODES

from ..commands import ReplaceObject
from .cell_edit import drop_open_edit
from .common import Editor, set_quietly
from .knot_ruler import KnotRuler


@dataclass(frozen=True)
class DirectionAccess:
    """How to read and edit one direction of an object."""

    name: str                                                   # "" for curves, "u" / "v" for surfaces
    direction: Callable[[DesignObject], Direction]
    with_degree: Callable[[DesignObject, int], DesignObject]
    with_mode: Callable[[DesignObject, str], DesignObject]
    with_knots: Callable[[DesignObject, Any], DesignObject]     # None regenerates for the mode
    insert_knot: Callable[[DesignObject, float], DesignObject]
    remove_knot: Callable[[DesignObject, int], DesignObject]


class DirectionEditor(QGroupBox):
    def __init__(self, access: DirectionAccess, editor: Editor, parent: QWidget | None = None) -> None:
        suffix = f" in {access.name}" if access.name else ""
        super().__init__(f"Degree, mode, knots{suffix}", parent)
        self.access, self.editor = access, editor
        self.doc, self.undo = editor.doc, editor.undo
        self._drag_start: DesignObject | None = None
        self.degree = QSpinBox()
        self.degree.setRange(1, 10)
        self.degree.setToolTip(f"Degree{suffix} (1–10); needs at least degree + 1 control points{suffix}")
        self.mode = QComboBox()
        self.mode.addItems(MODES)
        self.mode.setToolTip("open: uniform knots, does not reach the end points; clamped: through the end "
                             "points; closed: a smooth loop")
        self.ruler = KnotRuler()
        self.table = QTableWidget(0, 2)
        self.table.setHorizontalHeaderLabels(["knot", "mult."])
        self.table.horizontalHeaderItem(1).setToolTip("multiplicity of the knot value")
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.table.setToolTip("The full knot vector (n + p + 1 entries); edit a value to move that knot")
        self.table.setMaximumHeight(150)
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
        self.mode.currentTextChanged.connect(
            lambda m: self._apply(f"Mode {m}{suffix}", lambda o: access.with_mode(o, m)))
        self.uniform_button.clicked.connect(
            lambda: self._apply(f"Uniform knots{suffix}", lambda o: access.with_knots(o, None)))
        self.clamped_button.clicked.connect(
            lambda: self._apply(f"Clamped knots{suffix}", lambda o: access.with_mode(o, "clamped")))
        self.ruler.knot_dragging.connect(self._knot_dragging)
        self.ruler.knot_dropped.connect(self._knot_dropped)
        self.ruler.insert_requested.connect(
            lambda v: self._apply(f"Insert knot {v:.4g}{suffix}", lambda o: access.insert_knot(o, v)))
        self.ruler.remove_requested.connect(
            lambda i: self._apply(f"Remove knot {i}{suffix}", lambda o: access.remove_knot(o, i)))
        self.table.itemChanged.connect(self._cell_edited)

    @property
    def suffix(self) -> str:
        return f" in {self.access.name}" if self.access.name else ""

    def refresh(self, obj: DesignObject) -> None:
        d = self.access.direction(obj)
        set_quietly(self.degree, "setValue", d.degree)
        set_quietly(self.mode, "setCurrentText", d.mode)
        self.ruler.set_knots(d.knots, d.domain)
        dropped = drop_open_edit(self.table, lambda row, _column: f"knots[{row}]{self.suffix}")
        if dropped is not None:
            self.editor.error.show_error(dropped)
        self.table.blockSignals(True)
        self.table.setRowCount(d.knots.size)
        for i, value in enumerate(d.knots):
            self.table.setItem(i, 0, QTableWidgetItem(f"{value:.10g}"))
            mult = QTableWidgetItem(str(int(np.count_nonzero(d.knots == value))))
            mult.setFlags(mult.flags() & ~mult.flags().ItemIsEditable)
            self.table.setItem(i, 1, mult)
        self.table.blockSignals(False)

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
        d = self.access.direction(obj)
        if d.n_user < p + 1:
            self.editor.error.show_error(
                f"Degree {p}{self.suffix} needs at least {p + 1} control points{self.suffix}; there are "
                f"{d.n_user}. Add points first.")
            set_quietly(self.degree, "setValue", d.degree)
            return
        self._apply(f"Degree {p}{self.suffix}", lambda o: self.access.with_degree(o, p))

    def _move(self, obj: DesignObject, index: int, value: float) -> DesignObject:
        return self.access.with_knots(obj, moved_knots(self.access.direction(obj), index, value))

    def _cell_edited(self, item: QTableWidgetItem) -> None:
        try:
            value = float(item.text())
        except ValueError:
            self.editor.error.show_error(f"knots[{item.row()}]: must be a number, got {item.text()!r}")
            obj = self.doc.selected_object()
            if obj is not None:
                self.refresh(obj)
            return
        self._apply(f"Move knot {item.row()}{self.suffix}", lambda o: self._move(o, item.row(), value))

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
        d = self.access.direction(new)
        self.ruler.set_knots(d.knots, d.domain)

    def _knot_dropped(self, index: int, start: float, end: float) -> None:
        begin, self._drag_start = self._drag_start, None
        object_id = self.doc.selected_id
        if begin is None or object_id is None:
            return
        final = self.doc.object(object_id)
        if final != begin:
            self.undo.push(ReplaceObject(self.doc, object_id, begin, final, f"Move knot {index}{self.suffix}"))
        self.refresh(final)
