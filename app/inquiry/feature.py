"""Closest Point… and Evaluate at Parameter… on the current curve or surface (Rhino's ClosestPt
and EvaluatePt / EvaluateUVPt), as commands of the Curve and Surface menus.

A small non-modal dialog takes the input as typed text (arithmetic allowed: ``1/3``,
``sqrt(2)``): a point ``x, y, z`` (2-D curves: ``x, y``), or a parameter ``t`` (a surface:
``u, v``). Each Apply marks the answer in the view (the point found, and for Closest Point the
typed point and the segment between them), shows it under the field, and writes one line with
full precision to the Results panel. A field that cannot be read, or a parameter outside the
domain, says why under the field and changes nothing. The marks go when the dialog closes.
"""
from __future__ import annotations

from typing import Any, cast

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QDialog, QFormLayout, QHBoxLayout, QLabel, QLineEdit, QPushButton, QWidget

from app.actions import CURVE, SURFACE, ActionSpec
from app.editor import EditorContext, Feature
from app.messages import beside_the_view
from app.results.feature import write
from app.scene.sketch import Sketch
from core.arithmetic import parse_number
from core.errors import SplineError
from core.geometry.points import pad3
from core.ops.closest import closest_point

FOUND_COLOUR, TYPED_COLOUR = "#d6336c", "#1c7ed6"


def read_numbers(text: str, count: tuple[int, ...], name: str) -> np.ndarray:
    """The comma- (or space-) separated numbers of ``text``, as many as one of ``count``."""
    parts = [p for p in text.replace(";", ",").replace(" ", ",").split(",") if p.strip()]
    if len(parts) not in count:
        wanted = " or ".join(str(c) for c in count)
        raise SplineError(f"{name}: type {wanted} numbers separated by commas, got {len(parts)}")
    try:
        return np.array([parse_number(p) for p in parts], float)
    except SplineError as exc:
        raise SplineError(f"{name}: {exc}") from None


def _text(values: Any) -> str:
    return ", ".join(repr(float(v)) for v in np.atleast_1d(values))


class InquiryDialog(QDialog):
    """The dialog of one inquiry: ``answer(text) -> (line, found, typed)`` does the work."""

    def __init__(self, parent: QWidget, title: str, label: str, tip: str, default: str) -> None:
        super().__init__(parent)
        self.setWindowTitle(title)
        self.setModal(False)
        self.field = QLineEdit(default)
        self.field.setObjectName("input")
        self.field.setToolTip(tip)
        self.answer = QLabel("")
        self.answer.setObjectName("answer")
        self.answer.setWordWrap(True)
        self.answer.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.apply_button = QPushButton("Apply")
        self.apply_button.setDefault(True)
        close = QPushButton("Close")
        close.clicked.connect(self.reject)
        form = QFormLayout(self)
        form.addRow(label, self.field)
        form.addRow(self.answer)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(self.apply_button)
        buttons.addWidget(close)
        form.addRow(buttons)
        self.setMinimumWidth(420)


