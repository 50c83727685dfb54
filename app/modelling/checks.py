"""Curve › Curve to curve commands without options: Join (one undo step: the joined curve added,
its pieces removed), Intersect (the points in the Results panel and marked in the view until the
selection changes; Intersect, Make Points also adds each crossing as a point object, "intersection 1",
..., all in one undo step, as Rhino's Intersect does) and Continuity Check (the G0 / G1 / G2
deviations at the two curves' nearest ends, in the status line, a message and an overlay in the
view -- markers at the two ends and the figures beside them, Rhino's GCon -- until the selection
changes); Surface › Continuity
Check does the same for the nearest edges of two surfaces (G0 gap, G1 angle and G2 normal-curvature
difference, sampled along the edge)."""
from __future__ import annotations

from typing import cast

import numpy as np
from PyQt6.QtWidgets import QMessageBox

from app.editor import EditorContext
from app.model.commands import AddObject, RemoveObject
from app.results.feature import write
from app.scene.sketch import Sketch
from core import SplineError, continuity, intersect, join, nearest_edges, surface_continuity
from core.construct.boundary import end_point, nearest_ends
from core.design.model import PALETTE, CurveObject, PointDisplay, PointObject
from core.geometry.points import pad3
from core.geometry.surface import BSplineSurface
from core.ops.surface_continuity import edge_points

from .commands import _geometries, sources_for
from .echo_lines import join_line, refs
from .surface_families import size

MARKS = "intersections"
ENDS_MARKS, ENDS_TEXT = "continuity-ends", "continuity-text"
#: the relative gap two ends may have and still be joined
JOIN_TOLERANCE = 1e-6
#: the name and colour of the point objects Intersect, Make Points makes
POINT_NAME, POINT_COLOUR = "intersection", PALETTE[1]


def format_point(p: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.6g}" for x in pad3(np.atleast_2d(p))[0]) + ")"


