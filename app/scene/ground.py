"""Orientation in the 3-D view: a ground grid on the working plane with minor and
major lines and coloured axes (X red, Y green, along the plane's own u and v), an origin marker,
and an axis triad in the corner (VTK's orientation marker, through pyvista's ``add_axes``).

The grid's step is a round number (1, 2 or 5 times a power of ten) about a tenth of what is
drawn, with five minor lines per major one, so it reads as a ruler at any size.

The grid covers what the camera sees of its plane (:mod:`.ground_cover`), not only the drawing:
before each frame the seen part is measured, and when it has left the lines drawn (a pan, a
zoom out, a wider window, another standard view) or has shrunk far inside them, the lines are
laid again over it with a quarter of its size to spare on every side, so small camera moves do
not rebuild them. Seen from far (zoomed out, or toward the horizon) the step grows so that at
most ``MOST_MAJOR`` major lines cross it. The grid's actors do not count in the bounds VTK frames
(``UseBounds`` off: a fit of everything would otherwise frame the grid, which then grows with the
view), so before each frame the camera's depth range is widened to hold the lines laid.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
import pyvista as pv

from core.geometry.planes import Plane

from .ground_cover import REACH, seen_region
from .in_front import keep_depth
from .projection import world_to_clip

MAJOR_LINES = 10        # about this many major steps across what is drawn
MINOR_PER_MAJOR = 5
SINK = 2e-3              # grid lines sit this fraction of the grid's size under the plane
MOST_MAJOR = 40          # major lines across the covered rectangle, at most (then the step grows)
SPARE = 0.25             # of the seen part's size, laid beyond it on every side
SHRINK = 3.0             # lines laid again when they span this many times the seen part's size


#: grid lines of low contrast against the background: FXAA, the still frame's anti-aliasing pass,
#: skips low-contrast pixels early, and dark lines over the whole view doubled the still frame
#: of the seven-point design on llvmpipe
MINOR_COLOR = "#e3e6ea"
MAJOR_COLOR = "#c8cdd3"

def nice_step(extent: float) -> float:
    """A round step (1, 2 or 5 times a power of ten) near ``extent / MAJOR_LINES``."""
    if not (math.isfinite(extent) and extent > 0):
        return 1.0
    raw = extent / MAJOR_LINES
    power = 10.0 ** math.floor(math.log10(raw))
    return next(f * power for f in (1.0, 2.0, 5.0, 10.0) if raw <= f * power * 1.5)


Box = tuple[float, float, float, float]       # u0, u1, v0, v1 in the plane's coordinates


def _values(lo: float, hi: float, step: float, skip: float | None) -> np.ndarray:
    """Multiples of ``step`` in ``[lo, hi]``, those at multiples of ``skip`` left out."""
    values = np.arange(int(round(lo / step)), int(round(hi / step)) + 1) * step
    if skip is not None:
        values = values[np.abs(np.round(values / skip) * skip - values) > 1e-9 * step]
    return values


def _segments(plane: Plane, box: Box, step: float, skip: float | None, sink: float) -> pv.PolyData:
    """Lines along u and v at multiples of ``step`` across ``box`` (those at multiples of
    ``skip`` left out), in the plane's coordinates, ``sink`` under the plane."""
    u0, u1, v0, v1 = box
    ends = [((c, v0), (c, v1)) for c in _values(u0, u1, step, skip)]
    ends += [((u0, c), (u1, c)) for c in _values(v0, v1, step, skip)]
    if not ends:
        return pv.PolyData()
    uv = np.asarray(ends, float).reshape(-1, 2)
    points = plane.to_world(uv) - sink * plane.normal      # just below the plane: curves in it stay on top
    lines = np.column_stack([np.full(len(ends), 2), np.arange(0, 2 * len(ends), 2), np.arange(1, 2 * len(ends), 2)])
    return pv.PolyData(points, lines=lines.ravel())


