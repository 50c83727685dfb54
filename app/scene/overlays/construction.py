"""Construction at t: the de Boor triangle of a B-spline or NURBS curve (seed 001; The NURBS
Book A5.1 specialised to evaluation, ``core.geometry.bezier.de_boor``), or de Casteljau's triangle of a
Bézier curve (A1.3, ``core.geometry.bezier.de_casteljau``), drawn level by level and coloured by level,
with the point C(t), its tangent and the active span's p + 1 control points highlighted."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from PyQt6.QtCore import pyqtSignal

from app.scene import style
from app.scene.meshes import polyline
from core.design.model import CurveObject
from core.geometry.bezier import de_boor, de_casteljau
from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3

from .base import CurveOverlay

LEVEL_COLORMAP = "plasma"
POINT_COLOR = "#d62728"
TANGENT_COLOR = "#2ca02c"
SPAN_COLOR = "#17becf"
TANGENT_FRACTION = 0.25      # the tangent is drawn this fraction of the control points' size long


def is_bezier(curve: BSplineCurve) -> bool:
    """One polynomial piece on clamped knots (n = p + 1): de Casteljau applies directly."""
    p, t = curve.degree, curve.knots
    return (curve.mode != "closed" and curve.control_points.shape[0] == p + 1
            and bool(np.all(t[: p + 1] == t[0])) and bool(np.all(t[-p - 1:] == t[-1])))


def construction_levels(curve: BSplineCurve, t: float) -> list[np.ndarray]:
    """The levels of the construction at ``t`` (3-D rows): de Casteljau at the local parameter
    of a Bézier curve, de Boor's triangle otherwise. ``levels[0]`` are the active span's p + 1
    control points, ``levels[-1][0]`` is C(t)."""
    if is_bezier(curve):
        a, b = curve.domain
        weights = curve.weights if curve.is_rational else None
        levels = de_casteljau(curve.control_points, (t - a) / (b - a), weights)
    else:
        levels = de_boor(curve, t)
    return [pad3(level) for level in levels]


def triangle_mesh(levels: list[np.ndarray]) -> pv.PolyData:
    """All the construction's points, one polyline per level, the level as point scalars."""
    points = np.vstack(levels)
    cells, start = [], 0
    for level in levels:
        k = level.shape[0]
        if k > 1:
            cells.append(np.concatenate([[k], np.arange(start, start + k)]))
        start += k
    mesh = pv.PolyData(points)
    if cells:
        mesh.lines = np.concatenate(cells)
    mesh.point_data["level"] = np.repeat(np.arange(len(levels), dtype=float), [len(lv) for lv in levels])
    return mesh


class ConstructionOverlay(CurveOverlay):
    """The construction at the parameter ``fraction`` of the selected curve's domain."""

    #: the fraction of the domain (0..1) after each change of the parameter
    parameter_changed = pyqtSignal(float, arguments=["fraction"])

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.fraction = 0.5
        self.levels: list[np.ndarray] = []
        self.tangent = np.zeros(3)               # unit tangent at C(t) (0 where the speed vanishes)
        self.triangle = triangle_mesh([np.zeros((1, 3))])
        self.span_points = pv.PolyData(np.zeros((1, 3)))
        self.point = pv.PolyData(np.zeros((1, 3)))
        self.tangent_line = polyline(np.zeros((2, 3)))

    def set_fraction(self, fraction: float) -> None:
        self.fraction = float(np.clip(fraction, 0.0, 1.0))
        self._sync()
        self.parameter_changed.emit(self.fraction)

    def parameter(self, curve: BSplineCurve) -> float:
        a, b = curve.domain
        return a + self.fraction * (b - a)

    def _build(self) -> None:
        self._add("triangle", self.triangle, scalars="level", cmap=LEVEL_COLORMAP, line_width=2.5,
                  point_size=style.KNOT_SIZE + 2, render_points_as_spheres=True, show_scalar_bar=False)
        self._add("span", self.span_points, color=SPAN_COLOR, point_size=style.SELECTED_SIZE,
                  render_points_as_spheres=True, opacity=0.6)
        self._add("point", self.point, color=POINT_COLOR, point_size=style.SELECTED_SIZE,
                  render_points_as_spheres=True)
        self._add("tangent", self.tangent_line, color=TANGENT_COLOR, line_width=3.0)

    def _update(self, obj: CurveObject) -> None:
        curve = obj.curve
        t = self.parameter(curve)
        self.levels = construction_levels(curve, t)
        mesh = triangle_mesh(self.levels)
        if self.triangle.n_points == mesh.n_points:
            self.triangle.points = mesh.points
        else:                                      # the degree changed: same VTK object, new cells
            self.triangle.copy_from(mesh)
        self.actors["triangle"].mapper.scalar_range = (0.0, max(len(self.levels) - 1, 1))
        _set_points(self.span_points, self.levels[0])
        c = self.levels[-1]
        self.point.points = c
        speed = pad3(curve.derivatives([t], 1)[1])[0]
        norm = float(np.linalg.norm(speed))
        self.tangent = speed / norm if norm > 0 else np.zeros(3)
        pts = obj.points3d()
        length = TANGENT_FRACTION * float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
        self.tangent_line.points = np.vstack([c[0] - length * self.tangent, c[0] + length * self.tangent])


def _set_points(mesh: pv.PolyData, points: np.ndarray) -> None:
    if mesh.n_points == len(points):
        mesh.points = points
    else:
        mesh.copy_from(pv.PolyData(points))
