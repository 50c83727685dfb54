"""Headless rendering of a design to PNG (``knotwork render``): the editor's own scene on an
off-screen pyvista plotter (EGL when there is no display)."""
from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from core.design.model import Design
from core.design.limits import drawable_camera


def _prepare_headless() -> None:
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")


def default_view(design: Design) -> str:
    """"top" when every object lies in the plane z = 0, else "iso"."""
    for obj in design.objects:
        if np.any(obj.points3d()[:, 2] != 0):
            return "iso"
    return "top"


EDITOR_VIEW_PIXELS = 720     # the editor's view is about this wide: its point and line sizes are for it
SSAA_FACTOR = 2              # SSAA draws at twice the size and shrinks: marks must be twice as big


def scale_marks(plotter: object, factor: float) -> None:
    """Point sizes and line widths are in pixels: scale them with the image, so a 1600-pixel
    render shows the control points as the editor does, not as specks (lines grow half as
    fast: wide lines of many short segments look beaded on software GL)."""
    for actor in plotter.actors.values():                    # type: ignore[attr-defined]
        prop = actor.GetProperty() if hasattr(actor, "GetProperty") else None
        if prop is not None and hasattr(prop, "SetPointSize"):
            prop.SetPointSize(prop.GetPointSize() * factor)
            prop.SetLineWidth(prop.GetLineWidth() * max(1.0, factor / 2))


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
        plotter.enable_anti_aliasing("ssaa")     # FXAA is not supported by the EGL / OSMesa builds
        Scene(plotter).show_design(design)
        scale_marks(plotter, SSAA_FACTOR * max(size) / EDITOR_VIEW_PIXELS)
        cam = drawable_camera(design.camera)
        if view is None and cam is not None:
            plotter.camera_position = [cam.position, cam.focal_point, cam.view_up]
        else:
            apply_view(plotter, view or default_view(design))
        target = Path(out)
        if transparent:
            plotter.set_background("white")  # type: ignore[arg-type]  # a gradient cannot be transparent
        plotter.screenshot(str(target), transparent_background=transparent, window_size=list(size))
        return target
    finally:
        plotter.close()