class CurveChecks:
    """Join, Intersect and Continuity Check on the selected curves of ``ctx``."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self._sketch: Sketch | None = None
        self.marked: np.ndarray | None = None
        #: the overlay's text while a continuity result is shown, else None
        self.overlay_text: str | None = None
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
        names_in_line = refs(doc, [i for i, _ in sources])
        undo.beginMacro(text)
        for object_id, _ in sources:
            removed = RemoveObject(doc, object_id)
            removed.python = ""                        # covered by the join's line
            undo.push(removed)
        name = doc.unique_name("Joined")
        added = AddObject(doc, CurveObject(name, joined), text)
        added.python = join_line(names_in_line, name)
        undo.push(added)
        undo.endMacro()
        self.ctx.notify(f"{text}: one curve of degree {joined.degree} with {len(sources) - 1} joint(s)")

    def intersect(self, add_points: bool = False) -> None:
        """List (and mark) where the two selected curves cross; with ``add_points`` also add a
        point object at each crossing (one undo step for all of them)."""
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
            write(self.ctx, f"{names} do not intersect")
            return
        points = pad3(np.array([p for _, _, p in found], float))
        listed = "; ".join(f"{format_point(p)} at s = {s:.9g}, t = {t:.9g}" for s, t, p in found)
        added = ""
        if add_points:
            added = f" — added as {self.add_points(points)}"
        self.mark(points)                           # after the points are added: their selection unmarks
        write(self.ctx, f"{len(found)} intersection{'s' if len(found) > 1 else ''} of {names}: {listed}{added}")

    def add_points(self, points: np.ndarray) -> str:
        """A point object at each row of ``points`` (n, 3), named "intersection 1", ... (numbers
        already taken are skipped), as one undo step; the new points end up selected. Returns
        their names in words."""
        doc, undo = self.ctx.doc, self.ctx.undo
        taken, k, made = set(doc.names()), 1, []
        for point in points:
            while f"{POINT_NAME} {k}" in taken:
                k += 1
            made.append(PointObject(f"{POINT_NAME} {k}", tuple(point), PointDisplay(POINT_COLOUR)))
            taken.add(made[-1].name)
        before = set(doc.ids())
        text = f"Add {len(made)} intersection point{'s' if len(made) > 1 else ''}"
        undo.beginMacro(text)
        try:
            for obj in made:
                undo.push(AddObject(doc, obj, f"Add {obj.name}"))
        finally:
            undo.endMacro()
        doc.select_objects([i for i in doc.ids() if i not in before])
        return made[0].name if len(made) == 1 else f"{made[0].name} … {made[-1].name}"

    @property
    def sketch(self) -> Sketch:
        if self._sketch is None:
            self._sketch = Sketch(self.ctx.plotter)
        return self._sketch

    def mark(self, points: np.ndarray) -> None:
        self.sketch.points(MARKS, points, color="#d6336c", point_size=16, render_points_as_spheres=True)
        self.marked = points
        self.ctx.viewport.request_render()

    def unmark(self) -> None:
        if self._sketch is not None and (self.marked is not None or self.overlay_text is not None):
            self._sketch.points(MARKS, None)
            self._sketch.points(ENDS_MARKS, None)
            self._sketch.labels(ENDS_TEXT, None)
            self.ctx.viewport.request_render()
        self.marked = None
        self.overlay_text = None

    def overlay(self, ends: np.ndarray, text: str) -> None:
        """Markers at ``ends`` (n × 3) and ``text`` beside the first, until the selection changes."""
        self.unmark()
        self.sketch.points(ENDS_MARKS, ends, color="#f08c00", point_size=14, render_points_as_spheres=True)
        self.sketch.labels(ENDS_TEXT, ends[:1], [text], font_size=14, text_color="black", shape_color="#ffe8a8")
        self.overlay_text = text
        self.ctx.viewport.request_render()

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
        ends = np.vstack([end_point(a, end_a), end_point(b, end_b)])
        self.overlay(ends, f"G0 gap {c.g0:.3g} / G1 {np.degrees(c.g1):.3g}° / G2 {c.g2:.3g} — {level}")
        write(self.ctx, text)
        box = QMessageBox(QMessageBox.Icon.Information, "Continuity check", text, QMessageBox.StandardButton.Ok,
                          self.ctx.parent)
        box.setObjectName("continuity")
        box.open()

    def check_surfaces(self) -> None:
        """Surface › Continuity Check: the nearest edges of the first two selected surfaces."""
        doc = self.ctx.doc
        sources = [doc.object(i) for i in doc.selected_ids if i in doc and len(doc.object(i).directions) == 2][:2]
        if len(sources) < 2:
            self.ctx.notify("Select two surfaces first (Ctrl+click adds one)")
            return
        a, b = (cast(BSplineSurface, obj.geometry) for obj in sources)      # two directions: surfaces
        try:
            edge_a, edge_b = nearest_edges(a, b)
            c = surface_continuity(a, edge_a, b, edge_b)
        except SplineError as error:
            self.ctx.messages.show_error("Continuity check", [str(error)])
            return
        scale = float(np.linalg.norm(np.ptp(np.vstack([o.points3d() for o in sources]), axis=0))) or 1.0
        level = c.level(distance=1e-9 * scale, angle=1e-9, curvature=1e-9 / scale)
        self.last_surfaces = (edge_a, edge_b, c, level)
        worst = edge_points(a, edge_a, np.array([c.at]))[0]
        skipped = f" ({c.skipped} at a pole skipped)" if c.skipped else ""
        self.overlay(worst[None], f"G0 gap {c.g0:.3g} / G1 {np.degrees(c.g1):.3g}° / G2 {c.g2:.3g} — {level}")
        text = (f"{sources[0].name} ({edge_a}) to {sources[1].name} ({edge_b}), {c.samples} samples along the edge: "
                f"G0 gap {c.g0:.3g}, G1 angle {np.degrees(c.g1):.3g}°, G2 normal-curvature difference "
                f"{c.g2:.3g}{skipped} — {level}")
        write(self.ctx, text)
        box = QMessageBox(QMessageBox.Icon.Information, "Continuity check", text, QMessageBox.StandardButton.Ok,
                          self.ctx.parent)
        box.setObjectName("surface-continuity")
        box.open()

    def reset(self) -> None:
        self.unmark()

    def close(self) -> None:
        if self._sketch is not None:
            self._sketch.clear()

