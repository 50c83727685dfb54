"""Properties of the selected curve: degree, mode, knots (ruler and table), points, weight,
display toggles. Every edit becomes one command; a refused edit is explained next to the
fields and leaves the document unchanged."""
from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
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

from core.design import CurveObject
from core.editing import clamped_knots, insert_knot_at, move_knot, remove_knot, uniform_knots
from core.editing import set_weight
from core.errors import SplineError
from core.knots import MODES

from ..commands import ReplaceObject
from ..document import Document
from .common import Editor, ErrorLabel, set_quietly
from .knot_ruler import KnotRuler
from .points_table import PointsTable
from .weight_editor import WeightEditor

DISPLAY_TOGGLES = (("show_curve", "Curve"), ("show_polygon", "Control polygon"), ("show_points", "Points"),
                   ("show_hull", "Convex hull"), ("show_knots", "Knots on curve"))


class CurveProperties(QWidget):
    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc, self.undo = doc, undo
        self.error = ErrorLabel()
        self.editor = Editor(doc, undo, self.error)
        self._knot_drag_start: CurveObject | None = None
        layout = QVBoxLayout(self)
        layout.addWidget(self._shape_box())
        layout.addWidget(self.error)
        layout.addWidget(self._knots_box())
        layout.addWidget(self._points_box())
        layout.addWidget(self._display_box())
        layout.addStretch(1)

    # ------------------------------------------------------------------ building
    def _shape_box(self) -> QGroupBox:
        box = QGroupBox("Shape")
        form = QFormLayout(box)
        self.degree = QSpinBox()
        self.degree.setRange(1, 10)
        self.degree.setToolTip("Degree p (1–10); p + 1 control points are needed at least")
        self.mode = QComboBox()
        self.mode.addItems(MODES)
        self.mode.setToolTip("open: uniform knots, the curve does not reach the end points; clamped: "
                             "through the end points; closed: a smooth loop")
        form.addRow("Degree", self.degree)
        form.addRow("Mode", self.mode)
        self.degree.valueChanged.connect(self._degree_changed)
        self.mode.currentTextChanged.connect(self._mode_changed)
        return box

    def _knots_box(self) -> QGroupBox:
        box = QGroupBox("Knots (n + p + 1)")
        layout = QVBoxLayout(box)
        self.ruler = KnotRuler()
        self.knot_table = QTableWidget(0, 2)
        self.knot_table.setHorizontalHeaderLabels(["value", "multiplicity"])
        self.knot_table.setToolTip("The full knot vector; edit a value to move that knot between its neighbours")
        self.knot_table.setMaximumHeight(150)
        self.knot_table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        self.uniform_button = QPushButton("Uniform")
        self.uniform_button.setToolTip("Regenerate uniform knots for the current mode")
        self.clamped_button = QPushButton("Clamped")
        self.clamped_button.setToolTip("Switch to clamped knots: p + 1 repeated end knots")
        buttons = QHBoxLayout()
        buttons.addWidget(self.uniform_button)
        buttons.addWidget(self.clamped_button)
        layout.addWidget(self.ruler)
        layout.addLayout(buttons)
        layout.addWidget(self.knot_table)
        self.ruler.knot_dragging.connect(self._knot_dragging)
        self.ruler.knot_dropped.connect(self._knot_dropped)
        self.ruler.insert_requested.connect(self._insert_knot)
        self.ruler.remove_requested.connect(self._remove_knot)
        self.uniform_button.clicked.connect(lambda: self._edit("Uniform knots", uniform_knots))
        self.clamped_button.clicked.connect(lambda: self._edit("Clamped knots", clamped_knots))
        self.knot_table.itemChanged.connect(self._knot_cell_edited)
        return box

    def _points_box(self) -> QGroupBox:
        box = QGroupBox("Control points")
        layout = QVBoxLayout(box)
        self.table = PointsTable(["x", "y", "z", "w", "r"])
        self.table.setToolTip("Edit coordinates, weights (> 0) and tube radii (> 0) of the control points")
        self.weight = WeightEditor()
        form = QFormLayout()
        form.addRow("Weight", self.weight)
        layout.addLayout(form)
        layout.addWidget(self.table)
        self.table.cell_edited.connect(self._cell_edited)
        self.table.row_selected.connect(lambda row: self.doc.select(self.doc.selected_id, row))
        self.weight.weight_changed.connect(self._weight_changed)
        return box

    def _display_box(self) -> QGroupBox:
        box = QGroupBox("Display")
        form = QFormLayout(box)
        self.toggles: dict[str, QCheckBox] = {}
        for field, label in DISPLAY_TOGGLES:
            check = QCheckBox(label)
            check.setToolTip(f"Show or hide the {label.lower()}")
            check.toggled.connect(lambda on, f=field, lab=label: self._display(f"{'Show' if on else 'Hide'} "
                                                                                f"{lab.lower()}", **{f: on}))
            self.toggles[field] = check
            form.addRow(check)
        self.samples = QSpinBox()
        self.samples.setRange(1, 1024)
        self.samples.setToolTip("Display samples per knot span")
        self.samples.valueChanged.connect(lambda v: self._display("Sampling", samples_per_span=v))
        self.tube = QDoubleSpinBox()
        self.tube.setRange(0.0, 1e4)
        self.tube.setDecimals(3)
        self.tube.setSingleStep(0.05)
        self.tube.setToolTip("Tube radius (0 draws a line)")
        self.tube.valueChanged.connect(lambda v: self._display("Tube radius", tube_radius=v))
        self.per_point = QCheckBox("Radius per control point")
        self.per_point.setToolTip("Blend one radius per control point with the curve's basis functions")
        self.per_point.toggled.connect(self._per_point_toggled)
        form.addRow("Samples / span", self.samples)
        form.addRow("Tube radius", self.tube)
        form.addRow(self.per_point)
        return box

    # ------------------------------------------------------------------ reading the document
    def curve_object(self) -> CurveObject | None:
        obj = self.doc.selected_object()
        return obj if isinstance(obj, CurveObject) else None

    def refresh(self) -> None:
        obj = self.curve_object()
        if obj is None:
            return
        c = obj.curve
        set_quietly(self.degree, "setValue", c.degree)
        set_quietly(self.mode, "setCurrentText", c.mode)
        self.ruler.set_knots(c.knots, c.domain)
        self._fill_knot_table(c.knots)
        self.table.fill(self._rows(obj), editable=[True, True, c.dimension == 3, True, obj.display.radii is not None])
        self.refresh_selection()
        d = obj.display
        for field, check in self.toggles.items():
            set_quietly(check, "setChecked", getattr(d, field))
        set_quietly(self.samples, "setValue", d.samples_per_span)
        set_quietly(self.tube, "setValue", d.tube_radius)
        set_quietly(self.per_point, "setChecked", d.radii is not None)

    @staticmethod
    def _rows(obj: CurveObject) -> np.ndarray:
        c = obj.curve
        pts = c.control_points if c.dimension == 3 else np.column_stack([c.control_points, np.zeros(len(c.weights))])
        radii = np.full(len(c.weights), np.nan) if obj.display.radii is None else np.array(obj.display.radii)
        return np.column_stack([pts, c.weights, radii])

    def refresh_points(self, moved: list[Any]) -> None:
        obj = self.curve_object()
        if obj is None:
            return
        rows = self._rows(obj)
        self.table.update_rows({int(i): rows[int(i)] for i in moved})
        point = self.doc.selected_point
        if point is not None and point in moved:
            self.weight.set_weight(float(obj.curve.weights[point]))

    def refresh_selection(self) -> None:
        obj = self.curve_object()
        if obj is None:
            return
        point = self.doc.selected_point
        self.table.select_row(point)
        self.weight.set_weight(None if point is None else float(obj.curve.weights[point]))

    def _fill_knot_table(self, knots: np.ndarray) -> None:
        table = self.knot_table
        table.blockSignals(True)
        table.setRowCount(knots.size)
        for i, value in enumerate(knots):
            table.setItem(i, 0, QTableWidgetItem(f"{value:.10g}"))
            mult = QTableWidgetItem(str(int(np.count_nonzero(knots == value))))
            mult.setFlags(mult.flags() & ~mult.flags().ItemIsEditable)
            table.setItem(i, 1, mult)
        table.blockSignals(False)

    # ------------------------------------------------------------------ edits
    def _edit(self, text: str, edit: Any, moved: list[Any] | None = None, merge_key: Any = None) -> bool:
        ok = self.editor.apply(text, lambda o: o.with_geometry(edit(o.curve)), moved, merge_key)
        if not ok:
            self.refresh()
        return ok

    def _degree_changed(self, p: int) -> None:
        obj = self.curve_object()
        if obj is None:
            return
        n = obj.curve.control_points.shape[0]
        if n < p + 1:
            self.error.show_error(f"Degree {p} needs at least {p + 1} control points; this curve has {n}. "
                                  f"Add points first (Ctrl+click in the view).")
            set_quietly(self.degree, "setValue", obj.curve.degree)
            return
        self._edit(f"Degree {p}", lambda c: c.with_degree(p))

    def _mode_changed(self, mode: str) -> None:
        self._edit(f"Mode {mode}", lambda c: c.with_mode(mode))

    def _display(self, text: str, **changes: Any) -> None:
        self.editor.apply(text, lambda o: replace(o, display=replace(o.display, **changes)))

    def _per_point_toggled(self, on: bool) -> None:
        def edit(o: CurveObject) -> CurveObject:
            radius = o.display.tube_radius or 0.1
            radii = tuple([radius] * o.curve.control_points.shape[0]) if on else None
            return replace(o, display=replace(o.display, radii=radii))
        self.editor.apply("Radius per point" if on else "Single tube radius", edit)
        self.refresh()

    def _cell_edited(self, row: int, column: int, value: float) -> None:
        obj = self.curve_object()
        if obj is None:
            return
        if column < 3:
            def edit(o: CurveObject) -> CurveObject:
                point = np.array(o.curve.control_points[row])
                point[column] = value
                return o.with_geometry(o.curve.with_point(row, point))
            ok = self.editor.apply(f"Edit point {row}", edit, [row])
        elif column == 3:
            ok = self._set_weight(row, value, None)
        else:
            def edit_radius(o: CurveObject) -> CurveObject:
                radii = list(o.display.radii or [])
                radii[row] = value
                return replace(o, display=replace(o.display, radii=tuple(radii)))
            ok = self.editor.apply(f"Radius of point {row}", edit_radius)
        if not ok:
            self.table.restore(row, column)

    def _weight_changed(self, value: float, gesture: int) -> None:
        point = self.doc.selected_point
        if point is not None:
            self._set_weight(point, value, ("weight", self.doc.selected_id, point, gesture))

    def _set_weight(self, row: int, value: float, merge_key: Any) -> bool:
        return self.editor.apply(f"Weight of point {row}", lambda o: o.with_geometry(set_weight(o.curve, row, value)),
                                 [row], merge_key)

    def _knot_cell_edited(self, item: QTableWidgetItem) -> None:
        try:
            value = float(item.text())
        except ValueError:
            self.error.show_error(f"knots[{item.row()}]: must be a number, got {item.text()!r}")
            self.refresh()
            return
        self._edit(f"Move knot {item.row()}", lambda c: move_knot(c, item.row(), value))

    def _knot_dragging(self, index: int, value: float) -> None:
        obj = self.curve_object()
        if obj is None:
            return
        if self._knot_drag_start is None:
            self._knot_drag_start = obj
        try:
            new = obj.with_geometry(move_knot(obj.curve, index, value))
        except SplineError as exc:
            self.error.show_error(str(exc))
            return
        self.doc.set_object(self.doc.selected_id, new)          # drag preview, not on the stack
        self.ruler.set_knots(new.curve.knots, new.curve.domain)

    def _knot_dropped(self, index: int, start: float, end: float) -> None:
        begin, self._knot_drag_start = self._knot_drag_start, None
        object_id = self.doc.selected_id
        if begin is None or object_id is None:
            return
        final = self.doc.object(object_id)
        if final != begin:
            self.undo.push(ReplaceObject(self.doc, object_id, begin, final, f"Move knot {index}"))
        self.refresh()

    def _insert_knot(self, value: float) -> None:
        self._edit(f"Insert knot {value:.4g}", lambda c: insert_knot_at(c, value))

    def _remove_knot(self, index: int) -> None:
        self._edit(f"Remove knot {index}", lambda c: remove_knot(c, index))
