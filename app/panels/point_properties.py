"""Properties of the selected point object: its location x, y, z (each edit one command, a
refused value explained next to the fields) and its colour."""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QComboBox, QFormLayout, QGroupBox, QLabel, QVBoxLayout, QWidget

from app.model.document import Document
from core.design.model import PALETTE, DesignObject, PointObject

from .object_properties import ObjectProperties
from .signals import signals_blocked


class PointProperties(ObjectProperties):
    """The location table (one row: x, y, z) and the colour of a point object."""

    def __init__(self, doc: Document, undo: QUndoStack, parent: QWidget | None = None) -> None:
        super().__init__(doc, undo, ["x", "y", "z"], parent)
        self.weight.setVisible(False)               # a point object has no weight
        self.heading = QLabel()
        self.heading.setWordWrap(True)
        box = self.location_box = QGroupBox("Location")
        self.table.setToolTip("Type the point's x, y or z (any arithmetic, e.g. 1/3); each edit is one undo step")
        layout = QVBoxLayout(box)
        layout.addWidget(self.table)
        display = QGroupBox("Display")
        form = QFormLayout(display)
        self.colour = QComboBox()
        self.colour.setToolTip("The point's colour")
        for colour in PALETTE:
            self.colour.addItem(colour, colour)
        self.colour.activated.connect(self._colour_chosen)
        form.addRow("Colour", self.colour)
        column = QVBoxLayout(self)
        column.addWidget(self.heading)
        column.addWidget(self.error)
        column.addWidget(box)
        column.addWidget(display)
        column.addStretch(1)

    def shows(self, obj: DesignObject | None) -> bool:
        return isinstance(obj, PointObject)

    def rows(self, obj: Any) -> np.ndarray:
        return obj.points3d()

    def row_label(self, row: int) -> str:
        return "point"

    def refresh(self) -> None:
        obj = self.current()
        if obj is None:
            return
        self.heading.setText(f"Point object '{obj.name}'")
        self.table.fill(self.rows(obj), editable=[True, True, True])
        self.refresh_selection()
        with signals_blocked(self.colour):
            index = self.colour.findData(obj.display.color)
            if index < 0:
                self.colour.addItem(obj.display.color, obj.display.color)
                index = self.colour.count() - 1
            self.colour.setCurrentIndex(index)

    def _show_weight(self, obj: Any) -> None:
        pass                                        # no weight to show

    def _colour_chosen(self, index: int) -> None:
        colour = self.colour.itemData(index)
        if colour:
            self.editor.apply_display("Colour", color=colour)
