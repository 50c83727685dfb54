"""View › Measure: the distance between two points, the angle at the middle one of three, the
length of the current curve and of a piece of a curve between two picked points
(core.analysis.measure), shown in the status line.

With the right number of control points selected (click, Shift+click, in order), Distance and
Angle measure them at once. Otherwise they wait for clicks in the view, each landing on what is
under the cursor (a control point, a point on a curve or a surface, else the XY plane:
:mod:`app.interaction.point_pick`); Escape gives up. Curve Piece Length waits for two clicks on
one curve and measures the arc between their parameters; that arc (the piece of the curve, not
the chord between the clicks) is drawn highlighted until the next measurement.
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from app.actions import ALWAYS, CURVE, ActionSpec
from app.editor import EditorContext
from app.interaction.point_pick import PATH, Pick, PointPick
from app.results.feature import write
from app.scene import style
from core.analysis.measure import angle, curve_piece_length, distance
from core.errors import SplineError
from core.geometry.points import pad3
from core.geometry.sampling import span_samples

ORDINALS = ("first", "second", "third")
PIECE = "measure-piece"
PIECE_COLOR = "#d81b60"           # the pick marks' colour
#: samples per knot span of the drawn piece (the curve views draw 32 by default)
PIECE_PER_SPAN = 64


def piece_points(curve: Any, t0: float, t1: float, per_span: int = PIECE_PER_SPAN) -> np.ndarray:
    """Points (n, 3) on ``curve`` from t0 to t1 (t0 < t1): both ends and the span samples between,
    so the polyline follows the arc that is measured, not the chord."""
    params = span_samples(curve.direction, per_span)
    params = np.concatenate([[t0], params[(params > t0) & (params < t1)], [t1]])
    return pad3(curve.evaluate(params))


def _where(pick: Pick) -> str:
    return pick.kind if pick.kind != "plane" else "the plane"


class Measure:
    def __init__(self, ctx: EditorContext, picker: PointPick) -> None:
        self.ctx = ctx
        self.last: float | None = None
        self.picker = picker                  # the view's point-pick tool (the view feature's)

    def _selected(self, count: int) -> np.ndarray | None:
        doc = self.ctx.doc
        obj = doc.selected_object()
        keys = doc.selected_points
        if obj is None or len(keys) != count:
            return None
        return obj.points3d()[[obj.flat_of(k) for k in keys]]

    def _ask(self, count: int, what: str, done: Callable[[list[Pick]], None]) -> None:
        self._show_piece(None)
        self.picker.start(count, done, lambda n: f"{what}: click the {ORDINALS[n]} point (a control point, "
                          "a curve, a surface or the XY plane; Esc cancels)")

    def _say(self, text: str, value: float | None) -> None:
        self.last = value
        write(self.ctx, text)                   # the Results panel keeps it, copyable

    def distance(self) -> None:
        pts = self._selected(2)
        if pts is None:
            self._ask(2, "Distance", self._distance_of)
            return
        self._say(f"Distance {distance(pts[0], pts[1]):.6g}", distance(pts[0], pts[1]))

    def _distance_of(self, picks: list[Pick]) -> None:
        a, b = picks[0].point, picks[1].point
        value = distance(a, b)
        dx, dy, dz = np.abs(b - a)
        self._say(f"Distance {value:.6g} (dx {dx:.4g}, dy {dy:.4g}, dz {dz:.4g}) from {_where(picks[0])} "
                  f"to {_where(picks[1])}", value)

    def angle(self) -> None:
        pts = self._selected(3)
        if pts is None:
            self._ask(3, "Angle", lambda picks: self._angle_of(*(p.point for p in picks)))
            return
        self._angle_of(pts[0], pts[1], pts[2])

    def _angle_of(self, a: np.ndarray, vertex: np.ndarray, b: np.ndarray) -> None:
        try:
            value = angle(a, vertex, b, degrees=True)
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

    def piece_length(self) -> None:
        self._ask(2, "Curve piece length", self._piece_of)

    def _piece_of(self, picks: list[Pick]) -> None:
        a, b = picks
        if a.kind != "curve" or b.kind != "curve" or a.object_id != b.object_id:
            self._say("Curve piece length: both clicks must be on the same curve (nothing measured)", None)
            return
        assert a.param is not None and b.param is not None and a.object_id is not None
        obj = self.ctx.doc.object(a.object_id)
        curve: Any = obj.geometry                      # both picks are on this curve
        t0, t1 = sorted((a.param[0], b.param[0]))
        value = curve_piece_length(curve, t0, t1)
        self._show_piece(piece_points(curve, t0, t1))
        self._say(f"Length of {obj.name} from t = {t0:.4g} to {t1:.4g}: {value:.6g}", value)

    def _show_piece(self, points: np.ndarray | None) -> None:
        """The measured piece of the curve, highlighted (None: taken away); the chord between
        the two clicks is hidden while it shows."""
        sketch = self.picker.sketch
        sketch.line(PIECE, points, color=PIECE_COLOR, line_width=style.HIGHLIGHT_WIDTH)
        if points is not None:
            sketch.line(PATH, None)
            # pushed back in depth like a selected curve's halo: the curve's own line stays on top
            sketch.actors[PIECE].GetMapper().SetRelativeCoincidentTopologyLineOffsetParameters(0.0, 200.0)
        self.picker.ctx.request_render()

    def reset(self) -> None:
        self.picker.abort()
        self.picker.clear()
        self._show_piece(None)


def measure_specs(ctx: EditorContext, picker: PointPick) -> tuple[list[ActionSpec], Measure]:
    m = Measure(ctx, picker)
    return [ActionSpec("view.measure.distance", "View/Measure", "&Distance", m.distance, "Ctrl+Alt+D",
                       "Distance between two points: the two selected control points, or two clicks on "
                       "points, curves, surfaces or the XY plane", ALWAYS),
            ActionSpec("view.measure.angle", "View/Measure", "&Angle", m.angle, "Ctrl+Alt+A",
                       "Angle at the second of three points: three selected control points, or three clicks",
                       ALWAYS),
            ActionSpec("view.measure.length", "View/Measure", "Curve &Length", m.curve_length, "Ctrl+Alt+L",
                       "Length of the current curve (by arc length)", CURVE),
            ActionSpec("view.measure.piece", "View/Measure", "Curve &Piece Length", m.piece_length, "Ctrl+Alt+P",
                       "Length of a curve between two clicks on it", ALWAYS)], m
