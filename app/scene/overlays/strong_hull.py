"""The strong convex hull of the selected curve: each span lies in the hull of its p + 1
control points (``core.hull.strong_convex_hulls``), drawn translucent; the active span (the one
holding the construction's parameter) stronger."""
from __future__ import annotations

import numpy as np
import pyvista as pv

from core.design import CurveObject
from core.hull import convex_hull, strong_convex_hulls
from core.points import pad3

from .. import style
from ..meshes import hull_mesh
from .base import CurveOverlay

ACTIVE_OPACITY = 0.45


def merged_hulls(meshes: list[pv.PolyData]) -> pv.PolyData:
    return meshes[0].merge(meshes[1:], merge_points=False) if len(meshes) > 1 else meshes[0]


class StrongHullOverlay(CurveOverlay):
    """Every span's hull in one translucent mesh, the active span's in a second one."""

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.fraction = 0.5
        self.active_span = -1                    # the knot span index of the active span
        self.span_count = 0
        self.hulls_mesh = pv.PolyData(np.zeros((1, 3)))
        self.active_mesh = pv.PolyData(np.zeros((1, 3)))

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
        hulls = strong_convex_hulls(curve)
        self.span_count = len(hulls)
        self.hulls_mesh.copy_from(merged_hulls([hull_mesh(h) for h in hulls]))
        a, b = curve.domain
        u = curve.parameters([a + self.fraction * (b - a)])
        self.active_span = int(curve.direction.spans(u)[0])
        p = curve.degree
        span_points = pad3(curve.wrapped_control_points[self.active_span - p: self.active_span + 1])
        self.active_mesh.copy_from(hull_mesh(convex_hull(span_points)))
