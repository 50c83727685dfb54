"""Properties of the selected surface: u and v side by side (degree, mode, knot ruler and
table), the net as a table (row, column -> x, y, z, w), the selected point's weight, row /
column insertion and deletion, and display settings (colour modes included)."""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import (
    QComboBox,
    QDoubleSpinBox,
    QFormLayout,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from core.design import COLOR_MODES, SurfaceObject
from core.errors import SplineError
from core.surface_editing import insert_net_line, insert_surface_knot, remove_net_line

from ..document import Document
from ..object_points import with_weight
from .common import Editor, ErrorLabel, add_display_toggles, set_quietly
from .direction_editor import DirectionAccess, DirectionEditor
from .points_table import PointsTable
from .weight_editor import WeightEditor

TOGGLES = (("show_surface", "Surface"), ("show_net", "Control net"), ("show_points", "Points"),
           ("show_hull", "Convex hull"), ("show_isolines", "Isolines at knots"), ("show_normals", "Normals"))


def _pair_with(values: tuple[Any, Any], axis: int, value: Any) -> tuple[Any, Any]:
    out = list(values)
    out[axis] = value
    return out[0], out[1]


def _no_knot_removal(obj: SurfaceObject, index: int) -> SurfaceObject:
    raise SplineError("knots: removing a single knot is offered for curves; on a surface delete a row "
                      "or column of the net instead")


def surface_access(axis: int) -> DirectionAccess:
    def knots_with(o: SurfaceObject, k: Any) -> SurfaceObject:
        s = o.surface
        kept = tuple(None if gen else kn for gen, kn in zip(s.knots_generated, s.knots))
        return o.with_geometry(s.with_knots(_pair_with(kept, axis, k)))  # type: ignore[arg-type]

    return DirectionAccess(
        name="uv"[axis],
        direction=lambda o: o.surface.directions[axis],
        with_degree=lambda o, p: o.with_geometry(o.surface.with_degree(_pair_with(o.surface.degree, axis, p))),
        with_mode=lambda o, m: o.with_geometry(o.surface.with_mode(_pair_with(o.surface.mode, axis, m))),
        with_knots=knots_with,
        insert_knot=lambda o, v: o.with_geometry(insert_surface_knot(o.surface, axis, v)),
        remove_knot=_no_knot_removal,
    )


class SurfaceProperties(QWidget):
    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc, self.undo = doc, undo
        self.error = ErrorLabel()
        self.editor = Editor(doc, undo, self.error)
        self.directions = [DirectionEditor(surface_access(axis), self.editor) for axis in (0, 1)]
        sides = QHBoxLayout()
        for editor in self.directions:
            sides.addWidget(editor)
        layout = QVBoxLayout(self)
        layout.addLayout(sides)
        layout.addWidget(self.error)
        layout.addWidget(self._net_box())
        layout.addWidget(self._display_box())
        layout.addStretch(1)

    def _net_box(self) -> QGroupBox:
        box = QGroupBox("Control net")
        layout = QVBoxLayout(box)
        self.weight = WeightEditor()
        form = QFormLayout()
        form.addRow("Weight", self.weight)
        layout.addLayout(form)
        grid = QGridLayout()
        self.line_buttons: dict[str, QPushButton] = {}
        for k, (key, text, tip) in enumerate((
                ("insert_row", "Insert row", "Insert a row of the net (along u) before the selected point"),
                ("delete_row", "Delete row", "Delete the row (u index) of the selected point"),
                ("insert_column", "Insert column", "Insert a column of the net (along v) before the selected point"),
                ("delete_column", "Delete column", "Delete the column (v index) of the selected point"))):
            button = QPushButton(text)
            button.setToolTip(tip)
            button.clicked.connect(lambda _=False, kk=key: self._line_action(kk))
            self.line_buttons[key] = button
            grid.addWidget(button, k // 2, k % 2)
        layout.addLayout(grid)
        self.table = PointsTable(["x", "y", "z", "w"], label=self._row_label)
        self.table.setToolTip("The net, row by row: (i, j) is the point at u index i, v index j")
        layout.addWidget(self.table)
        self.table.cell_edited.connect(self._cell_edited)
        self.table.row_selected.connect(self._row_selected)
        self.table.edit_dropped.connect(self.error.show_error)
        self.weight.weight_changed.connect(self._weight_changed)
        return box

    def _display_box(self) -> QGroupBox:
        box = QGroupBox("Display")
        form = QFormLayout(box)
        self.toggles = add_display_toggles(form, self.editor, TOGGLES)
        self.color_mode = QComboBox()
        self.color_mode.addItems(COLOR_MODES)
        self.color_mode.setToolTip("plain colour, Gaussian or mean curvature, or a checkerboard over the "
                                   "parameter domain (shows how the knots distribute the parameterisation)")
        self.color_mode.currentTextChanged.connect(lambda m: self.editor.apply_display(f"Colour by {m}", color_mode=m))
        self.samples = QSpinBox()
        self.samples.setRange(1, 256)
        self.samples.setToolTip("Display samples per knot span, in each direction")
        self.samples.valueChanged.connect(lambda v: self.editor.apply_display("Sampling", samples_per_span=v))
        self.opacity = QDoubleSpinBox()
        self.opacity.setRange(0.05, 1.0)
        self.opacity.setSingleStep(0.1)
        self.opacity.setToolTip("Opacity of the shaded surface")
        self.opacity.valueChanged.connect(lambda v: self.editor.apply_display("Opacity", opacity=v))
        form.addRow("Colour", self.color_mode)
        form.addRow("Samples / span", self.samples)
        form.addRow("Opacity", self.opacity)
        return box

    # ------------------------------------------------------------------ reading
    def surface_object(self) -> SurfaceObject | None:
        obj = self.doc.selected_object()
        return obj if isinstance(obj, SurfaceObject) else None

    def _row_label(self, row: int) -> str:
        obj = self.surface_object()
        nv = obj.surface.control_net.shape[1] if obj else 1
        return f"{row // nv},{row % nv}"

    @staticmethod
    def _rows(obj: SurfaceObject) -> np.ndarray:
        s = obj.surface
        return np.column_stack([s.control_net.reshape(-1, 3), s.weights.reshape(-1)])

    def refresh(self) -> None:
        obj = self.surface_object()
        if obj is None:
            return
        for editor in self.directions:
            editor.refresh(obj)
        self.table.fill(self._rows(obj))
        self.refresh_selection()
        d = obj.display
        for field, check in self.toggles.items():
            set_quietly(check, "setChecked", getattr(d, field))
        set_quietly(self.color_mode, "setCurrentText", d.color_mode)
        set_quietly(self.samples, "setValue", d.samples_per_span)
        set_quietly(self.opacity, "setValue", d.opacity)

    def refresh_points(self, moved: list[Any]) -> None:
        obj = self.surface_object()
        if obj is None:
            return
        nv = obj.surface.control_net.shape[1]
        rows = self._rows(obj)
        self.table.update_rows({i * nv + j: rows[i * nv + j] for i, j in moved})
        point = self.doc.selected_point
        if point is not None and tuple(point) in {tuple(m) for m in moved}:
            self.weight.set_weight(float(obj.surface.weights[tuple(point)]))

    def refresh_selection(self) -> None:
        obj = self.surface_object()
        if obj is None:
            return
        point = self.doc.selected_point
        nv = obj.surface.control_net.shape[1]
        self.table.select_row(None if point is None else point[0] * nv + point[1])
        self.weight.set_weight(None if point is None else float(obj.surface.weights[tuple(point)]))
        for button in self.line_buttons.values():
            button.setEnabled(point is not None)

    # ------------------------------------------------------------------ edits
    def _row_selected(self, row: int) -> None:
        obj = self.surface_object()
        if obj is not None:
            self.doc.select(self.doc.selected_id, divmod(row, obj.surface.control_net.shape[1]))

    def _cell_edited(self, row: int, column: int, value: float) -> None:
        obj = self.surface_object()
        if obj is None:
            return
        key = divmod(row, obj.surface.control_net.shape[1])
        if column < 3:
            def edit(o: SurfaceObject) -> SurfaceObject:
                point = np.array(o.surface.control_net[key])
                point[column] = value
                return o.with_geometry(o.surface.with_point(key, point))
            ok = self.editor.apply(f"Edit point {key}", edit, [key])
        else:
            ok = self.editor.apply(f"Weight of point {key}", lambda o: with_weight(o, key, value), [key])
        if not ok:
            self.table.restore(row, column)

    def _weight_changed(self, value: float, gesture: int) -> None:
        point = self.doc.selected_point
        if point is not None:
            self.editor.apply(f"Weight of point {tuple(point)}", lambda o: with_weight(o, point, value), [point],
                              ("weight", self.doc.selected_id, tuple(point), gesture))

    def _line_action(self, action: str) -> None:
        point = self.doc.selected_point
        if point is None:
            self.error.show_error("Select a point of the net first")
            return
        axis = 0 if action.endswith("row") else 1
        index = point[axis]
        if action.startswith("insert"):
            edit = lambda o: o.with_geometry(insert_net_line(o.surface, axis, index))  # noqa: E731
        else:
            edit = lambda o: o.with_geometry(remove_net_line(o.surface, axis, index))  # noqa: E731
        self.editor.apply(action.replace("_", " ").capitalize() + f" {index}", edit)
