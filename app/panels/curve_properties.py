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
    QDoubleSpinBox,
    QFormLayout,
    QGroupBox,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from core.design import CurveObject
from core.editing import remove_knot, set_weight
from core.ops import insert_knot

from ..document import Document
from .common import Editor, ErrorLabel, add_display_toggles, set_quietly
from .direction_editor import DirectionAccess, DirectionEditor
from .points_table import PointsTable
from .weight_editor import WeightEditor

def _curve_edit(fn: Any) -> Any:
    return lambda o, *args: o.with_geometry(fn(o.curve, *args))


CURVE_ACCESS = DirectionAccess(
    name="",
    direction=lambda o: o.curve.direction,
    with_degree=_curve_edit(lambda c, p: c.with_degree(p)),
    with_mode=_curve_edit(lambda c, m: c.with_mode(m)),
    with_knots=_curve_edit(lambda c, k: c.with_knots(k)),
    insert_knot=_curve_edit(insert_knot),
    remove_knot=_curve_edit(remove_knot),
)

DISPLAY_TOGGLES = (("show_curve", "Curve"), ("show_polygon", "Control polygon"), ("show_points", "Points"),
                   ("show_hull", "Convex hull"), ("show_knots", "Knots on curve"))


class CurveProperties(QWidget):
    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc, self.undo = doc, undo
        self.error = ErrorLabel()
        self.editor = Editor(doc, undo, self.error)
        self.direction = DirectionEditor(CURVE_ACCESS, self.editor)
        d = self.direction          # short names used by the tests and the window
        self.degree, self.mode, self.ruler, self.knot_table = d.degree, d.mode, d.ruler, d.table
        self.uniform_button, self.clamped_button = d.uniform_button, d.clamped_button
        layout = QVBoxLayout(self)
        layout.addWidget(self.direction)
        layout.addWidget(self.error)
        layout.addWidget(self._points_box())
        layout.addWidget(self._display_box())
        layout.addStretch(1)

    # ------------------------------------------------------------------ building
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
        self.toggles = add_display_toggles(form, self.editor, DISPLAY_TOGGLES)
        self.samples = QSpinBox()
        self.samples.setRange(1, 1024)
        self.samples.setToolTip("Display samples per knot span")
        self.samples.valueChanged.connect(lambda v: self.editor.apply_display("Sampling", samples_per_span=v))
        self.tube = QDoubleSpinBox()
        self.tube.setRange(0.0, 1e4)
        self.tube.setDecimals(3)
        self.tube.setSingleStep(0.05)
        self.tube.setToolTip("Tube radius (0 draws a line)")
        self.tube.valueChanged.connect(lambda v: self.editor.apply_display("Tube radius", tube_radius=v))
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
        self.direction.refresh(obj)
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

    # ------------------------------------------------------------------ edits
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
