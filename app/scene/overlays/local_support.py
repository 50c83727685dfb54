"""Local support of the selected control point (or, while none is selected, of the hovered one):
the part of the model it moves.

P_i is weighted by N_i,p, which is non-zero only on [t_i, t_{i+p+1}) (The NURBS Book §2.2, P2.1
"local support"), so moving P_i changes the curve there and nowhere else. The overlay draws that
part of the curve thicker in a highlight colour; for a surface point P_ij the patch
[u_i, u_{i+p+1}) × [v_j, v_{j+q+1}) is outlined on the surface. A closed direction's first p
points are stored twice (wrapped), so their support is two intervals meeting at the seam.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from core.design.model import CurveObject, SurfaceObject, TrimmedSurfaceObject, point_of
from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.points import pad3
from core.geometry.sampling import span_samples
from core.geometry.surface import BSplineSurface
from core.geometry.surface_basis import stored_functions

from .base import CurveOverlay

SUPPORT_COLOR = "#e6550d"
SUPPORT_WIDTH = 7.0
PER_SPAN = 24            # samples per knot span along the highlighted part
TRIM_TOLERANCE = 1e-4    # the trim loops' chordal tolerance in (u, v), a share of the domain


def support_intervals(direction: Direction, index: int) -> list[tuple[float, float]]:
    """[t_i, t_{i+p+1}] of each stored function of point ``index``, clipped to the domain;
    empty pieces (a support wholly outside the domain) left out."""
    t, p = direction.knots, direction.degree
    low, high = direction.domain
    pieces = [(max(float(t[f]), low), min(float(t[f + p + 1]), high)) for f in stored_functions(direction, index)]
    return [(lo, hi) for lo, hi in pieces if hi > lo]


def interval_samples(direction: Direction, interval: tuple[float, float], per_span: int = PER_SPAN) -> np.ndarray:
    """The display samples of ``direction`` in the closed interval (whose ends are breakpoints,
    so both ends are samples)."""
    samples = span_samples(direction, per_span)
    return samples[(samples >= interval[0]) & (samples <= interval[1])]


def polylines_mesh(pieces: list[np.ndarray], closed: bool = False) -> pv.PolyData:
    """One mesh of several polylines (one line cell each; ``closed`` repeats each first point)."""
    cells, start = [], 0
    for piece in pieces:
        ids = np.arange(start, start + len(piece))
        ids = np.append(ids, start) if closed else ids
        cells.append(np.concatenate([[ids.size], ids]))
        start += len(piece)
    if not cells:
        return pv.PolyData(np.zeros((1, 3)))
    return pv.PolyData(pad3(np.vstack(pieces)), lines=np.concatenate(cells))    # no vertex cells (meshes.polyline)


def curve_support(curve: BSplineCurve, index: int) -> tuple[list[tuple[float, float]], list[np.ndarray]]:
    """The intervals of point ``index`` and the curve's points along each."""
    intervals = support_intervals(curve.direction, index)
    return intervals, [curve.evaluate(interval_samples(curve.direction, iv)) for iv in intervals]


def rectangle_outline(surface: BSplineSurface, us: np.ndarray, vs: np.ndarray) -> np.ndarray:
    """The boundary of the patch ``us`` × ``vs`` on the surface, counter-clockwise in (u, v),
    each corner once."""
    bottom = surface.evaluate(us, vs[:1])[:, 0]
    right = surface.evaluate(us[-1:], vs)[0]
    top = surface.evaluate(us, vs[-1:])[::-1, 0]
    left = surface.evaluate(us[:1], vs)[0, ::-1]
    return np.vstack([bottom[:-1], right[:-1], top[:-1], left[:-1]])


def surface_support(surface: BSplineSurface, key: tuple[int, int]) -> tuple[list[tuple], list[np.ndarray]]:
    """The (u interval, v interval) rectangles of net point ``key`` and their outlines."""
    du, dv = surface.directions
    rectangles = [(iu, iv) for iu in support_intervals(du, key[0]) for iv in support_intervals(dv, key[1])]
    outlines = [rectangle_outline(surface, interval_samples(du, iu), interval_samples(dv, iv))
                for iu, iv in rectangles]
    return rectangles, outlines


