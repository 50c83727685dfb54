"""Rational view of a planar curve: a NURBS curve is the central projection of a non-rational
B-spline in homogeneous space (The NURBS Book §4.2, the curve C^w; seed 001).

With control points P^w_i = (w_i x_i, w_i y_i, w_i) the homogeneous curve
C^w(t) = sum N_i,p(t) P^w_i is an ordinary B-spline in 3-D; the ray from the origin through
C^w(t) meets the plane w = 1 at (C(t), 1), the rational curve. The overlay draws C^w with its
control polygon, the image at w = 1, the projection cone (a translucent fan from the origin) and
the rays through the homogeneous control points. The meshes hold homogeneous coordinates; their
actors are placed in the model by :mod:`.rational_frame` (the plane w = 1 is the curve's own
plane, the projection centre an apex off it, visible in the current view), and a legend in the
view's corner says what each line is.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from app.scene.meshes import set_polyline
from app.scene.projection import view_normal
from core.design.model import CurveObject
from core.geometry.cache import CurveSampler
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import breakpoint_parameters, span_samples

from .base import CurveOverlay
from .label_atlas import LabelAtlas
from .rational_frame import (
    VISIBLE_SINE,
    apex_direction,
    apex_for,
    embedding,
    legend_atlas,
    legend_lines,
    place_legend,
    visible_sine,
)

LIFTED_COLOR = "#9467bd"
IMAGE_COLOR = "#8c564b"
RAYS_COLOR = "#7f7f7f"
CONE_OPACITY = 0.12
PER_SPAN = 16
#: samples of each of the two curves at most (fewer per span on a long curve: a 1000-span curve's
#: spans are about a pixel each on the screen, and its 16,000 samples a curve were a third of
#: the overlay's drag frame)
MOST_SAMPLES = 4000
#: the translucent cone's rim points at most: a 1000-span curve's 16,000 translucent triangles
#: tripled the render time, and a fan of 512 looks the same
CONE_RIM = 512
#: while the user drags or turns the view: the fan's long thin triangles cost llvmpipe in
#: proportion to their number (512: 7 ms of a drag frame, 128: 3.4 ms); the still frame after
#: the gesture draws the full rim again
CONE_RIM_MOVING = 128
#: rays drawn at most: through every weighted point of a curve of up to this many points, through
#: evenly spaced ones (the first and last among them) beyond; a 1000-point curve's 1000 rays were
#: a solid fan and 3-4 ms of each drag frame
MOST_RAYS = 256


def samples_per_span(spans: int) -> int:
    """``PER_SPAN`` samples a span, fewer when the curve has many spans (at least 2)."""
    return max(2, min(PER_SPAN, MOST_SAMPLES // max(1, spans)))


def is_planar(curve: BSplineCurve) -> bool:
    """A curve in the xy plane: 2-D points, or 3-D ones with every z zero."""
    points = curve.control_points
    return points.shape[1] == 2 or bool(np.all(points[:, 2] == 0))


def homogeneous_curve(curve: BSplineCurve) -> BSplineCurve:
    """The non-rational B-spline with control points (w x, w y, w), same degree, knots, mode."""
    w = curve.weights
    lifted = np.column_stack([curve.control_points[:, :2] * w[:, None], w])
    return curve.with_weights(None).with_control_points(lifted)


def cone_mesh(rim: np.ndarray) -> pv.PolyData:
    """Triangles from the origin (point 0) to consecutive rim points."""
    m = rim.shape[0]
    faces = np.column_stack([np.full(m - 1, 3), np.zeros(m - 1, int), np.arange(1, m), np.arange(2, m + 1)])
    mesh = pv.PolyData(np.vstack([np.zeros((1, 3)), rim]))
    mesh.faces = faces.ravel()
    return mesh


def rays_mesh(ends: np.ndarray) -> pv.PolyData:
    """Segments from the origin to each of ``ends``."""
    m = ends.shape[0]
    mesh = pv.PolyData(np.vstack([np.zeros((1, 3)), ends]))
    mesh.lines = np.column_stack([np.full(m, 2), np.zeros(m, int), np.arange(1, m + 1)]).ravel()
    return mesh


def ray_points(count: int) -> np.ndarray:
    """Indices of the weighted points the rays go through (see ``MOST_RAYS``)."""
    if count <= MOST_RAYS:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, MOST_RAYS).round().astype(int))


def farther(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Row by row the point of ``a`` or ``b`` farther from the origin (the rays reach both)."""
    keep_a = np.linalg.norm(a, axis=1) >= np.linalg.norm(b, axis=1)
    return np.where(keep_a[:, None], a, b)