class Ground:
    """The ground grid, axes and origin marker on one plotter, and its corner triad."""

    def __init__(self, plotter: Any) -> None:
        self.plotter = plotter
        self.plane = Plane.world("xy")
        self.extent = 10.0
        self.actors: dict[str, Any] = {}
        self.visible = True
        self.triad = plotter.add_axes(interactive=False, line_width=2, labels_off=False)
        self.box: Box | None = None              # where the lines are laid now
        self.grid_step = self.step
        self._observer = plotter.renderer.AddObserver("StartEvent", self._follow_camera)

    @property
    def step(self) -> float:
        """The ruler's step for the drawing (the lines' own, ``grid_step``, grows when seen from far)."""
        return nice_step(self.extent)

    def seen(self) -> Box | None:
        """What the camera sees of the plane now (its u, v box; None before the view has a size)."""
        renderer = self.plotter.renderer
        width, height = renderer.GetSize()
        if width <= 0 or height <= 0:
            return None
        camera = renderer.GetActiveCamera()
        focal = np.array(camera.GetFocalPoint(), float)
        eye = np.array(camera.GetPosition(), float)
        centre = self.plane.project(focal)
        reach = REACH * max(float(np.linalg.norm(focal - eye)), self.extent)
        return seen_region(world_to_clip(renderer), self.plane, centre, reach)

    def needed(self) -> Box:
        """The box the lines must cover: the drawing's square and what the camera sees."""
        half = 0.5 * self.extent
        seen = self.seen()
        if seen is None:
            return (-half, half, -half, half)
        return (min(-half, seen[0]), max(half, seen[1]), min(-half, seen[2]), max(half, seen[3]))

    def _follow_camera(self, *_: Any) -> None:
        """Before a frame: lay the lines again when the seen part left them or shrank far inside,
        and keep them inside the camera's depth range."""
        if not self.visible or self.box is None:
            return
        need, have = self.needed(), self.box
        inside = need[0] >= have[0] and need[1] <= have[1] and need[2] >= have[2] and need[3] <= have[3]
        size = max(need[1] - need[0], need[3] - need[2])
        if not (inside and max(have[1] - have[0], have[3] - have[2]) <= SHRINK * (1 + 2 * SPARE) * size):
            self.redraw()
        self._hold_in_depth()

    def _hold_in_depth(self) -> None:
        """Widen the camera's clipping range to the laid lines: their depths along the view are
        extreme at the box's corners (depth is linear on a plane); the near plane stays in front
        of the eye, no nearer than VTK's own tolerance (a thousandth of the far distance)."""
        if self.box is None:
            return
        camera = self.plotter.renderer.GetActiveCamera()
        eye = np.array(camera.GetPosition(), float)
        forward = np.array(camera.GetFocalPoint(), float) - eye
        forward /= np.linalg.norm(forward)
        u0, u1, v0, v1 = self.box
        corners = self.plane.to_world(np.array([[u0, v0], [u0, v1], [u1, v0], [u1, v1]]))
        depth = (corners - eye) @ forward
        near, far = camera.GetClippingRange()
        new_far = max(far, float(depth.max()) * 1.001)
        floor = new_far * 1e-3 if not camera.GetParallelProjection() else new_far * 1e-6
        new_near = min(near, max(float(depth.min()) * 0.999, floor))
        if (new_near, new_far) != (near, far) and new_far > new_near:
            camera.SetClippingRange(new_near, new_far)

    def set_plane(self, plane: Plane | None) -> None:
        self.plane = Plane.world("xy") if plane is None else plane
        self.redraw()

    def fit(self, points: np.ndarray | None) -> None:
        """Size the grid to cover ``points`` (their distance from the plane's origin)."""
        if points is not None and len(points):
            reach = float(np.abs(self.plane.to_local(points)).max(initial=0.0))
            self.extent = max(2.0 * reach * 1.2, 1e-6)
        self.redraw()

    def set_visible(self, on: bool) -> None:
        self.visible = bool(on)
        for actor in self.actors.values():
            actor.SetVisibility(self.visible)

    def _laid_box(self) -> tuple[Box, float]:
        """The box to lay the lines over (what is needed and SPARE around it, on whole major
        steps) and their step."""
        u0, u1, v0, v1 = self.needed()
        spare = SPARE * max(u1 - u0, v1 - v0)
        u0, u1, v0, v1 = u0 - spare, u1 + spare, v0 - spare, v1 + spare
        step = self.step
        while max(u1 - u0, v1 - v0) / step > MOST_MAJOR:
            step = nice_step(step * MAJOR_LINES * 2.5)            # the next round step up
        box = (math.floor(u0 / step) * step, math.ceil(u1 / step) * step,
               math.floor(v0 / step) * step, math.ceil(v1 / step) * step)
        return box, step

    def redraw(self) -> None:
        step = self.step
        half = math.ceil(0.5 * self.extent / step) * step
        box, self.grid_step = self._laid_box()
        self.box = box
        sink = SINK * half
        plane = self.plane
        axis_u = plane.to_world(np.array([[0.0, 0.0], [half, 0.0]]))
        axis_v = plane.to_world(np.array([[0.0, 0.0], [0.0, half]]))
        meshes = {
            "minor": (_segments(plane, box, self.grid_step / MINOR_PER_MAJOR, self.grid_step, sink),
                      dict(color=MINOR_COLOR, line_width=1)),
            "major": (_segments(plane, box, self.grid_step, None, sink), dict(color=MAJOR_COLOR, line_width=1)),
            "x-axis": (pv.lines_from_points(axis_u), dict(color="#d62728", line_width=3)),
            "y-axis": (pv.lines_from_points(axis_v), dict(color="#2ca02c", line_width=3)),
            "origin": (pv.PolyData(plane.origin[None]), dict(color="#202020", point_size=9,
                                                             render_points_as_spheres=True)),
        }
        for name, (mesh, style) in meshes.items():
            actor = self.actors.get(name)
            if actor is None:
                self.actors[name] = self.plotter.add_mesh(mesh, pickable=False, reset_camera=False, render=False,
                                                          lighting=False, **style)
                self.actors[name].SetUseBounds(False)       # not framed; the depth range holds it (_hold_in_depth)
                keep_depth(self.actors[name])
            else:
                actor.GetMapper().SetInputData(mesh)
            self.actors[name].SetVisibility(self.visible)
