"""The Add dialog: a new curve or surface (flat grid of a chosen size and degrees, Bézier patch,
rational cylinder, rational sphere, closed torus)."""
from __future__ import annotations

import numpy as np
from PyQt6.QtWidgets import QComboBox, QDialog, QDialogButtonBox, QFormLayout, QWidget

from core.construct.conics import bezier_patch, closed_torus, cylinder, flat_grid, rational_sphere
from core.design.examples import SEVEN
from core.design.model import (
    PALETTE,
    CurveDisplay,
    CurveObject,
    DesignObject,
    PointObject,
    SurfaceDisplay,
    SurfaceObject,
)
from core.geometry.curve import BSplineCurve

from .number_field import IntSpinBox

KINDS = ("Curve", "Flat grid surface", "Bézier patch", "Rational cylinder", "Rational sphere",
         "Torus (closed × closed)")


def build_object(kind: str, name: str, colour: str, nu: int = 6, nv: int = 6, p: int = 3, q: int = 3) -> DesignObject:
    """The object a choice of the dialog stands for (raises SplineError for impossible sizes)."""
    if kind == "Curve":
        return CurveObject(name, BSplineCurve(SEVEN[:5], 3), CurveDisplay(color=colour))
    surfaces = {
        "Flat grid surface": lambda: flat_grid(nu, nv, (p, q)),
        "Bézier patch": bezier_patch,
        "Rational cylinder": cylinder,
        "Rational sphere": rational_sphere,
        "Torus (closed × closed)": closed_torus,
    }
    surface = surfaces[kind]()
    mode = "checker" if kind == "Bézier patch" else "plain"
    return SurfaceObject(name, surface, SurfaceDisplay(color=colour, color_mode=mode))


class AddDialog(QDialog):
    def __init__(self, parent: QWidget | None, index: int) -> None:
        super().__init__(parent)
        self.setWindowTitle("Add object")
        self.index = index
        self.kind = QComboBox()
        self.kind.addItems(KINDS)
        self.kind.setToolTip("What to add")
        self.nu, self.nv, self.p, self.q = (IntSpinBox() for _ in range(4))
        for spin, value, low, high, tip in ((self.nu, 6, 2, 200, "Rows of the net (u)"),
                                            (self.nv, 6, 2, 200, "Columns of the net (v)"),
                                            (self.p, 3, 1, 10, "Degree in u"), (self.q, 3, 1, 10, "Degree in v")):
            spin.setRange(low, high)
            spin.setValue(value)
            spin.setToolTip(tip)
        form = QFormLayout(self)
        form.addRow("Kind", self.kind)
        form.addRow("Rows (u)", self.nu)
        form.addRow("Columns (v)", self.nv)
        form.addRow("Degree u", self.p)
        form.addRow("Degree v", self.q)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)
        self.kind.currentTextChanged.connect(self._kind_changed)
        self._kind_changed(self.kind.currentText())

    def _kind_changed(self, kind: str) -> None:
        for spin in (self.nu, self.nv, self.p, self.q):
            spin.setEnabled(kind == "Flat grid surface")

    def result_object(self, name: str) -> DesignObject:
        colour = PALETTE[self.index % len(PALETTE)]
        return build_object(self.kind.currentText(), name, colour, self.nu.value(), self.nv.value(),
                            self.p.value(), self.q.value())


def offset(obj: DesignObject, shift: np.ndarray) -> DesignObject:
    """Move a new object beside the existing ones."""
    if isinstance(obj, PointObject):
        return obj.with_location(np.asarray(obj.location) + shift)
    if isinstance(obj, CurveObject):
        return obj.with_geometry(obj.curve.with_control_points(obj.curve.control_points + shift[: obj.curve.dimension]))
    return obj.with_geometry(obj.surface.with_control_net(obj.surface.control_net + shift))
