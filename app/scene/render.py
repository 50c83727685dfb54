"""Headless rendering of a design to PNG (``knotwork render``): the editor's own scene on an
off-screen pyvista plotter (EGL when there is no display)."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from core.design import Design
from core.design_limits import drawable_camera


def _prepare_headless() -> None:
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


def default_view(design: Design) -> str:
    """"top" when every object lies in the plane z = 0, else "iso"."""
    for obj in design.objects:
        if np.any(obj.points3d()[:, 2] != 0):
            return "iso"
    return "top"


def render_design(design: Design, out: str | os.PathLike[str], size: tuple[int, int] = (1600, 1200),
                  view: str | None = None, transparent: bool = False) -> Path:
    """Render ``design`` to ``out`` (PNG). ``view`` None uses the design's camera, else
    :func:`default_view` (top for flat designs, iso otherwise)."""
    _prepare_headless()
    import pyvista as pv

    from .scene import Scene
    from .views import apply_view

    plotter = pv.Plotter(off_screen=True, window_size=list(size), lighting="three lights")
    try:
        plotter.enable_anti_aliasing("fxaa")
        Scene(plotter).show_design(design)
        cam = drawable_camera(design.camera)
        if view is None and cam is not None:
            plotter.camera_position = [cam.position, cam.focal_point, cam.view_up]
        else:
            apply_view(plotter, view or default_view(design))
        target = Path(out)
        if transparent:
            plotter.set_background("white")        # a gradient background cannot be transparent
        plotter.screenshot(str(target), transparent_background=transparent, window_size=list(size))
        return target
    finally:
        plotter.close()
