"""Scene adapter of one surface: shaded surface (plain, curvature or checker colouring),
control net, net points, isoparametric lines at the knots, normals and convex hull."""
from __future__ import annotations

from functools import partial
from typing import Any

import numpy as np
import pyvista as pv

from core.analysis.differential import surface_curvatures
from core.analysis.hull import convex_hull
from core.design.model import SurfaceObject
from core.geometry.cache import SurfaceSampler
from core.geometry.sampling import DRAW_SURFACE_SAMPLES, breakpoint_parameters, drawn_per_span, span_samples

from . import style
from .colour_bar import ColourBarLayout
from .in_front import keep_in_front, push_back_in_2d
from .meshes import fit_marks, grid_lines, grid_normals, hull_mesh, quad_faces, show_vertices, update_grid_normals
from .object_view import ObjectView
from .quality import Detail, coarse_indices
from .screen_detail import POINTS_ABOVE, SURFACE_ABOVE, distinct_points, grid_steps, neighbour_gap, project_dense
from .surface_shading import ZEBRA_COLOURS, checker_texture, curvature_limits, zebra_field


class SurfaceView(ObjectView):
    """Draws a :class:`SurfaceObject` and follows its changes in place. A large surface shows
    every k-th sample row and column, k chosen for the screen (:mod:`.screen_detail`), larger
    while the user interacts; ``params`` are always those of the samples the mesh shows."""

    obj: SurfaceObject
    highlight = ("surface", "show_surface", "tint")           # a selected surface (ObjectView.set_highlighted)

    def __init__(self, plotter: Any, obj: SurfaceObject) -> None:
        super().__init__(plotter, obj)
        self._sampler: SurfaceSampler | None = None
        self._per_span = -1
        self._shading_normals = np.zeros((0, 0, 3))
        self._changed_block: tuple[np.ndarray, np.ndarray] | None = None
        self._steps = (1, 1)                         # between the sample rows and columns shown
        values = self._samples(obj)
        self._fit_grid()
        self.surface_mesh = pv.PolyData(values.reshape(-1, 3), faces=quad_faces(*values.shape[:2]))
        self._mesh_shape = (int(values.shape[0]), int(values.shape[1]))
        # quad cells of the grid sizes shown lately (the still and the moving one alternate)
        self._topologies: dict[tuple[int, int], Any] = {self._mesh_shape: self.surface_mesh.GetPolys()}
        self._show_samples(obj, values)
        net = obj.surface.control_net
        self.net_mesh = pv.PolyData(net.reshape(-1, 3), lines=self._net_cells(obj))
        self.points_mesh = pv.PolyData(net.reshape(-1, 3))
        self.selected_mesh = pv.PolyData(net[0, :1].reshape(-1, 3))
        self.selection_lines = pv.PolyData(net.reshape(-1, 3), lines=self._net_cells(obj))
        self.extras: dict[str, pv.PolyData] = {}
        self._texture = checker_texture()
        self._bar_title: str | None = None
        self._bar_layout: ColourBarLayout | None = None
        # the scene renders once per change (document_scene): adding a mesh must not render as well
        add = partial(plotter.add_mesh, render=False)
        self._add_surface_actor()
        self.actors["net"] = add(self.net_mesh, color=style.POLYGON_COLOR, line_width=style.POLYGON_WIDTH,
                                 pickable=False, reset_camera=False)
        self.actors["points"] = add(self.points_mesh, color=style.POINT_COLOR, point_size=style.POINT_SIZE - 2,
                                    render_points_as_spheres=True, pickable=True, reset_camera=False)
        self.actors["selection"] = add(self.selection_lines, color=style.HOVER_COLOR, line_width=3,
                                       pickable=False, reset_camera=False)
        self.actors["selected"] = add(self.selected_mesh, color=style.SELECTED_COLOR,
                                      point_size=style.SELECTED_SIZE, render_points_as_spheres=True,
                                      pickable=False, reset_camera=False)
        for key in ("net", "points", "selection", "selected"):
            keep_in_front(plotter, self.actors[key])
        self.set_selected(())
        self._fit_points()
        self.apply_display(obj)

    # ------------------------------------------------------------------ geometry
    def _samples(self, obj: SurfaceObject, moved: list[tuple[int, int]] | None = None) -> np.ndarray:
        s = obj.surface
        per_span = drawn_per_span(s.directions, obj.display.samples_per_span, DRAW_SURFACE_SAMPLES)
        sampler = self._sampler
        self._changed_block = None
        if sampler is not None and per_span == self._per_span and sampler.matches(s):
            if moved is None:
                sampler.evaluate(s)
            else:
                self._changed_block = sampler.update(s, moved)
        else:
            du, dv = s.directions
            self._sampler = sampler = SurfaceSampler(s, span_samples(du, per_span), span_samples(dv, per_span))
            self._per_span = per_span
        return sampler.values

    def _shown(self) -> tuple[np.ndarray, np.ndarray]:
        """Sample rows and columns the mesh shows (all, or every k-th one of a large surface)."""
        assert self._sampler is not None
        mu, mv = self._sampler.values.shape[:2]
        return coarse_indices(mu, self._steps[0]), coarse_indices(mv, self._steps[1])

    def _large(self) -> bool:
        assert self._sampler is not None
        mu, mv = self._sampler.values.shape[:2]
        return mu * mv > SURFACE_ABOVE

    def _fit_grid(self) -> None:
        """The steps between the sample rows and columns shown, for the current screen: at
        most one sample per span is left out of every ``samples_per_span``."""
        assert self._sampler is not None
        screen = self._detail.screen
        if screen is None or not self._large():
            self._steps = (1, 1)
        else:
            most = max(1, self._per_span)
            self._steps = grid_steps(screen, self._sampler.values, self._detail.spacing.surface, (most, most))

    def _fit_points(self) -> None:
        """Which net points are drawn: those the screen can tell apart (the mesh keeps all)."""
        screen = self._detail.screen
        projected = project_dense(screen, np.asarray(self.points_mesh.points))
        show_vertices(self.points_mesh, distinct_points(projected, self._detail.spacing.points))
        if "points" in self.actors:
            gap = neighbour_gap(screen, projected, self.obj.surface.control_net.shape[0])
            fit_marks(self.actors["points"], self.actors["net"], self.points_mesh.n_verts, gap,
                      self._detail.moving, style.POINT_SIZE - 2, style.POLYGON_WIDTH)

    def set_detail(self, detail: Detail) -> None:
        """A new screen or spacing (:mod:`.quality`): a large surface chooses its steps again."""
        assert self._sampler is not None
        self._detail = detail
        if self._large():
            steps = self._steps
            self._fit_grid()
            if steps != self._steps:
                self._display_samples(self.obj)            # samples and normals are current: no evaluation
                self._follow_curvature_range()
                self._refresh_extras(self.obj)
        if self.points_mesh.n_points > POINTS_ABOVE:
            self._fit_points()

    @property
    def params(self) -> tuple[np.ndarray, np.ndarray]:
        assert self._sampler is not None
        rows, cols = self._shown()
        return self._sampler.u.params[rows], self._sampler.v.params[cols]

    def _show_samples(self, obj: SurfaceObject, values: np.ndarray) -> None:
        """New samples (the sampler's full grid): shading normals, then the mesh."""
        self._update_normals(values)
        self._display_samples(obj)

    def _update_normals(self, values: np.ndarray) -> None:
        """Shading normals of the full grid, only around a drag's changed block when known: a
        coarser mesh shows some of them, so they stay current through a coarse drag too."""
        if self._changed_block is not None and self._shading_normals.shape == values.shape:
            update_grid_normals(self._shading_normals, values, *self._changed_block)
        else:
            self._shading_normals = grid_normals(values)
        self._changed_block = None

    def _display_samples(self, obj: SurfaceObject) -> None:
        assert self._sampler is not None
        values, normals = self._sampler.values, self._shading_normals
        rows, cols = self._shown()
        if rows.size < values.shape[0] or cols.size < values.shape[1]:
            values, normals = values[np.ix_(rows, cols)], normals[np.ix_(rows, cols)]
        self._set_mesh_points(values)
        self._set_point_data(obj, normals)

    def _set_mesh_points(self, grid: np.ndarray) -> None:
        """The mesh's points, in place; a new grid size reuses the quads made for it before."""
        mesh, shape = self.surface_mesh, (int(grid.shape[0]), int(grid.shape[1]))
        if shape == self._mesh_shape:
            mesh.points = grid.reshape(-1, 3)
            return
        self._mesh_shape = shape
        if shape not in self._topologies:
            if len(self._topologies) >= 2:
                self._topologies.clear()
            self._topologies[shape] = pv.CellArray(quad_faces(*shape))
        mesh.point_data.clear()                # arrays of the old size; _set_point_data sets them again
        mesh.points = grid.reshape(-1, 3)
        mesh.SetPolys(self._topologies[shape])

    def _follow_curvature_range(self) -> None:
        if self.obj.display.color_mode in ("gaussian", "mean") and "surface" in self.actors:
            # the curvature array was refreshed in place; only its colour range follows
            field = np.asarray(self.surface_mesh.point_data["curvature"])
            self.actors["surface"].mapper.scalar_range = tuple(curvature_limits(field))

    @staticmethod
    def _net_cells(obj: SurfaceObject) -> np.ndarray:
        mu, mv = obj.surface.mode
        return grid_lines(obj.surface.control_net, mu == "closed", mv == "closed")

    def _set_point_data(self, obj: SurfaceObject, normals: np.ndarray) -> None:
        mesh = self.surface_mesh
        mesh.point_data["Normals"] = normals.reshape(-1, 3)
        mesh.point_data.active_normals_name = "Normals"
        mode = obj.display.color_mode
        if mode in ("gaussian", "mean"):
            u, v = self.params
            gauss, mean = surface_curvatures(obj.surface, u, v)
            field = np.asarray(gauss if mode == "gaussian" else mean, float).ravel()
            mesh.point_data["curvature"] = np.where(np.isfinite(field), field, np.nan)   # NaN: no limit there
        elif mode == "zebra":
            u, v = self.params
            mesh.point_data["zebra"] = zebra_field(obj.surface.normals(u, v).reshape(-1, 3))
        elif mode == "checker":
            u, v = self.params
            (u0, u1), (v0, v1) = obj.surface.domain
            tu, tv = np.meshgrid((u - u0) / (u1 - u0), (v - v0) / (v1 - v0), indexing="ij")
            mesh.active_texture_coordinates = np.column_stack([tu.ravel(), tv.ravel()])

    def _add_surface_actor(self) -> None:
        old = self.actors.pop("surface", None)
        if old is not None:
            self.plotter.remove_actor(old, render=False)
        self._remove_scalar_bar()
        d = self.obj.display
        kwargs: dict[str, Any] = dict(pickable=False, reset_camera=False, opacity=d.opacity,
                                      specular=0.25, ambient=0.25, diffuse=0.85, smooth_shading=False)
        if d.color_mode in ("gaussian", "mean"):
            field = np.asarray(self.surface_mesh.point_data["curvature"])
            # the bar's title is its key in the plotter: one bar per surface, removed with it
            self._bar_title = f"{'K' if d.color_mode == 'gaussian' else 'H'} ({self.obj.name})"
            kwargs.update(scalars="curvature", cmap="coolwarm", clim=curvature_limits(field), show_scalar_bar=True,
                          nan_color="#9a9a9a",
                          scalar_bar_args=dict(title=self._bar_title,
                                               n_labels=3, fmt="%.3g", color="#222222", vertical=True,
                                               title_font_size=14, label_font_size=12))
        elif d.color_mode == "checker":
            kwargs.update(texture=self._texture)
        elif d.color_mode == "zebra":
            # two colours mapped after interpolation: sharp stripes; NaN where no normal exists
            kwargs.update(scalars="zebra", cmap=list(ZEBRA_COLOURS), clim=[0.0, 1.0], show_scalar_bar=False,
                          nan_color="#9a9a9a", interpolate_before_map=True)
        else:
            kwargs.update(color=d.color)
        self.actors["surface"] = self.plotter.add_mesh(self.surface_mesh, render=False, **kwargs)
        if self._bar_title is not None:         # laid out in pixels: title and labels whole in the view
            heading = "Gaussian curvature K" if d.color_mode == "gaussian" else "Mean curvature H"
            self._bar_layout = ColourBarLayout(self.plotter.renderer, self.plotter.scalar_bars[self._bar_title],
                                               heading, self.obj.name)
        # smooth shading from the grid's own normals (pyvista's smooth_shading would draw a copy
        # of the mesh, which in-place updates never reach): samples a few pixels apart, as while
        # the user interacts, then show no facets
        self.actors["surface"].GetProperty().SetInterpolationToGouraud()
        push_back_in_2d(self.plotter, self.actors["surface"])     # isolines drawn whole on it (polish 27)
        self._surface_mode = d.color_mode

    def update(self, obj: SurfaceObject, moved: list[tuple[int, int]] | None = None) -> None:
        old = self.obj
        self.obj = obj
        shape = self._sampler.values.shape if self._sampler is not None else None
        values = self._samples(obj, moved)
        if values.shape != shape or not self._detail.moving:
            self._fit_grid()            # a drag keeps the steps it started with
        self._show_samples(obj, values)
        net = obj.surface.control_net.reshape(-1, 3)
        resized = not (self.points_mesh.n_points == net.shape[0] and old.surface.mode == obj.surface.mode)
        if resized:
            self.points_mesh.copy_from(pv.PolyData(net))
            self.net_mesh.copy_from(pv.PolyData(net, lines=self._net_cells(obj)))
        else:
            self.points_mesh.points = net
            self.net_mesh.points = net
        if resized or not self._detail.moving:
            self._fit_points()
        nu, nv = obj.surface.control_net.shape[:2]
        self.selected = tuple(k for k in self.selected if k[0] < nu and k[1] < nv)
        if old.display != obj.display:
            self.apply_display(obj)
        else:
            self._refresh_extras(obj)
            self._follow_curvature_range()
        self.set_selected(self.selected)

    def _extra(self, key: str, mesh: pv.PolyData, **kwargs: Any) -> None:
        if key in self.extras:
            self.extras[key].copy_from(mesh)
        else:
            self.extras[key] = mesh
            self.actors[key] = self.plotter.add_mesh(mesh, pickable=False, reset_camera=False, render=False, **kwargs)

    def _refresh_extras(self, obj: SurfaceObject) -> None:
        d, s = obj.display, obj.surface
        if not d.visible:
            return
        if d.show_hull:
            self._extra("hull", hull_mesh(convex_hull(s.control_net.reshape(-1, 3))), color=d.color,
                        opacity=style.HULL_OPACITY, show_edges=True, edge_color=d.color)
        if d.show_isolines:
            self._extra("isolines", self._isolines(obj), color="#222222", line_width=2)
        if d.show_normals:
            self._extra("normals", self._normals(obj), color="#3050c0", line_width=1.5)

    def _isolines(self, obj: SurfaceObject) -> pv.PolyData:
        s = obj.surface
        du, dv = s.directions
        u, v = self.params
        ku, kv = breakpoint_parameters(du), breakpoint_parameters(dv)
        along_v = s.evaluate(ku, v)              # (len(ku), len(v), 3)
        along_u = s.evaluate(u, kv).transpose(1, 0, 2)
        pts, cells, start = [], [], 0
        for family in (along_v, along_u):
            for line in family:
                pts.append(line)
                cells.append(np.concatenate([[len(line)], start + np.arange(len(line))]))
                start += len(line)
        return pv.PolyData(np.vstack(pts), lines=np.concatenate(cells))

    def _normals(self, obj: SurfaceObject) -> pv.PolyData:
        u, v = self.params
        step_u, step_v = max(1, len(u) // 16), max(1, len(v) // 16)
        uu, vv = u[::step_u], v[::step_v]
        base = obj.surface.evaluate(uu, vv).reshape(-1, 3)
        normal = obj.surface.normals(uu, vv).reshape(-1, 3)
        known = np.isfinite(normal).all(axis=1)            # no normal where no tangent plane exists
        known &= self._normal_bases(obj, uu, vv)
        base, normal = base[known], normal[known]
        size = float(np.linalg.norm(np.ptp(obj.surface.control_net.reshape(-1, 3), axis=0))) * 0.06
        pts = np.empty((2 * len(base), 3))
        pts[0::2], pts[1::2] = base, base + size * normal
        lines = np.column_stack([np.full(len(base), 2), np.arange(0, 2 * len(base), 2),
                                 np.arange(1, 2 * len(base), 2)]).ravel()
        return pv.PolyData(pts, lines=lines)

    def _normal_bases(self, obj: SurfaceObject, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Which of the grid ``u x v`` (flattened) may carry a normal: all (a trimmed surface
        keeps those on its trimmed part)."""
        return np.ones(u.size * v.size, bool)

    # ------------------------------------------------------------------ display
    def apply_display(self, obj: SurfaceObject) -> None:
        d = obj.display
        self._refresh_extras(obj)
        if getattr(self, "_surface_mode", None) != d.color_mode or "surface" not in self.actors:
            self._show_samples(obj, self._sampler.values if self._sampler else self._samples(obj))
            self._add_surface_actor()
        surface = self.actors["surface"].GetProperty()
        surface.SetOpacity(d.opacity)
        if d.color_mode == "plain":
            surface.SetColor(pv.Color(d.color).float_rgb)
        shown = {"surface": d.show_surface, "net": d.show_net, "points": d.show_points,
                 "hull": d.show_hull, "isolines": d.show_isolines, "normals": d.show_normals}
        for key, visible in shown.items():
            actor = self.actors.get(key)
            if actor is not None:
                actor.SetVisibility(bool(visible and d.visible))
        self.set_selected(self.selected)

    def set_selected(self, keys: tuple[tuple[int, int], ...]) -> None:
        """Highlight the selected net points, and the row and column of the last one."""
        self.selected = tuple(keys)
        d = self.obj.display
        visible = bool(keys) and d.visible and (d.show_points or d.show_net)
        self.actors["selected"].SetVisibility(visible)
        self.actors["selection"].SetVisibility(visible)
        if not keys:
            return
        net = self.obj.surface.control_net
        pts = np.array([net[i, j] for i, j in keys])
        if self.selected_mesh.n_points == len(pts):
            self.selected_mesh.points = pts
        else:
            self.selected_mesh.copy_from(pv.PolyData(pts))
        i, j = keys[-1]
        row, col = net[i], net[:, j]
        pts = np.vstack([row, col])
        lines = np.concatenate([[len(row)], np.arange(len(row)), [len(col)], len(row) + np.arange(len(col))])
        self.selection_lines.copy_from(pv.PolyData(pts, lines=lines))

    def drawn_points(self) -> list[np.ndarray]:
        assert self._sampler is not None             # made in the constructor
        d = self.obj.display
        return [self._sampler.values.reshape(-1, 3)] if d.show_surface or d.show_isolines else []

    def _remove_scalar_bar(self) -> None:
        if self._bar_layout is not None:
            self._bar_layout.close()
            self._bar_layout = None
        title = self._bar_title
        if title is not None and title in self.plotter.scalar_bars:
            self.plotter.remove_scalar_bar(title, render=False)
        self._bar_title = None

    def remove(self) -> None:
        """Take every actor this surface owns off the plotter, its colour bar included."""
        super().remove()
        self._remove_scalar_bar()
