"""Properties of the selected surface: u and v side by side (degree, mode, knot ruler and
table), the net as a table (row, column -> x, y, z, w), the selected point's weight, row /
column insertion and deletion, and display settings (colour modes included)."""
from __future__ import annotations

from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QComboBox, QGridLayout, QGroupBox, QHBoxLayout, QPushButton, QVBoxLayout, QWidget

from app.model.document import Document
from core.design.model import COLOR_MODES, DesignObject, SurfaceObject
from core.edit.surface_edits import insert_net_line, remove_net_line

from .direction_editor import DirectionEditor
from .number_field import ExactSpinBox, IntSpinBox
from .object_properties import ObjectProperties
from .signals import signals_blocked

#: what the colour combo shows for each of the file's colour modes
COLOR_LABELS = {"plain": "Plain colour", "gaussian": "Gaussian curvature K", "mean": "Mean curvature H",
                "checker": "Checkerboard (u, v)", "zebra": "Zebra stripes"}

class SurfaceProperties(ObjectProperties):
    DISPLAY_TOGGLES = (("show_surface", "Surface"), ("show_net", "Control net"), ("show_points", "Points"),
                       ("show_hull", "Convex hull"), ("show_isolines", "Isolines at knots"),
                       ("show_normals", "Normals"))

    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(doc, undo, ["x", "y", "z", "w"], parent)
        self.directions = [DirectionEditor(axis, "uv"[axis], self.editor) for axis in (0, 1)]
        sides = QHBoxLayout()
        for editor in self.directions:
            sides.addWidget(editor)
        layout = QVBoxLayout(self)
        layout.addLayout(sides)
        layout.addWidget(self.knots_error)
        layout.addWidget(self._net_box())
        layout.addWidget(self._display_box())
        layout.addStretch(1)

    def shows(self, obj: DesignObject | None) -> bool:
        return isinstance(obj, SurfaceObject)

    def _net_box(self) -> QGroupBox:
        box = QGroupBox("Control net")
        layout = self.points_layout(box)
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
        self.table.setToolTip("The net, row by row: (i, j) is the point at u index i, v index j; "
                              "Shift / Ctrl select several")
        self.add_table(layout)
        return box

    def _display_box(self) -> QGroupBox:
        box, form = self.display_box()
        self.color_mode = QComboBox()
        for mode in COLOR_MODES:                 # words a person reads; the file's id travels as data
            self.color_mode.addItem(COLOR_LABELS.get(mode, mode), mode)
        self.color_mode.setToolTip("plain colour, Gaussian or mean curvature, or a checkerboard over the "
                                   "parameter domain (shows how the knots distribute the parameterisation)")
        self.color_mode.currentIndexChanged.connect(self._color_mode_chosen)
        self.samples = IntSpinBox()
        self.samples.setRange(1, 256)
        self.samples.setToolTip("Display samples per knot span, in each direction (a surface of more than\n"
                                "20,000 samples draws every k-th row and column, about 3 pixels apart)")
        self.samples.valueChanged.connect(lambda v: self.editor.apply_display("Sampling", self.display_error,
                                                                          samples_per_span=v))
        self.refuse_typed(self.samples, "Samples / span")
        self.opacity = ExactSpinBox()
        self.opacity.setRange(0.05, 1.0)
        self.opacity.setSingleStep(0.1)
        self.opacity.setToolTip("Opacity of the shaded surface")
        self.opacity.valueChanged.connect(lambda v: self.editor.apply_display("Opacity", self.display_error,
                                                                             opacity=v))
        self.refuse_typed(self.opacity, "Opacity")
        form.addRow("Colour", self.color_mode)
        form.addRow("Samples / span", self.samples)
        form.addRow("Opacity", self.opacity)
        return box

    # ------------------------------------------------------------------ reading
    def row_label(self, row: int) -> str:
        obj = self.current()
        nv = obj.surface.control_net.shape[1] if obj else 1
        return f"{row // nv},{row % nv}"

    def _color_mode_chosen(self, index: int) -> None:
        mode = self.color_mode.itemData(index)
        if mode is not None:
            self.editor.apply_display(f"Colour by {COLOR_LABELS.get(mode, mode).lower()}", color_mode=mode)

    def refresh(self) -> None:
        obj = self.current()
        if obj is None:
            return
        for editor in self.directions:
            editor.refresh(obj)
        self.table.fill(self.rows(obj))
        self.refresh_selection()
        d = obj.display
        self.refresh_display(obj)
        with signals_blocked(self.color_mode, self.samples, self.opacity):
            self.color_mode.setCurrentIndex(max(0, self.color_mode.findData(d.color_mode)))
            self.samples.setValue(d.samples_per_span)
            self.opacity.setValue(d.opacity)

    def refresh_selection(self) -> None:
        super().refresh_selection()
        for button in self.line_buttons.values():
            button.setEnabled(self.doc.selected_point is not None)

    # ------------------------------------------------------------------ edits
    def _line_action(self, action: str) -> None:
        point = self.doc.selected_point
        if point is None:
            self.table_error.show_error("Select a point of the net first")
            return
        axis = 0 if action.endswith("row") else 1
        index = point[axis]
        if action.startswith("insert"):
            edit = lambda o: o.with_geometry(insert_net_line(o.surface, axis, index))  # noqa: E731
        else:
            edit = lambda o: o.with_geometry(remove_net_line(o.surface, axis, index))  # noqa: E731
        self.editor.apply(action.replace("_", " ").capitalize() + f" {index}", edit, error=self.table_error)
