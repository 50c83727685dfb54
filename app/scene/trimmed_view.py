"""Scene adapter of a trimmed surface: the surface view's net, points and overlays, with the
shaded mesh made of the trimmed part only (holes open, :mod:`core.trim.tessellate`) and the trim
loops drawn as curves on the surface.

The triangles are cut in (u, v) once per trim and sampling grid; a control point drag keeps
them and moves their vertices by one sparse product (:class:`TrimMeshEvaluator`), the trim edges
with them, so only the object whose point moves is re-evaluated and nothing is cut again. The
colourings (curvature, zebra, checker) are fields on the same vertices, so they show only the
trimmed part, and Fit frames only what is drawn. The isolines are cut at the loops (their ends
on the exact pcurves) and the normals drawn only at grid points of the trimmed part.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from core.analysis.differential import surface_curvatures
from core.design.model import TrimmedSurfaceObject
from core.geometry.sampling import breakpoint_parameters
from core.trim.classify import contains
from core.trim.edges import loop_edges
from core.trim.isolines import trimmed_isolines
from core.trim.tessellate import TrimMeshEvaluator, TrimTessellation, tessellate

from .surface_shading import zebra_field
from .surface_view import SurfaceView

#: the loops' chordal tolerance in (u, v), as a share of the smallest grid step drawn
TRIM_SAMPLING = 0.05
EDGE_WIDTH = 2.5
EDGE_COLOR = "#303030"


class TrimmedSurfaceView(SurfaceView):
    """Draws a :class:`TrimmedSurfaceObject`; see the module docstring."""

    obj: TrimmedSurfaceObject

    def __init__(self, plotter: Any, obj: TrimmedSurfaceObject) -> None:
        self._tessellation: TrimTessellation | None = None
        self._key: tuple[Any, ...] | None = None
        self._evaluator: TrimMeshEvaluator | None = None
        self._edge_cells = np.zeros(0, np.int64)
        self._iso_cache: tuple[Any, ...] | None = None
        self._normal_cache: tuple[Any, ...] | None = None
        self.edges_mesh = pv.PolyData()
        super().__init__(plotter, obj)
        self.actors["trim"] = plotter.add_mesh(self.edges_mesh, color=EDGE_COLOR, line_width=EDGE_WIDTH,
                                               pickable=False, reset_camera=False, render=False)
        self.apply_display(obj)

    # ------------------------------------------------------------------ the trimmed mesh
    def _tessellated(self, obj: TrimmedSurfaceObject) -> TrimTessellation:
        u, v = self.params
        key = (obj.outer, obj.inner, obj.surface.domain, u.tobytes(), v.tobytes())
        if self._tessellation is None or self._key is None or not _same_key(self._key, key):
            step = min(float(np.min(np.diff(u))), float(np.min(np.diff(v))))
            self._tessellation = tessellate(obj.trimmed, u, v, TRIM_SAMPLING * step)
            self._key = key
            edges = loop_edges(obj.trimmed, TRIM_SAMPLING * step)
            self._edge_uv = np.vstack([e.uv for e in edges])
            counts = [e.uv.shape[0] for e in edges]
            starts = np.cumsum([0] + counts[:-1])
            self._edge_cells = np.concatenate([np.concatenate([[n], s + np.arange(n)]) for n, s in zip(counts, starts)])
            self._evaluator = None
        return self._tessellation

    def _display_samples(self, obj: Any) -> None:
        tess = self._tessellated(obj)
        surface = obj.surface
        if self._evaluator is None or not self._evaluator.matches(surface):
            self._evaluator = TrimMeshEvaluator(surface, np.vstack([tess.uv, self._edge_uv]))
        points, normals = self._evaluator.evaluate(surface)
        n = tess.uv.shape[0]
        mesh = self.surface_mesh
        if mesh.n_points != n or self._mesh_shape != ("trim", id(tess)):
            mesh.point_data.clear()
            mesh.points = points[:n]
            mesh.faces = np.column_stack([np.full(tess.triangles.shape[0], 3), tess.triangles]).ravel()
            self._mesh_shape = ("trim", id(tess))                    # type: ignore[assignment]
        else:
            mesh.points = points[:n]
        edge_points = points[n:]
        if self.edges_mesh.n_points == edge_points.shape[0] and self.edges_mesh.n_lines:
            self.edges_mesh.points = edge_points
        else:
            self.edges_mesh.copy_from(pv.PolyData(edge_points, lines=self._edge_cells))
        self._set_trim_point_data(obj, normals[:n], tess)

    def _set_trim_point_data(self, obj: TrimmedSurfaceObject, normals: np.ndarray, tess: TrimTessellation) -> None:
        mesh = self.surface_mesh
        shading = np.where(np.isfinite(normals), normals, 0.0)
        mesh.point_data["Normals"] = shading
        mesh.point_data.active_normals_name = "Normals"
        mode = obj.display.color_mode
        uv = tess.uv
        if mode in ("gaussian", "mean"):
            mesh.point_data["curvature"] = self._curvature_at(obj, uv, mode)
        elif mode == "zebra":
            mesh.point_data["zebra"] = zebra_field(normals)
        elif mode == "checker":
            (u0, u1), (v0, v1) = obj.surface.domain
            tu, tv = (uv[:, 0] - u0) / (u1 - u0), (uv[:, 1] - v0) / (v1 - v0)
            mesh.active_texture_coordinates = np.column_stack([tu, tv])

    def _curvature_at(self, obj: TrimmedSurfaceObject, uv: np.ndarray, mode: str) -> np.ndarray:
        """The curvature on the grid (exact there), linear across a cell for the vertices the
        trim added inside cells (as the colours are interpolated across a triangle anyway)."""
        from scipy.interpolate import RegularGridInterpolator

        u, v = self.params
        gauss, mean = surface_curvatures(obj.surface, u, v)
        field = np.asarray(gauss if mode == "gaussian" else mean, float)
        values = RegularGridInterpolator((u, v), field, bounds_error=False, fill_value=None)(uv)
        return np.where(np.isfinite(values), values, np.nan)

    def _set_mesh_points(self, grid: np.ndarray) -> None:          # the grid is not drawn
        pass

    # ------------------------------------------------------------------ overlays cut to the trim
    def _trim_tolerance(self) -> float:
        u, v = self.params
        return TRIM_SAMPLING * min(float(np.min(np.diff(u))), float(np.min(np.diff(v))))

    def _isolines(self, obj: Any) -> pv.PolyData:
        """The isolines at the knots, cut at the trim loops (:func:`trimmed_isolines`): cut once
        per trim and sampling, their (u, v) then moved with the surface by one sparse product."""
        du, dv = obj.surface.directions
        u, v = self.params
        ku, kv = breakpoint_parameters(du), breakpoint_parameters(dv)
        key = (obj.outer, obj.inner, obj.surface.domain, u.tobytes(), v.tobytes(), ku.tobytes(), kv.tobytes())
        cached = self._iso_cache
        if cached is None or not _same_key(cached[0], key):
            tol = self._trim_tolerance()
            pieces = (trimmed_isolines(obj.trimmed, ku, v, 0, tol) + trimmed_isolines(obj.trimmed, kv, u, 1, tol))
            counts = [p.shape[0] for p in pieces]
            starts = np.cumsum([0] + counts[:-1])
            cells = (np.concatenate([np.concatenate([[n], s + np.arange(n)]) for n, s in zip(counts, starts)])
                     if pieces else np.zeros(0, np.int64))
            uv = np.vstack(pieces) if pieces else np.zeros((0, 2))
            cached = self._iso_cache = (key, uv, cells, None)
        key, uv, cells, evaluator = cached
        if uv.shape[0] == 0:
            return pv.PolyData()
        if evaluator is None or not evaluator.matches(obj.surface):
            evaluator = TrimMeshEvaluator(obj.surface, uv)
            self._iso_cache = (key, uv, cells, evaluator)
        return pv.PolyData(evaluator.evaluate(obj.surface)[0], lines=cells)

    def _normal_bases(self, obj: Any, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Normals only where the grid point is on the trimmed part (or its boundary)."""
        key = (obj.outer, obj.inner, obj.surface.domain, u.tobytes(), v.tobytes())
        cached = self._normal_cache
        if cached is None or not _same_key(cached[0], key):
            uu, vv = np.meshgrid(u, v, indexing="ij")
            inside = contains(obj.trimmed, uu.ravel(), vv.ravel(), tolerance=self._trim_tolerance())
            cached = self._normal_cache = (key, inside)
        return cached[1]

    # ------------------------------------------------------------------ display
    def apply_display(self, obj: Any) -> None:
        super().apply_display(obj)
        actor = self.actors.get("trim")
        if actor is not None:
            d = obj.display
            actor.SetVisibility(bool(d.visible and d.show_surface))

    def drawn_points(self) -> list[np.ndarray]:
        d = self.obj.display
        if not (d.show_surface or d.show_isolines):
            return []
        return [np.asarray(self.surface_mesh.points), np.asarray(self.edges_mesh.points)]


def _same_key(a: tuple[Any, ...], b: tuple[Any, ...]) -> bool:
    return a[0] is b[0] and len(a[1]) == len(b[1]) and all(x is y for x, y in zip(a[1], b[1])) and a[2:] == b[2:]
