"""Where a dragged point lands: the working plane, "keep planar", and snaps.

:class:`Placement` is a snap filter of the view's tools (:class:`app.interaction.tool.SnapFilter`):
a drag's target is (1) on the working plane when one is chosen (:meth:`Placement.plane_hit`: the
ray met with that plane), else, with "keep planar" on, on the plane of a planar curve
(:func:`core.geometry.planes.curve_plane`: a curve is planar exactly when its control points are),
so a flat curve dragged in the iso view stays flat; and (2) :meth:`Placement.adjust` passes it
through :func:`core.geometry.snapping.snap` with the kinds switched on, a tolerance in screen
pixels (the distance of a target from the cursor on screen), the other objects' curves and
points, and the grid step of the dragged object. A marker shows where a snap lands while the
button is down.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from app.model.document import Document
from app.scene.projection import display_ray, world_to_display
from app.scene.sketch import Sketch
from core.design.model import DesignObject
from core.geometry.planes import Plane, curve_plane
from core.geometry.points import pad3
from core.geometry.snapping import Snap, snap

from .rubber_band import snap_step

#: the snap bar's toggles and the core snap kinds each switches on
SNAP_KINDS = {"Grid": ("grid",), "Points": ("control", "points"), "Ends": ("end",), "Midpoints": ("mid",),
              "Near": ("nearest",), "Knots": ("knot",), "Origin": ("origin",)}
SNAP_PIXELS = 10.0
MARKER = "snap-marker"


class Placement:
    """The working plane, keep-planar and snap settings of one view, and the adjusting of targets."""

    def __init__(self, plotter: Any, doc: Document) -> None:
        self.plotter, self.doc = plotter, doc
        self.plane: Plane | None = None
        self.keep_planar = True
        self.snaps: set[str] = set()
        self.last_snap: Snap | None = None
        self._curve_plane: Plane | None = None    # the last planar curve's plane (see plane_for)
        self.sketch = Sketch(plotter)

    @property
    def renderer(self) -> Any:
        return self.plotter.renderer

    def kinds(self) -> set[str]:
        return {k for name in self.snaps for k in SNAP_KINDS[name]}

    # ------------------------------------------------------------------ planes
    def plane_for(self, obj: DesignObject) -> Plane | None:
        """The plane a drag of ``obj``'s points stays in: the working plane, else (keep planar)
        the plane of a planar 3-D curve; None leaves the tools' own rule (facing the camera,
        a 2-D curve's z = 0)."""
        if self.plane is not None:
            return self.plane
        if self.keep_planar and len(obj.directions) == 1 and obj.geometry.dimension == 3:
            points = obj.geometry.control_points
            tolerance = 1e-9 * max(1.0, float(np.abs(points).max()))
            # a drag keeps the curve in its plane: the plane found at the press still holds every
            # point, and checking that is one product where the fit is an SVD of all the points
            # (the SVD of a 1000-point curve was 40 % of each drag step)
            known = self._curve_plane
            if known is not None and np.abs(known.signed_distance(points)).max() <= tolerance:
                return known
            self._curve_plane = curve_plane(obj.geometry, tolerance)
            return self._curve_plane
        return None

    def plane_hit(self, obj: DesignObject, xy: tuple[float, float]) -> np.ndarray | None:
        """Where the cursor's ray meets the plane a drag of ``obj`` stays in (None: no such plane)."""
        plane = self.plane_for(obj)
        if plane is None:
            return None
        origin, direction = display_ray(self.renderer, *xy)
        return plane.intersect_ray(origin, direction)

    def adjust(self, target: np.ndarray, obj: DesignObject, xy: tuple[float, float]) -> np.ndarray:
        """A drag's ``target`` for the cursor at display ``xy`` snapped (or itself)."""
        found = self.snap_target(target, obj, xy)
        self.last_snap = found
        self.show_marker(None if found is None else found.point)
        return target if found is None else found.point

    # ------------------------------------------------------------------ snaps
    def snap_target(self, target: np.ndarray, obj: DesignObject, xy: tuple[float, float]) -> Snap | None:
        kinds = self.kinds()
        if not kinds:
            return None
        curves, points = [], []
        for object_id in self.doc.ids():
            other = self.doc.object(object_id)
            if other is obj or other.name == obj.name or not other.display.visible:
                continue
            if len(other.directions) == 1:
                curves.append(other.geometry)
            else:
                points.append(other.points3d())
        cursor = np.asarray(xy, float)

        def pixels(_query: np.ndarray, candidates: np.ndarray) -> np.ndarray:
            return np.linalg.norm(world_to_display(self.renderer, pad3(candidates).reshape(-1, 3)) - cursor, axis=1)

        step = snap_step(obj.points3d())
        found = snap(target, SNAP_PIXELS, kinds, curves, np.vstack(points) if points else None, step, pixels)
        if found is not None and found.kind == "grid" and self.plane is not None:
            found = Snap(self.plane.project(found.point), "grid")
        return found

    def show_marker(self, xyz: np.ndarray | None) -> None:
        self.sketch.points(MARKER, None if xyz is None else pad3(np.atleast_2d(xyz)), color="#00c853",
                           point_size=14, render_points_as_spheres=True)

    def hide_marker(self) -> None:
        self.show_marker(None)

    def end(self) -> None:
        """A drag ended: the snap marker goes."""
        self.hide_marker()
