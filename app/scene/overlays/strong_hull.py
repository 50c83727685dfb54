"""The strong convex hull of the selected curve: each span lies in the hull of its p + 1
control points (the strong convex hull property, The NURBS Book §2.2 P2.4 and §4.2), drawn
translucent; the active span (the one holding the construction's parameter) stronger.

An update recomputes only the hulls of the spans whose control points changed (p + 1 per moved
point, found by comparing with the points last drawn) and reassembles one mesh from the cached
pieces, so a drag on a long curve costs a few Qhull calls per frame.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from core.design import CurveObject
from core.hull import Hull, convex_hull
from core.points import pad3

from .. import style
from ..meshes import hull_mesh
from .base import CurveOverlay

ACTIVE_OPACITY = 0.45
EMPTY = np.empty((0, 3))


def hull_pieces(hull: Hull) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(vertices (k, 3), triangles (t, 3), segments (s, 2)) of one hull, local indices."""
    verts = pad3(hull.vertices)
    tris = hull.triangles if hull.kind in ("polyhedron", "polygon") else np.empty((0, 3), np.intp)
    segs = np.array([[0, 1]]) if hull.kind == "segment" else np.empty((0, 2), np.intp)
    return verts, tris, segs


def assemble(pieces: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> pv.PolyData:
    """One mesh of many hulls: their vertices stacked, their cells offset."""
    counts = np.array([p[0].shape[0] for p in pieces])
    offsets = np.concatenate([[0], np.cumsum(counts)[:-1]])
    points = np.vstack([p[0] for p in pieces]) if pieces else EMPTY
    tris = np.vstack([p[1] + o for p, o in zip(pieces, offsets)] + [np.empty((0, 3), np.intp)])
    segs = np.vstack([p[2] + o for p, o in zip(pieces, offsets)] + [np.empty((0, 2), np.intp)])
    mesh = pv.PolyData(points if len(points) else np.zeros((1, 3)))
    if len(tris):
        mesh.faces = np.column_stack([np.full(len(tris), 3), tris]).ravel()
    if len(segs):
        mesh.lines = np.column_stack([np.full(len(segs), 2), segs]).ravel()
    return mesh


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
        self._pieces: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        self._structure: Any = None              # what the cached pieces belong to
        self._points = np.empty((0, 3))          # the wrapped control points they were made from

    def set_fraction(self, fraction: float) -> None:
        """The active span is the one holding this fraction of the domain."""
        self.fraction = float(np.clip(fraction, 0.0, 1.0))
        self._sync()

    def _build(self) -> None:
        self._add("hulls", self.hulls_mesh, color="#7f7f7f", opacity=style.HULL_OPACITY,
                  show_edges=True, edge_color="#7f7f7f", line_width=1)
        self._add("active", self.active_mesh, color="#17becf", opacity=ACTIVE_OPACITY,
                  show_edges=True, edge_color="#17becf", line_width=2)

    def _update(self, obj: CurveObject) -> None:
        curve = obj.curve
        p, spans = curve.degree, curve.span_basis.spans
        points = curve.wrapped_control_points
        structure = (curve.knots.tobytes(), p, points.shape)
        if structure != self._structure or len(self._pieces) != len(spans):
            redo = np.arange(len(spans))
            self._pieces = [(EMPTY, np.empty((0, 3), np.intp), np.empty((0, 2), np.intp))] * len(spans)
        else:
            redo = affected_spans(spans, p, np.flatnonzero(np.any(points != self._points, axis=1)))
        for k in redo:
            self._pieces[k] = hull_pieces(convex_hull(points[spans[k] - p: spans[k] + 1]))
        self._structure, self._points, self.span_count = structure, points.copy(), len(spans)
        self.hulls_mesh.copy_from(assemble(self._pieces))
        a, b = curve.domain
        self.active_span = int(curve.direction.spans(curve.parameters([a + self.fraction * (b - a)]))[0])
        span_points = pad3(points[self.active_span - p: self.active_span + 1])
        self.active_mesh.copy_from(hull_mesh(convex_hull(span_points)))
