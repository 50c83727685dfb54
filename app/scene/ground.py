"""Orientation in the 3-D view: a ground grid on the working plane with minor and
major lines and coloured axes (X red, Y green, along the plane's own u and v), an origin marker,
and an axis triad in the corner (VTK's orientation marker, through pyvista's ``add_axes``).

The grid's step is a round number (1, 2 or 5 times a power of ten) about a tenth of what is
drawn, with five minor lines per major one, so it reads as a ruler at any size.
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
import pyvista as pv

from core.geometry.planes import Plane

from .in_front import keep_depth

MAJOR_LINES = 10        # about this many major steps across what is drawn
MINOR_PER_MAJOR = 5
SINK = 2e-3              # grid lines sit this fraction of the grid's size under the plane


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


def _segments(plane: Plane, half: float, step: float, skip: float | None) -> pv.PolyData:
    """Lines along u and v at multiples of ``step`` within ``[-half, half]`` (those at multiples
    of ``skip`` left out), in the plane's coordinates."""
    count = int(round(half / step))
    values = np.arange(-count, count + 1) * step
    if skip is not None:
        values = values[np.abs(np.round(values / skip) * skip - values) > 1e-9 * step]
    ends = []
    for c in values:
        ends += [((c, -half), (c, half)), ((-half, c), (half, c))]
    if not ends:
        return pv.PolyData()
    uv = np.asarray(ends, float).reshape(-1, 2)
    points = plane.to_world(uv) - SINK * half * plane.normal      # just below the plane: curves in it stay on top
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

    @property
    def step(self) -> float:
        return nice_step(self.extent)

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

    def redraw(self) -> None:
        step = self.step
        half = math.ceil(0.5 * self.extent / step) * step
        plane = self.plane
        axis_u = plane.to_world(np.array([[0.0, 0.0], [half, 0.0]]))
        axis_v = plane.to_world(np.array([[0.0, 0.0], [0.0, half]]))
        meshes = {
            "minor": (_segments(plane, half, step / MINOR_PER_MAJOR, step), dict(color=MINOR_COLOR, line_width=1)),
            "major": (_segments(plane, half, step, None), dict(color=MAJOR_COLOR, line_width=1)),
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
                keep_depth(self.actors[name])
            else:
                actor.GetMapper().SetInputData(mesh)
            self.actors[name].SetVisibility(self.visible)
