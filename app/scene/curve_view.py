"""Scene adapter of one curve: the curve (line or tube), control polygon, control points,
knot markers, direction marker and convex hull, each a mesh built once and updated in place."""
from __future__ import annotations

from functools import partial
from typing import Any

import numpy as np
import pyvista as pv

from core.analysis.hull import convex_hull
from core.design.model import CurveObject, tube_radii
from core.geometry.cache import CurveSampler
from core.geometry.points import pad3
from core.geometry.sampling import DRAW_CURVE_SAMPLES, DRAW_TUBE_SAMPLES, drawn_per_span, span_samples, thinned

from . import style
from .direction_marker import DirectionMarker
from .meshes import fit_marks, hull_mesh, polyline, set_polyline, show_vertices
from .object_view import ObjectView
from .quality import Detail
from .screen_detail import (
    LINES_ABOVE,
    POINTS_ABOVE,
    distinct_points,
    indices_with,
    neighbour_gap,
    polyline_subset,
    project_dense,
)


def _owned(points: np.ndarray) -> np.ndarray:
    """``points`` in memory of their own: a mesh given a view of the sampler's buffer would
    change behind VTK's back when the sampler refills it."""
    return points if points.base is None else points.copy()


#: curves of at most this many samples are shaded as tubes (see the "curve" actor)
TUBE_LINES_UP_TO = 2_500


