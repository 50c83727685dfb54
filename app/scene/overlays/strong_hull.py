"""The strong convex hull of the selected curve: each span lies in the hull of its p + 1
control points (the strong convex hull property, The NURBS Book §2.2 P2.4 and §4.2), drawn
translucent; the active span (the one holding the construction's parameter) stronger.

All hulls share one mesh whose points are every span's p + 1 supporting control points (so a
frame moves them with one gather); an update recomputes only the cells of the spans whose points
changed (p + 1 spans per moved point, found by comparing with the points last drawn), so a drag
on a long curve costs a few Qhull calls per frame.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from app.scene import style
from app.scene.meshes import hull_mesh
from core.analysis.hull import Hull, convex_hull
from core.design.model import CurveObject
from core.geometry.points import pad3

from .base import CurveOverlay

ACTIVE_OPACITY = 0.45


def hull_cells(hull: Hull, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(triangles (t, 3), segments (s, 2)) of one hull, indexing the rows of ``inputs`` it was
    made from (a hull's vertices are copies of input rows, so the nearest row is the row)."""
    verts = pad3(hull.vertices)
    rows = np.argmin(np.linalg.norm(verts[:, None, :] - pad3(inputs)[None, :, :], axis=2), axis=1)
    tris = rows[hull.triangles] if hull.kind in ("polyhedron", "polygon") else np.empty((0, 3), np.intp)
    segs = rows[None, :2] if hull.kind == "segment" else np.empty((0, 2), np.intp)
    return tris, segs


def cell_array(cells: list[np.ndarray], size: int) -> np.ndarray:
    """VTK cell array of cells of ``size`` points each, stacked."""
    stacked = np.concatenate(cells) if cells else np.empty((0, size), np.intp)
    return np.column_stack([np.full(len(stacked), size), stacked]).ravel()


def affected_spans(spans: np.ndarray, degree: int, changed_rows: np.ndarray) -> np.ndarray:
    """Positions in ``spans`` of the spans whose p + 1 supporting (wrapped) control points
    include a changed row."""
    support = (changed_rows[None, :] >= spans[:, None] - degree) & (changed_rows[None, :] <= spans[:, None])
    return np.flatnonzero(support.any(axis=1))


class StrongHullOverlay(CurveOverlay):
    """Every span's hull in one translucent mesh, the active span's in a second one."""

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.fraction = 0.5
        self.active_span = -1                    # the knot span index of the active span
        self.span_count = 0
        self.hulls_mesh = pv.PolyData(np.zeros((1, 3)))
        self.active_mesh = pv.PolyData(np.zeros((1, 3)))
        self._tris: list[np.ndarray] = []        # per span: its hull's triangles (mesh point ids)
        self._segs: list[np.ndarray] = []        # per span: a segment when its points are collinear
        self._structure: Any = None              # what the cached pieces belong to
        self._points = np.empty((0, 3))          # the wrapped control points they were made from
        self._active_key: Any = None             # the active span and its points, as last drawn

    def _show_cells(self, slots: np.ndarray, cells_changed: bool) -> None:
        mesh = self.hulls_mesh
        if mesh.n_points == len(slots):          # a drag: the same points moved, some spans' cells anew
            mesh.points = slots
            if cells_changed:
                mesh.faces = cell_array(self._tris, 3)
                mesh.lines = cell_array(self._segs, 2)
            return
        fresh = pv.PolyData(slots)
        fresh.faces = cell_array(self._tris, 3)
        fresh.lines = cell_array(self._segs, 2)
        mesh.copy_from(fresh)

    def set_fraction(self, fraction: float) -> None:
        """The active span is the one holding this fraction of the domain."""
        self.fraction = float(np.clip(fraction, 0.0, 1.0))
        self._sync()

    #: whether the construction at t is shown: only then is its span marked
    construction_shown = False

    def set_construction_shown(self, on: bool) -> None:
        self.construction_shown = bool(on)
        self._sync()

    def _build(self) -> None:
        self._add("hulls", self.hulls_mesh, color="#7f7f7f", opacity=style.HULL_OPACITY,
                  show_edges=True, edge_color="#7f7f7f", line_width=1)
        self._add("active", self.active_mesh, color="#17becf", opacity=ACTIVE_OPACITY,
                  show_edges=True, edge_color="#17becf", line_width=2)

    def _update(self, obj: CurveObject) -> None:
        curve = obj.curve
        p, spans = curve.degree, curve.span_basis.spans
        points = pad3(curve.wrapped_control_points)
        gather = (spans[:, None] - p + np.arange(p + 1)[None, :]).ravel()    # span k's points: slot k
        structure = (curve.knots.tobytes(), p, points.shape)
        if structure != self._structure:
            redo = np.arange(len(spans))
            self._tris = [np.empty((0, 3), np.intp)] * len(spans)
            self._segs = [np.empty((0, 2), np.intp)] * len(spans)
        else:
            redo = affected_spans(spans, p, np.flatnonzero(np.any(points != self._points, axis=1)))
        for k in redo:
            inputs = points[spans[k] - p: spans[k] + 1]
            tris, segs = hull_cells(convex_hull(inputs), inputs)
            self._tris[k], self._segs[k] = tris + k * (p + 1), segs + k * (p + 1)
        self._structure, self._points, self.span_count = structure, points.copy(), len(spans)
        self._show_cells(points[gather], bool(len(redo)))
        a, b = curve.domain
        self.active_span = int(curve.direction.spans(curve.parameters([a + self.fraction * (b - a)]))[0])
        span_points = pad3(points[self.active_span - p: self.active_span + 1])
        active_key = (self.active_span, span_points.tobytes())
        if active_key != self._active_key:         # a drag elsewhere leaves the active hull as it is
            self.active_mesh.copy_from(hull_mesh(convex_hull(span_points)))
            self._active_key = active_key
        if "active" in self.actors:
            self.actors["active"].SetVisibility(self.construction_shown)
