"""View › Measure: the distance between two picked points, the angle at the middle one of three,
and the length of the current curve (core.analysis.measure), shown in the status line and in a
message. The points are the control points picked in the view (click, Shift+click to add), in
the order picked."""
from __future__ import annotations

import numpy as np

from core.analysis.measure import angle, curve_piece_length, distance
from core.errors import SplineError

from app.actions import CURVE, POINT, ActionSpec
from app.editor import EditorContext


class Measure:
    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.last: float | None = None

    def _picked(self, count: int, what: str) -> np.ndarray | None:
        doc = self.ctx.doc
        obj = doc.selected_object()
        keys = doc.selected_points
        if obj is None or len(keys) != count:
            self._say(f"{what}: pick {count} control points in the view (click, then Shift+click)", None)
            return None
        return obj.points3d()[[obj.flat_of(k) for k in keys]]

    def _say(self, text: str, value: float | None) -> None:
        self.last = value
        self.ctx.notify(text)

    def distance(self) -> None:
        pts = self._picked(2, "Distance")
        if pts is not None:
            self._say(f"Distance {distance(pts[0], pts[1]):.6g}", distance(pts[0], pts[1]))

    def angle(self) -> None:
        pts = self._picked(3, "Angle")
        if pts is None:
            return
        try:
            value = angle(pts[0], pts[1], pts[2], degrees=True)
        except SplineError as exc:
            self._say(f"Angle: {exc}", None)
            return
        self._say(f"Angle at the second point {value:.6g}°", value)

    def curve_length(self) -> None:
        obj = self.ctx.doc.selected_object()
        if obj is None or len(obj.directions) != 1:
            return
        lo, hi = obj.geometry.domain
        value = curve_piece_length(obj.geometry, lo, hi)
        self._say(f"Length of {obj.name}: {value:.6g}", value)


def measure_specs(ctx: EditorContext) -> tuple[list[ActionSpec], Measure]:
    m = Measure(ctx)
    return [ActionSpec("view.measure.distance", "View/Measure", "&Distance", m.distance, "Ctrl+Alt+D",
                       "Distance between the two picked control points", POINT),
            ActionSpec("view.measure.angle", "View/Measure", "&Angle", m.angle, "Ctrl+Alt+A",
                       "Angle at the second of three picked control points", POINT),
            ActionSpec("view.measure.length", "View/Measure", "Curve &Length", m.curve_length, "Ctrl+Alt+L",
                       "Length of the current curve (by arc length)", CURVE)], m