def trimmed_support_uv(trimmed: Any, rectangles: list[tuple], tolerance: float) -> list[np.ndarray]:
    """The sides of the support rectangles in (u, v), cut to a trimmed surface's trimmed part
    (:func:`core.trim.isolines.trimmed_isolines` on each side's span): the outline is drawn only
    where the surface is."""
    from core.trim.isolines import trimmed_isolines

    du, dv = trimmed.surface.directions
    pieces: list[np.ndarray] = []
    for iu, iv in rectangles:
        us, vs = interval_samples(du, iu), interval_samples(dv, iv)
        for axis, constants, running, span in ((1, [iv[0], iv[1]], us, iu), (0, [iu[0], iu[1]], vs, iv)):
            pieces += trimmed_isolines(trimmed, constants, running, axis, tolerance, span=span)
    return pieces


class LocalSupportOverlay(CurveOverlay):
    """The selected point's support on its curve (``intervals``) or surface (``rectangles``);
    while no point is selected, the hovered point's (``set_hovered``, from the scene's
    ``hover_changed``)."""

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.intervals: list[tuple[float, float]] = []
        self.rectangles: list[tuple] = []
        self.mesh = pv.PolyData(np.zeros((1, 3)))
        self.hovered: tuple[int, Any] | None = None

    def set_hovered(self, object_id: int | None, key: Any) -> None:
        self.hovered = None if object_id is None else (object_id, key)
        if self.enabled and self.doc.selected_point is None:      # switched off: nothing to redraw
            self._sync()

    def support_point(self) -> tuple[int, Any] | None:
        """(object id, key) of the point shown: the selected one, else the hovered one."""
        if self.doc.selected_id is not None and self.doc.selected_point is not None:
            return self.doc.selected_id, self.doc.selected_point
        return self.hovered

    def shown_object(self) -> Any:
        """The visible curve or surface of the selected (else hovered) point."""
        point = self.support_point()
        if point is None or point[0] not in self.doc:
            return None
        obj = self.doc.object(point[0])
        try:
            point_of(obj, point[1])
        except SplineError:                       # a hovered point deleted before the hover heard
            return None
        return obj if obj.display.visible and obj.directions else None    # a point object has no support

    def _object_changed(self, object_id: int, _keys: Any = None) -> None:
        point = self.support_point()
        if point is not None and object_id == point[0]:
            self._sync()

    def _trimmed_outline(self, obj: TrimmedSurfaceObject) -> list[np.ndarray]:
        """The outline cut to the trim; its (u, v) cut once per trim and rectangles (a drag of
        the point moves the surface, not the trim), then evaluated on the surface."""
        from core.trim.pointwise import point_derivatives

        key = (obj.outer, obj.inner, obj.surface.domain, tuple(self.rectangles))
        cached = getattr(self, "_trim_cut", None)
        if cached is None or not (cached[0][0] is key[0] and len(cached[0][1]) == len(key[1])
                                  and all(a is b for a, b in zip(cached[0][1], key[1])) and cached[0][2:] == key[2:]):
            tolerance = TRIM_TOLERANCE * obj.trimmed.domain_size
            cached = self._trim_cut = (key, trimmed_support_uv(obj.trimmed, self.rectangles, tolerance))
        return [point_derivatives(obj.surface, uv[:, 0], uv[:, 1])[0] for uv in cached[1]]

    def _build(self) -> None:
        self._add("support", self.mesh, color=SUPPORT_COLOR, line_width=SUPPORT_WIDTH,
                  render_lines_as_tubes=True)

    def _update(self, obj: CurveObject | SurfaceObject) -> None:
        self.target, key = self.support_point()   # type: ignore[misc]  # shown_object() checked it
        if isinstance(obj, CurveObject):
            self.intervals, pieces = curve_support(obj.curve, int(key))
            self.rectangles, closed = [], False
        else:
            self.rectangles, pieces = surface_support(obj.surface, (int(key[0]), int(key[1])))
            self.intervals, closed = [], True
            if isinstance(obj, TrimmedSurfaceObject) and not obj.trimmed.is_natural():
                pieces, closed = self._trimmed_outline(obj), False
        fresh = polylines_mesh(pieces, closed)
        if fresh.n_points == self.mesh.n_points and np.array_equal(fresh.lines, self.mesh.lines):
            self.mesh.points = fresh.points       # a drag: same cells, points moved in place
        else:
            self.mesh.copy_from(fresh)
