"""Curve › Curve to curve commands without options: Join (one undo step: the joined curve added,
its pieces removed), Intersect (the points in the status line and marked in the view until the
selection changes) and Continuity Check (the G0 / G1 / G2 deviations at the two curves' nearest
ends, in the status line and a message)."""
from __future__ import annotations

import numpy as np
from PyQt6.QtWidgets import QMessageBox

from core import SplineError, continuity, intersect, join
from core.design.model import CurveObject
from core.geometry.points import pad3

from app.editor import EditorContext
from app.model.commands import AddObject, RemoveObject
from app.scene.sketch import Sketch

from .commands import _geometries, sources_for
from .curve_families import nearest_ends
from .surface_families import size

MARKS = "intersections"
#: the relative gap two ends may have and still be joined
JOIN_TOLERANCE = 1e-6


def format_point(p: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in pad3(np.atleast_2d(p))[0]) + ")"


class CurveChecks:
    """Join, Intersect and Continuity Check on the selected curves of ``ctx``."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self._sketch: Sketch | None = None
        self.marked: np.ndarray | None = None
        ctx.doc.selection_changed.connect(self.unmark)

    def join(self) -> None:
        sources = sources_for(self.ctx, 2, None)
        if sources is None:
            return
        curves = _geometries(sources)
        try:
            joined = join(curves, JOIN_TOLERANCE * size(curves))
        except SplineError as error:
            self.ctx.messages.show_error("Join", [str(error)])
            return
        names = ", ".join(obj.name for _, obj in sources)
        text = f"Join {names}"
        undo, doc = self.ctx.undo, self.ctx.doc
        undo.beginMacro(text)
        for object_id, _ in sources:
            undo.push(RemoveObject(doc, object_id))
        undo.push(AddObject(doc, CurveObject(doc.unique_name("Joined"), joined), text))
        undo.endMacro()
        self.ctx.notify(f"{text}: one curve of degree {joined.degree} with {len(sources) - 1} joint(s)")

    def intersect(self) -> None:
        sources = sources_for(self.ctx, 2, 2)
        if sources is None:
            return
        a, b = _geometries(sources)
        try:
            found = intersect(a, b)
        except SplineError as error:
            self.ctx.messages.show_error("Intersect", [str(error)])
            return
        names = f"{sources[0][1].name} and {sources[1][1].name}"
        if not found:
            self.unmark()
            self.ctx.notify(f"{names} do not intersect")
            return
        points = pad3(np.array([p for _, _, p in found], float))
        self.mark(points)
        listed = "; ".join(f"{format_point(p)} at s = {s:.9g}, t = {t:.9g}" for s, t, p in found)
        self.ctx.notify(f"{len(found)} intersection{'s' if len(found) > 1 else ''} of {names}: {listed}")

    def mark(self, points: np.ndarray) -> None:
        if self._sketch is None:
            self._sketch = Sketch(self.ctx.plotter)
        self._sketch.points(MARKS, points, color="#d6336c", point_size=16, render_points_as_spheres=True)
        self.marked = points
        self.ctx.viewport.request_render()

    def unmark(self) -> None:
        if self._sketch is not None and self.marked is not None:
            self._sketch.points(MARKS, None)
            self.ctx.viewport.request_render()
        self.marked = None

    def check_continuity(self) -> None:
        sources = sources_for(self.ctx, 2, 2)
        if sources is None:
            return
        a, b = _geometries(sources)
        end_a, end_b = nearest_ends(a, b)
        try:
            c = continuity(a, end_a, b, end_b)
        except SplineError as error:
            self.ctx.messages.show_error("Continuity check", [str(error)])
            return
        scale = size([a, b])
        level = c.level(distance=1e-9 * scale, angle=1e-9, curvature=1e-9 / scale)
        text = (f"{sources[0][1].name} ({end_a}) to {sources[1][1].name} ({end_b}): G0 gap {c.g0:.3g}, "
                f"G1 angle {np.degrees(c.g1):.3g}°, G2 curvature difference {c.g2:.3g} — {level}")
        self.last = (end_a, end_b, c, level)
        self.ctx.notify(text)
        box = QMessageBox(QMessageBox.Icon.Information, "Continuity check", text, QMessageBox.StandardButton.Ok,
                          self.ctx.parent)
        box.setObjectName("continuity")
        box.open()

    def reset(self) -> None:
        self.unmark()

    def close(self) -> None:
        if self._sketch is not None:
            self._sketch.clear()
