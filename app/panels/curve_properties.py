"""Properties of the selected curve: degree, mode, knots (ruler and table), points, weight,
display toggles. Every edit becomes one command; a refused edit is explained next to the
fields and leaves the document unchanged."""
from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QCheckBox, QGroupBox, QVBoxLayout, QWidget

from app.model.document import Document
from core.design.model import CurveObject, DesignObject

from .direction_editor import DirectionEditor
from .number_field import ExactSpinBox, IntSpinBox
from .object_properties import ObjectProperties
from .signals import signals_blocked

PLANAR_Z = ("z: this curve is 2-D (it lies in the plane z = 0, as drawn in a top or 2-D view), so its "
            "points have no z to edit; move or rotate it out of the plane (Edit › Transform) to make it 3-D")


class CurveProperties(ObjectProperties):
    DISPLAY_TOGGLES = (("show_curve", "Curve"), ("show_polygon", "Control polygon"), ("show_points", "Points"),
                       ("show_hull", "Convex hull"), ("show_knots", "Knots on curve"))

    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(doc, undo, ["x", "y", "z", "w", "r"], parent)
        self.direction = DirectionEditor(0, "", self.editor)
        d = self.direction          # short names used by the tests and the window
        self.degree, self.mode, self.ruler, self.knot_table = d.degree, d.mode, d.ruler, d.table
        self.uniform_button, self.clamped_button = d.uniform_button, d.clamped_button
        layout = QVBoxLayout(self)
        layout.addWidget(self.direction)
        layout.addWidget(self.knots_error)
        layout.addWidget(self._points_box())
        layout.addWidget(self._display_box())
        layout.addStretch(1)

    def shows(self, obj: DesignObject | None) -> bool:
        return isinstance(obj, CurveObject)

    # ------------------------------------------------------------------ building
    def _points_box(self) -> QGroupBox:
        box = self.points_box = QGroupBox("Control points")
        self.table.setToolTip("Edit coordinates, weights (> 0) and tube radii (> 0) of the control points; "
                              "Shift / Ctrl select several")
        self.add_table(self.points_layout(box))
        return box

    def _display_box(self) -> QGroupBox:
        box, form = self.display_box()
        self.samples = IntSpinBox()
        self.samples.setRange(1, 1024)
        self.samples.setToolTip("Display samples per knot span (a curve of more than 20,000 samples draws only\n"
                                "those the screen can tell apart: about one per pixel of its length)")
        self.samples.valueChanged.connect(lambda v: self.editor.apply_display("Sampling", self.display_error,
                                                                          samples_per_span=v))
        self.refuse_typed(self.samples, "Samples / span")
        self.tube = ExactSpinBox()
        self.tube.setRange(0.0, 1e4)
        self.tube.setSingleStep(0.05)
        self.tube.setToolTip("Tube radius (0 draws a line)")
        self.tube.valueChanged.connect(lambda v: self.editor.apply_display("Tube radius", self.display_error,
                                                                          tube_radius=v))
        self.refuse_typed(self.tube, "Tube radius")
        self.per_point = QCheckBox("Radius per control point")
        self.per_point.setToolTip("Blend one radius per control point with the curve's basis functions")
        self.per_point.toggled.connect(self._per_point_toggled)
        form.addRow("Samples / span", self.samples)
        form.addRow("Tube radius", self.tube)
        form.addRow(self.per_point)
        return box

    # ------------------------------------------------------------------ reading the document
    def refresh(self) -> None:
        obj = self.current()
        if obj is None:
            return
        self.direction.refresh(obj)
        planar = obj.curve.dimension == 2
        self.table.fill(self.rows(obj), editable=[True, True, not planar, True, obj.display.radii is not None],
                        reasons=["", "", PLANAR_Z if planar else "", "",
                                 "Radius per control point is off (Display: Radius per control point)"])
        self.points_box.setTitle("Control points — a 2-D curve, in the plane z = 0" if planar else "Control points")
        self.points_box.setToolTip(PLANAR_Z if planar else "")
        self.refresh_selection()
        d = obj.display
        self.refresh_display(obj)
        with signals_blocked(self.samples, self.tube, self.per_point):
            self.samples.setValue(d.samples_per_span)
            self.tube.setValue(d.tube_radius)
            self.per_point.setChecked(d.radii is not None)

    def rows(self, obj: CurveObject) -> np.ndarray:
        n = obj.curve.control_points.shape[0]
        radii = np.full(n, np.nan) if obj.display.radii is None else np.array(obj.display.radii)
        return np.column_stack([super().rows(obj), radii])

    # ------------------------------------------------------------------ edits
    def _per_point_toggled(self, on: bool) -> None:
        def edit(o: Any) -> Any:
            radius = o.display.tube_radius or 0.1
            radii = tuple([radius] * o.curve.control_points.shape[0]) if on else None
            return replace(o, display=replace(o.display, radii=radii))
        self.editor.apply("Radius per point" if on else "Single tube radius", edit)
        self.refresh()

    def edit_extra_column(self, row: int, column: int, value: float) -> bool:
        def edit_radius(o: Any) -> Any:
            radii = list(o.display.radii or [])
            radii[row] = value
            return replace(o, display=replace(o.display, radii=tuple(radii)))
        return self.editor.apply(f"Radius of point {row}", edit_radius, error=self.table_error)