class RationalViewOverlay(CurveOverlay):
    """Homogeneous curve (``lifted``), its polygon, the image at w = 1 (``image``), the cone and
    the control points' rays of the selected planar curve; ``params`` are the samples drawn."""

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.params = np.zeros(0)
        self.meshes = {name: pv.PolyData(np.zeros((1, 3))) for name in ("lifted", "polygon", "image", "cone", "rays")}
        self.direction = np.array([0.0, 0.0, -1.0])      # from the curve's plane to the apex
        self.apex = np.zeros(3)                          # where the projection centre is drawn
        self.legend: LabelAtlas | None = None            # its lines, drawn by actors["legend"]
        self._points = np.zeros((1, 3))                  # the curve's control points, z = 0
        self._observer: int | None = None
        self._legend_height = -1
        #: samplers of C^w and of C (when rational) at ``params``; a drag updates the rows the
        #: moved points support instead of evaluating every sample again
        self._samplers: dict[str, CurveSampler] = {}
        self._sampled_curves: dict[str, BSplineCurve] = {}
        self._moved: Any = None
        self._rim = np.zeros((0, 3))    # the cone's rim at every sample, thinned to CONE_RIM when drawn
        self._placed = False

    def shown_object(self) -> CurveObject | None:
        """The selected visible curve when it is planar."""
        obj = self.curve_object()
        return obj if obj is not None and is_planar(obj.curve) else None

    def _build(self) -> None:
        m = self.meshes
        self._add("lifted", m["lifted"], color=LIFTED_COLOR, line_width=3)
        self._add("polygon", m["polygon"], color=LIFTED_COLOR, line_width=1, style="wireframe")
        self._add("image", m["image"], color=IMAGE_COLOR, line_width=2)
        self._add("cone", m["cone"], color=LIFTED_COLOR, opacity=CONE_OPACITY)
        self._add("rays", m["rays"], color=RAYS_COLOR, line_width=1)
        window = self.plotter.render_window
        lines = legend_lines(LIFTED_COLOR, RAYS_COLOR, IMAGE_COLOR)
        self.legend = legend_atlas(lines, window.GetDPI() if window else 72)
        self.actors["legend"] = self.plotter.add_actor(self.legend.actor, reset_camera=False, pickable=False,
                                                       render=False, name=f"rational-legend-{id(self)}")[0]
        self._legend_height = -1
        self.direction = self._camera_direction()
        self._observer = self.plotter.renderer.AddObserver("StartEvent", self._follow_camera)
        self._placed = False
        self._follow_detail()

    def _detail_changed(self) -> None:
        """The cone's rim follows the level of detail; the still frame after an interaction fits
        the clipping range to the overlay again (a drag keeps it while the apex stays)."""
        if len(self._rim):
            self._draw_cone()
        if not self._moving:
            self.plotter.renderer.ResetCameraClippingRange()

    def _remove_actors(self) -> None:
        if self._observer is not None:
            self.plotter.renderer.RemoveObserver(self._observer)
            self._observer = None
        self.legend = None
        super()._remove_actors()

    def _camera_direction(self) -> np.ndarray:
        camera = self.plotter.renderer.GetActiveCamera()
        return apex_direction(view_normal(self.plotter.renderer), np.array(camera.GetViewUp(), float))

    def _place(self) -> None:
        """The actors in the model: the apex over the curve along ``direction``. While the user
        drags, a frame whose apex stays where it was keeps the matrices and the clipping range
        (fitting it to every actor's bounds was 2 ms a frame)."""
        apex = apex_for(self._points, self.direction)
        if self._moving and self._placed and np.array_equal(apex, self.apex):
            return
        self.apex, self._placed = apex, True
        matrix = embedding(self.apex)
        for name in self.meshes:
            if name in self.actors:
                self.actors[name].SetUserMatrix(matrix)
        self.plotter.renderer.ResetCameraClippingRange()   # the apex may lie beyond what the camera was fitted to

    def _follow_camera(self, *_: Any) -> None:
        """At the start of a frame: a new apex direction once the camera looks nearly along the
        old one; the legend in the view's corner."""
        renderer = self.plotter.renderer
        if visible_sine(self.direction, view_normal(renderer)) < VISIBLE_SINE:
            self.direction = self._camera_direction()
            self._place()
        height = int(renderer.GetSize()[1])
        if height != self._legend_height and self.legend is not None:
            place_legend(self.legend, height)
            self._legend_height = height

    def _object_changed(self, object_id: int, keys: Any = None) -> None:
        """A drag's ``points_moved`` names the points: the samplers update those rows only."""
        self._moved = keys
        try:
            super()._object_changed(object_id, keys)
        finally:
            self._moved = None

    def _sampled(self, name: str, curve: BSplineCurve) -> np.ndarray:
        """Samples of ``curve`` at the overlay's parameters: the rows the moved points support
        when the sampler fits the curve (same knots, degree, mode) and points moved, else all."""
        sampler, last = self._samplers.get(name), self._sampled_curves.get(name)
        if sampler is not None and last is not None and (last is curve or last == curve):
            return sampler.values                       # a selection change: nothing moved
        if sampler is not None and self._moved is not None and sampler.matches(curve):
            sampler.update(curve, [int(k) for k in self._moved])
        else:
            spans = len(breakpoint_parameters(curve.direction)) - 1
            sampler = self._samplers[name] = CurveSampler(curve, span_samples(curve.direction,
                                                                              samples_per_span(spans)))
        self._sampled_curves[name] = curve
        return sampler.values

    def _update(self, obj: CurveObject) -> None:
        curve = obj.curve
        lifted = homogeneous_curve(curve)
        lifted_points = self._sampled("lifted", lifted)
        self.params = self._samplers["lifted"].params
        rational = bool(np.any(curve.weights != 1.0))
        # every weight 1 (a B-spline shown in its rational view): C^w = (C, 1), the image is the
        # lifted curve itself, and a drag need not evaluate the curve twice
        xy = self._sampled("image", curve)[:, :2] if rational else lifted_points[:, :2]
        image = np.column_stack([xy, np.ones(self.params.size)])
        closed = curve.mode == "closed"
        set_polyline(self.meshes["lifted"], lifted_points)
        set_polyline(self.meshes["polygon"], lifted.control_points, closed)
        set_polyline(self.meshes["image"], image)
        self._rim = farther(lifted_points, image) if rational else image
        self._draw_cone()
        control_image = lifted.control_points / lifted.control_points[:, 2:]
        rays = ray_points(len(control_image))
        self._replace("rays", rays_mesh(farther(lifted.control_points[rays], control_image[rays])))
        self._points = np.column_stack([curve.control_points[:, :2], np.zeros(len(curve.control_points))])
        self._place()

    def _draw_cone(self) -> None:
        rim = self._rim
        stride = -(-rim.shape[0] // (CONE_RIM_MOVING if self._moving else CONE_RIM))
        self._replace("cone", cone_mesh(np.vstack([rim[:-1:stride], rim[-1:]])))

    def _replace(self, name: str, fresh: pv.PolyData) -> None:
        mesh = self.meshes[name]
        if mesh.n_points == fresh.n_points and mesh.n_cells == fresh.n_cells:
            mesh.points = fresh.points            # a drag: the same cells, moved
        else:
            mesh.copy_from(fresh)