class CurveView(ObjectView):
    """Draws a :class:`CurveObject` on a plotter and follows its changes.

    ``update(obj, moved)`` re-evaluates only the samples the moved points support when the
    knots, degree and sampling are unchanged (cached basis matrix), otherwise rebuilds the
    sampler; in both cases the existing meshes receive the new coordinates. A large curve shows
    as many samples, points and knot markers as the screen can show (:mod:`.screen_detail`),
    fewer while the user interacts; ``sample_params`` and ``sample_points`` are always those the
    mesh shows, and the point meshes always hold every point (only their vertex cells thin out).
    """

    obj: CurveObject
    highlight = ("curve_mesh", "show_curve", "halo")          # a selected curve (ObjectView.set_highlighted)

    def __init__(self, plotter: Any, obj: CurveObject) -> None:
        super().__init__(plotter, obj)
        self._sampler: CurveSampler | None = None
        self._per_span = -1
        self._line_shown: np.ndarray | None = None     # the samples the curve mesh shows (None: all)
        self._samples(obj)
        self._fit_line()
        self.curve_mesh = polyline(self.sample_points)
        self.polygon_mesh = polyline(obj.curve.control_points, obj.curve.mode == "closed")
        self.points_mesh = pv.PolyData(pad3(obj.curve.control_points))
        self.knots_mesh = pv.PolyData(self._knot_points())
        self.selected_mesh = pv.PolyData(pad3(obj.curve.control_points[:1]))
        self.tube_mesh: pv.PolyData | None = None
        self.hull: pv.PolyData | None = None
        color = obj.display.color
        # the scene renders once per change (document_scene): adding a mesh must not render as well
        add = partial(plotter.add_mesh, render=False)
        self.actors.update({
            # drawn as tubes: round joins, no square beads or gaps at bends (llvmpipe's wide lines);
            # a dense curve keeps plain lines: its bends between samples are too small to show a
            # gap, and the tube shader cost a 10^4-sample curve 25 of a 65 ms still frame
            "curve": add(self.curve_mesh, color=color, line_width=style.LINE_WIDTH,
                         render_lines_as_tubes=self.sample_count <= TUBE_LINES_UP_TO,
                         pickable=False,
                         reset_camera=False, name=None),
            "polygon": add(self.polygon_mesh, color=style.POLYGON_COLOR, line_width=style.POLYGON_WIDTH,
                           pickable=False, reset_camera=False),
            "points": add(self.points_mesh, color=style.POINT_COLOR, point_size=style.POINT_SIZE,
                          render_points_as_spheres=True, pickable=True, reset_camera=False),
            "knots": add(self.knots_mesh, color=style.KNOT_COLOR, point_size=style.KNOT_SIZE,
                         render_points_as_spheres=True, pickable=False, reset_camera=False),
            "selected": add(self.selected_mesh, color=style.SELECTED_COLOR, point_size=style.SELECTED_SIZE,
                            render_points_as_spheres=True, pickable=False, reset_camera=False),
        })
        self.direction = DirectionMarker(color)
        self.actors["direction"] = self.direction.add_to(plotter)
        self._place_direction(True)
        self.actors["selected"].SetVisibility(False)
        self._fit_points()
        self.apply_display(obj)

    # ------------------------------------------------------------------ geometry
    def _samples(self, obj: CurveObject, moved: list[int] | None = None) -> list[Any] | None:
        """Evaluate the samples; the row ranges that changed when only ``moved`` points did
        (None: all of them may have)."""
        curve = obj.curve
        # the drawing budget: a huge curve draws fewer samples per span (never fewer than its breakpoints)
        per_span = drawn_per_span((curve.direction,), obj.display.samples_per_span, DRAW_CURVE_SAMPLES)
        sampler = self._sampler
        if (sampler is not None and per_span == self._per_span and sampler.matches(curve)):
            if moved is not None:
                return sampler.update(curve, moved)
            sampler.evaluate(curve)
        else:
            self._sampler = sampler = CurveSampler(curve, span_samples(curve.direction, per_span))
            self._per_span = per_span
        return None

    def _fit_line(self, changed: list[Any] | None = None) -> None:
        """Choose the samples the curve mesh shows for the current screen. During an
        interaction a drag keeps the samples chosen at its start plus every sample it changed."""
        assert self._sampler is not None
        values, screen = self._sampler.values, self._detail.screen
        count = len(values)
        if screen is None or count <= LINES_ABOVE:
            self._line_shown = None
        elif changed is not None and self._line_shown is not None and self._detail.moving:
            self._line_shown = indices_with(self._line_shown, changed, count)
        else:
            pixels, _, front = screen.project(pad3(values))
            # span ends too, as many as the screen tells apart (the same rule on the knots alone): the
            # pieces between them share their end samples, so the line runs through the knot
            # markers while a drag draws this subset (minor 15)
            spacing = self._detail.spacing.line
            ends = np.arange(0, count, max(1, self._per_span))
            ends = ends[polyline_subset(pixels[ends], front[ends], spacing)]
            self._line_shown = np.union1d(polyline_subset(pixels, front, spacing), ends)

    def _fit_points(self) -> None:
        """Which control points and knot markers are drawn: all of a small curve; of a large
        one, those the screen can tell apart (the meshes keep every point for picking)."""
        screen = self._detail.screen
        for key, mesh, base in (("points", self.points_mesh, style.POINT_SIZE),
                                ("knots", self.knots_mesh, style.KNOT_SIZE)):
            projected = project_dense(screen, np.asarray(mesh.points))
            show_vertices(mesh, distinct_points(projected, self._detail.spacing.points))
            if key in self.actors:
                lines = self.actors.get("polygon") if key == "points" else None
                fit_marks(self.actors[key], lines, mesh.n_verts, neighbour_gap(screen, projected), self._detail.moving,
                          base, style.POLYGON_WIDTH)

    def set_detail(self, detail: Detail) -> None:
        """A new screen or spacing (:mod:`.quality`): a large curve chooses what it shows again."""
        assert self._sampler is not None
        self._detail = detail
        if len(self._sampler.values) > LINES_ABOVE:
            self._fit_line()
            set_polyline(self.curve_mesh, self.sample_points)
            self._refresh_extras(self.obj)
        if self.points_mesh.n_points > POINTS_ABOVE or self.knots_mesh.n_points > POINTS_ABOVE:
            self._fit_points()

    def _knot_points(self) -> np.ndarray:
        """The curve at its breakpoints: every ``per_span``-th sample, since the samples are
        ``per_span`` to a span starting at each breakpoint (``span_samples``). Taken from the
        sampler, so that a drag re-evaluates nothing for them (10,000 knots: 1.9 ms a move)."""
        assert self._sampler is not None
        return _owned(pad3(self._sampler.values[::self._per_span]))

    def _place_direction(self, resize: bool) -> None:
        """The cone at the start along the first sample chord (two points read, nothing evaluated)."""
        assert self._sampler is not None
        values = pad3(self._sampler.values[:2])
        self.direction.place(values[0], values[1],
                             DirectionMarker.length_for(self._sampler.values) if resize else None)

    @property
    def _shown(self) -> np.ndarray | slice:
        """Indices of the samples the mesh shows (all, or those the screen needs)."""
        return slice(None) if self._line_shown is None else self._line_shown

    @property
    def sample_count(self) -> int:
        assert self._sampler is not None
        return len(self._sampler.values)

    @property
    def sample_params(self) -> np.ndarray:
        assert self._sampler is not None
        return self._sampler.params[self._shown]

    @property
    def sample_points(self) -> np.ndarray:
        assert self._sampler is not None
        return _owned(pad3(self._sampler.values[self._shown]))

    def update(self, obj: CurveObject, moved: list[int] | None = None) -> None:
        """Show ``obj``; ``moved`` lists the only control points that changed, if known."""
        old = self.obj
        self.obj = obj
        curve = obj.curve
        pts = pad3(curve.control_points)
        self._fit_line(self._samples(obj, moved))
        set_polyline(self.curve_mesh, self.sample_points)
        self._place_direction(moved is None or not self._detail.moving)
        set_polyline(self.polygon_mesh, pts, curve.mode == "closed")
        resized = self.points_mesh.n_points != len(pts)
        if resized:
            self.points_mesh.copy_from(pv.PolyData(pts))
        else:
            self.points_mesh.points = pts
        if moved is None or not np.array_equal(old.curve.knots, curve.knots):
            self.knots_mesh.copy_from(pv.PolyData(self._knot_points()))
            resized = True
        else:
            self.knots_mesh.points = self._knot_points()
        if resized or not self._detail.moving:
            self._fit_points()          # a drag keeps the points it started with (the moved ones are selected)
        if old.display != obj.display:
            self.apply_display(obj)
        else:
            self._refresh_extras(obj)
        self.set_selected(tuple(k for k in self.selected if k < len(pts)))

    def _refresh_extras(self, obj: CurveObject) -> None:
        """Tube and hull: recomputed only while shown."""
        d = obj.display
        if d.show_hull and d.visible:
            mesh = hull_mesh(convex_hull(pad3(obj.curve.control_points)))
            if self.hull is None:
                self.hull = mesh
                self.actors["hull"] = self.plotter.add_mesh(
                    self.hull, render=False, color=d.color, opacity=style.HULL_OPACITY, show_edges=True,
                    edge_color=d.color, pickable=False, reset_camera=False, point_size=style.POINT_SIZE,
                    line_width=2)
            else:
                self.hull.copy_from(mesh)
        if (d.tube_radius > 0 or d.radii is not None) and d.visible and d.show_curve:
            keep = thinned(len(self.sample_params), DRAW_TUBE_SAMPLES)    # each sample becomes a ring of 20
            line = polyline(self.sample_points[keep])
            line.point_data["radius"] = tube_radii(obj, self.sample_params[keep])
            tube = line.tube(scalars="radius", absolute=True, n_sides=20, capping=True)
            tube.point_data.pop("radius", None)
            if self.tube_mesh is None:
                self.tube_mesh = tube
                self.actors["tube"] = self.plotter.add_mesh(self.tube_mesh, color=d.color, smooth_shading=True,
                                                            pickable=False, reset_camera=False, render=False,
                                                            specular=0.3, ambient=0.25, diffuse=0.85)
            else:
                self.tube_mesh.copy_from(tube)

    # ------------------------------------------------------------------ display
    def apply_display(self, obj: CurveObject) -> None:
        d = obj.display
        tube = d.tube_radius > 0 or d.radii is not None
        shown = {
            "curve": d.show_curve and not tube,
            "direction": d.show_curve,
            "tube": d.show_curve and tube,
            "polygon": d.show_polygon,
            "points": d.show_points,
            "knots": d.show_knots and d.show_curve,
            "hull": d.show_hull,
        }
        self._refresh_extras(obj)
        for key, visible in shown.items():
            actor = self.actors.get(key)
            if actor is not None:
                actor.SetVisibility(bool(visible and d.visible))
        for key in ("curve", "tube", "hull", "direction"):
            actor = self.actors.get(key)
            if actor is not None:
                actor.GetProperty().SetColor(pv.Color(d.color).float_rgb)
        if "hull" in self.actors:
            self.actors["hull"].GetProperty().SetEdgeColor(pv.Color(d.color).float_rgb)
        self.actors["selected"].SetVisibility(bool(self.selected) and d.visible and d.show_points)

    def set_selected(self, keys: tuple[int, ...]) -> None:
        """Highlight the selected control points (any number)."""
        self.selected = tuple(keys)
        if not keys:
            self.actors["selected"].SetVisibility(False)
            return
        pts = pad3(self.obj.curve.control_points[list(keys)])
        if self.selected_mesh.n_points == len(pts):
            self.selected_mesh.points = pts
        else:
            self.selected_mesh.copy_from(pv.PolyData(pts))
        d = self.obj.display
        self.actors["selected"].SetVisibility(d.visible and d.show_points)

    def drawn_points(self) -> list[np.ndarray]:
        """The samples of the curve drawn, and its tube's surface when it is drawn as one (Fit
        frames the tube's whole width)."""
        d = self.obj.display
        if not d.show_curve:
            return []
        tube = self.tube_mesh if d.tube_radius > 0 or d.radii is not None else None
        return [self.sample_points] if tube is None else [self.sample_points, np.asarray(tube.points)]