class Inquiry:
    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.sketch: Sketch | None = None
        self.dialog: InquiryDialog | None = None
        self.found: np.ndarray | None = None       # the last answer's point (3-D)

    def _marks(self, found: np.ndarray | None, typed: np.ndarray | None) -> None:
        if self.sketch is None:
            self.sketch = Sketch(self.ctx.plotter)
        self.sketch.points("found", None if found is None else found[None],
                           color=FOUND_COLOUR, point_size=16, render_points_as_spheres=True)
        self.sketch.points("typed", None if typed is None else typed[None],
                           color=TYPED_COLOUR, point_size=12, render_points_as_spheres=True)
        line = None if found is None or typed is None else np.vstack([typed, found])
        self.sketch.line("segment", line, color=TYPED_COLOUR, line_width=2)
        self.ctx.viewport.request_render()

    def close(self) -> None:
        if self.dialog is not None:
            self.dialog.reject()
        self._marks(None, None)

    def _open(self, title: str, label: str, tip: str, default: str, answer: Any) -> None:
        self.close()
        doc = self.ctx.doc
        object_id = doc.selected_id
        if object_id is None:
            return
        dialog = InquiryDialog(self.ctx.parent, title, label, tip, default)

        def apply() -> None:
            if object_id not in doc:
                dialog.answer.setText("The object is no longer in the design")
                return
            obj = doc.object(object_id)
            try:
                line, found, typed = answer(obj, dialog.field.text())
            except SplineError as exc:
                dialog.answer.setText(str(exc))
                return
            self.found = found
            dialog.answer.setText(line)
            self._marks(found, typed)
            write(self.ctx, line)

        def finished(*_: object) -> None:
            self._marks(None, None)
            if self.dialog is dialog:
                self.dialog = None
            dialog.deleteLater()

        dialog.apply_button.clicked.connect(apply)
        dialog.field.returnPressed.connect(apply)
        dialog.finished.connect(finished)
        self.dialog = dialog
        beside_the_view(dialog, self.ctx.parent)
        dialog.show()
        dialog.activateWindow()                 # the keyboard goes to the field, as a command line's
        dialog.field.setFocus()
        dialog.field.selectAll()

    # ------------------------------------------------------------------ the two commands
    def closest(self) -> None:
        obj = self.ctx.doc.selected_object()
        if obj is None:
            return
        dim = getattr(obj.geometry, "dimension", 3)
        self._open(f"Closest point on {obj.name}", "Point", "The point to project: x, y, z (arithmetic allowed)",
                   "0, 0, 0" if dim == 3 else "0, 0", self._closest_answer)

    def _closest_answer(self, obj: Any, text: str) -> tuple[str, np.ndarray, np.ndarray]:
        dim = getattr(obj.geometry, "dimension", 3)
        point = read_numbers(text, (2, 3) if dim == 2 else (3,), "point")
        if dim == 2 and point.size == 3:
            if point[2] != 0:
                raise SplineError(f"point: {obj.name} is a 2-D curve in the plane z = 0; type x, y (or z = 0)")
            point = point[:2]
        parameter, found, distance = closest_point(obj.geometry, point)
        at = f"t = {float(cast(float, parameter))!r}" if len(obj.directions) == 1 else f"(u, v) = ({_text(parameter)})"
        line = (f"Closest point on {obj.name} to ({_text(point)}): ({_text(found)}) at {at}, "
                f"distance {float(distance)!r}")
        return line, pad3(np.atleast_2d(found))[0], pad3(np.atleast_2d(point))[0]

    def evaluate(self) -> None:
        obj = self.ctx.doc.selected_object()
        if obj is None:
            return
        surface = len(obj.directions) == 2
        domain: Any = obj.geometry.domain
        middle = ", ".join(repr((lo + hi) / 2) for lo, hi in domain) if surface else repr(sum(domain) / 2)
        self._open(f"Evaluate {obj.name}", "u, v" if surface else "t",
                   f"The parameter{'s' if surface else ''} to evaluate at (domain {domain}); arithmetic allowed",
                   middle, self._evaluate_answer)

    def _evaluate_answer(self, obj: Any, text: str) -> tuple[str, np.ndarray, None]:
        geometry = obj.geometry
        if len(obj.directions) == 2:
            u, v = (float(x) for x in read_numbers(text, (2,), "u, v"))
            (u0, u1), (v0, v1) = geometry.domain
            for name, value, lo, hi, mode in (("u", u, u0, u1, geometry.mode[0]), ("v", v, v0, v1, geometry.mode[1])):
                if mode != "closed" and not lo <= value <= hi:
                    raise SplineError(f"{name}: must be in the domain [{lo:g}, {hi:g}], got {value:g}")
            point = geometry.evaluate([u], [v])[0, 0]
            normal = geometry.normals([u], [v])[0, 0]
            line = (f"{obj.name} at (u, v) = ({u!r}, {v!r}): ({_text(point)}), "
                    f"unit normal ({_text(normal)})")
            return line, point, None
        t = float(read_numbers(text, (1,), "t")[0])
        lo, hi = geometry.domain
        if geometry.mode != "closed" and not lo <= t <= hi:
            raise SplineError(f"t: must be in the domain [{lo:g}, {hi:g}], got {t:g}")
        d = geometry.derivatives([t], 1)[:, 0]
        tangent = d[1] / np.linalg.norm(d[1]) if np.linalg.norm(d[1]) > 0 else d[1]
        line = f"{obj.name} at t = {t!r}: ({_text(d[0])}), unit tangent ({_text(tangent)})"
        return line, pad3(d[0][None])[0], None


def build(ctx: EditorContext) -> tuple[Feature, Inquiry]:
    inquiry = Inquiry(ctx)
    specs = []
    for menu, rule in (("Curve", "curve"), ("Surface", "surface")):
        when = CURVE if rule == "curve" else SURFACE
        specs += [ActionSpec(f"{rule}.closest_point", f"{menu}/Analyze", "Closest &Point…", inquiry.closest, None,
                             f"The point of the current {rule} nearest a typed point, marked, with its parameter "
                             "and distance (written to Results)", when, section="inquire"),
                  ActionSpec(f"{rule}.evaluate", f"{menu}/Analyze", "&Evaluate at Parameter…", inquiry.evaluate, None,
                             f"The point of the current {rule} at typed parameters, marked, with its "
                             f"{'tangent' if rule == 'curve' else 'normal'} (written to Results)", when,
                             section="inquire")]
    return Feature(actions=specs, reset=inquiry.close, close=inquiry.close), inquiry
