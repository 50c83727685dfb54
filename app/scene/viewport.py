"""The viewport: the editor's 3-D view as one object — render scheduling, standard views,
fitting, 2-D mode, the grid, the camera, screenshots and the hover marker.

Everything that draws asks :meth:`Viewport.request_render`; many requests in one turn of the
event loop cost one render.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pyvista as pv
from PyQt6.QtCore import QObject, QTimer, pyqtSignal

from core.design.model import Camera

from . import style
from .colour_bar import reserved_width
from .framing import frame_points
from .in_front import in_front, keep_in_front, resolve_coincident, set_in_front
from .projection import display_ray, ray_plane, view_normal
from .views import apply_view

ZOOM_STEP = 1.1          # camera zoom per wheel notch


class Viewport(QObject):
    #: emitted after each render (the status bar and profilers follow the frame rate)
    rendered = pyqtSignal(arguments=[])

    def __init__(self, plotter: Any) -> None:
        super().__init__(plotter)
        self.plotter = plotter
        self.two_d = False
        resolve_coincident()                        # lines on surfaces drawn whole (polish 27)
        plotter.renderer.AddObserver("StartEvent", self._follow_two_d)
        self._render_pending = False
        self._frame_pending: np.ndarray | None = None
        self._frame_observer: int | None = None
        # the last fit, kept while the camera stays where the fit put it: a view resized after it
        # (docks filled after a file opens, fonts wider on another machine), or one whose colour
        # bar came or went (the strip kept free for it), is fitted again
        self._fitted: tuple[np.ndarray, tuple[int, int, int], tuple[Any, ...]] | None = None
        plotter.renderer.AddObserver("StartEvent", self._refit_resized)
        self.hover_mesh = pv.PolyData(np.zeros((1, 3)))
        self.hover_actor = plotter.add_mesh(
            self.hover_mesh, color=style.HOVER_COLOR, point_size=style.SELECTED_SIZE,
            render_points_as_spheres=True, pickable=False, reset_camera=False)
        self.hover_actor.SetVisibility(False)
        keep_in_front(plotter, self.hover_actor)    # on a net point drawn over its surface in 2-D mode

    # ------------------------------------------------------------------ rendering
    def request_render(self) -> None:
        """Coalesce redraws: many changes in one event-loop turn cost one render."""
        if not self._render_pending:
            self._render_pending = True
            QTimer.singleShot(0, self._render)

    def _render(self) -> None:
        self._render_pending = False
        self.plotter.render()
        self.rendered.emit()

    # ------------------------------------------------------------------ camera
    def set_view(self, name: str, points: np.ndarray | None = None) -> None:
        apply_view(self.plotter, name)
        self.fit(points)

    def fit(self, points: np.ndarray | None = None) -> None:
        """Fit the camera to ``points`` (the visible objects), filling the view (:mod:`.framing`);
        everything when None."""
        if points is not None and len(points):
            lo, hi = points.min(axis=0), points.max(axis=0)
            pad = 1e-9 + 1e-3 * float(np.max(hi - lo))
            bounds = (lo[0] - pad, hi[0] + pad, lo[1] - pad, hi[1] + pad, lo[2] - pad, hi[2] + pad)
            self.plotter.renderer.reset_camera(render=False, bounds=bounds)   # Plotter.reset_camera always renders
            self._frame_pending = points                      # fill the view, not the bounding sphere:
            self._frame(None)                                 # now, or at the first render with a size
        else:
            self._frame_pending = self._fitted = None
            self.plotter.renderer.reset_camera(render=False)
        self._camera_is_set()
        self.request_render()

    def _camera_is_set(self) -> None:
        """Tell pyvista the camera is placed: its ``Plotter.camera`` resets an unset camera to the
        bounds of every actor (the ground's grid too, which the fit leaves out) when first read."""
        self.plotter.renderer.camera.is_set = True

    def _frame(self, *_: Any) -> None:
        renderer = self.plotter.renderer
        width, height = renderer.GetSize()
        if self._frame_pending is None:
            return
        if width <= 0 or height <= 0:               # not shown yet (opening a file at start)
            if self._frame_observer is None:
                self._frame_observer = renderer.AddObserver("StartEvent", self._frame)
            return
        if self._frame_observer is not None:
            renderer.RemoveObserver(self._frame_observer)
            self._frame_observer = None
        points, self._frame_pending = self._frame_pending, None
        self._frame_now(points, width, height)

    def _frame_now(self, points: np.ndarray, width: int, height: int) -> None:
        """Frame ``points`` in the view, the strip of the colour bars (:func:`.reserved_width`) left free."""
        renderer = self.plotter.renderer
        camera = renderer.GetActiveCamera()
        reserve = reserved_width(renderer)
        if frame_points(camera, points, width / height, reserve=reserve / width):
            renderer.ResetCameraClippingRange()
            self._fitted = (points, (width, height, reserve), _camera_state(camera))

    def _refit_resized(self, *_: Any) -> None:
        """Before a frame: when the view's size changed since the last fit and nobody moved the
        camera since, fit again for the new shape (as the fit itself would have done), so the
        drawing stays whole and centred; any camera move ends this."""
        if self._fitted is None:
            return
        renderer = self.plotter.renderer
        points, size, state = self._fitted
        camera = renderer.GetActiveCamera()
        if _camera_state(camera) != state:
            self._fitted = None
            return
        width, height = renderer.GetSize()
        if width <= 0 or height <= 0 or (width, height, reserved_width(renderer)) == size:
            return
        self._frame_now(points, width, height)

    def camera(self) -> Camera:
        position, focal, up = (tuple(float(x) for x in v[:3]) for v in self.plotter.camera_position)
        return Camera((position[0], position[1], position[2]), (focal[0], focal[1], focal[2]),
                      (up[0], up[1], up[2]))

    def set_camera(self, camera: Camera) -> None:
        self._frame_pending = None                  # a stored camera wins over a pending fit
        self.plotter.camera_position = [camera.position, camera.focal_point, camera.view_up]
        self._camera_is_set()
        self.request_render()

    def zoom_at(self, x: float, y: float, steps: int) -> None:
        """Zoom by ``ZOOM_STEP ** steps`` keeping the world point under display pixel (x, y) in place."""
        renderer = self.plotter.renderer
        camera = renderer.GetActiveCamera()
        factor = ZOOM_STEP ** steps
        focal = np.array(camera.GetFocalPoint())
        origin, direction = display_ray(renderer, x, y)
        target = ray_plane(origin, direction, focal, view_normal(renderer))
        shift = (target - focal) * (1.0 - 1.0 / factor)
        if camera.GetParallelProjection():
            camera.SetParallelScale(camera.GetParallelScale() / factor)
        else:
            camera.Dolly(factor)
        camera.SetFocalPoint(*(np.array(camera.GetFocalPoint()) + shift))
        camera.SetPosition(*(np.array(camera.GetPosition()) + shift))
        renderer.ResetCameraClippingRange()
        self.request_render()

    def set_two_d(self, on: bool, points: np.ndarray | None = None) -> None:
        self.two_d = bool(on)
        if on:
            self.plotter.view_xy(render=False)
            self.plotter.enable_parallel_projection()
        else:
            self.plotter.disable_parallel_projection()
        self.fit(points)

    @property
    def camera_mode(self) -> str:
        """What a drag on empty space does to the camera: "pan" in 2-D mode, else "rotate" (the
        view's tools read it: :mod:`app.interaction.view_tools`)."""
        return "pan" if self.two_d else "rotate"

    def _follow_two_d(self, *_: Any) -> None:
        """At the start of a frame: a surface's net and points over the surface while the view is
        in 2-D mode and still looks straight down (a design's own camera may turn it)."""
        down = self.two_d and abs(float(view_normal(self.plotter.renderer)[2])) > 0.999
        if down != in_front(self.plotter):
            set_in_front(self.plotter, down)

    # ------------------------------------------------------------------ the hover marker
    def show_hover(self, xyz: np.ndarray | None) -> None:
        """The orange marker on the point under the mouse (None hides it)."""
        was = bool(self.hover_actor.GetVisibility())
        if xyz is not None:
            self.hover_mesh.points = np.asarray(xyz, float).reshape(1, 3)
        self.hover_actor.SetVisibility(xyz is not None)
        if xyz is not None or was:
            self.request_render()

    # ------------------------------------------------------------------ images
    def view_size(self) -> tuple[int, int]:
        w, h = self.plotter.window_size
        return int(w), int(h)

    def screenshot(self, path: Path, scale: int, transparent: bool) -> None:
        """PNG of the view at ``scale`` times its size; a gradient background cannot be
        transparent, so a plain one stands in while the image is taken."""
        if transparent:
            self.plotter.set_background("white")
        try:
            self.plotter.render()
            self.plotter.screenshot(str(path), transparent_background=transparent, scale=scale)
        finally:
            if transparent:
                self.plotter.set_background(style.BACKGROUND, top=style.BACKGROUND_TOP)
                self.request_render()


def _camera_state(camera: Any) -> tuple[Any, ...]:
    """What a camera move changes (position, focal point, view-up, angle, parallel scale)."""
    return (camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(), camera.GetViewAngle(),
            camera.GetParallelScale(), camera.GetParallelProjection())
