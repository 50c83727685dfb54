"""Headless rendering of a design to PNG (``knotwork render``): the editor's own scene on an
off-screen pyvista plotter (EGL when there is no display)."""
from __future__ import annotations

import os
from pathlib import Path
from typing import Any, cast

import numpy as np

from core.design.limits import drawable_camera
from core.design.model import Design, DesignObject, with_display
from core.geometry.sampling import (
    DRAW_CURVE_SAMPLES,
    DRAW_DESIGN_SAMPLES,
    DRAW_SURFACE_SAMPLES,
    DRAW_TUBE_SAMPLES,
    drawn_count,
    drawn_per_span,
)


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
    render shows the control points and lines as the editor does, not as specks and hairlines.
    (Lines had grown half as fast, against beads that were the vertex cells of their meshes drawn
    as squares: see :func:`.meshes.polyline`.)"""
    for actor in plotter.actors.values():                    # type: ignore[attr-defined]
        prop = actor.GetProperty() if hasattr(actor, "GetProperty") else None
        if prop is not None and hasattr(prop, "SetPointSize"):
            prop.SetPointSize(prop.GetPointSize() * factor)
            prop.SetLineWidth(prop.GetLineWidth() * factor)


#: a render draws the control points, knot markers and polygon of objects with at most this many
#: control points; beyond it they are one dark mass in any image (and ~1 GB of software GL buffers)
DRAW_CONTROL_POINTS = 2**17


def drawing_budget(design: Design) -> tuple[Design, list[str]]:
    """The design as a render draws it, and a note for each object drawn with fewer samples than
    its ``samples_per_span`` asks: at most ``DRAW_CURVE_SAMPLES`` per curve and
    ``DRAW_SURFACE_SAMPLES`` per surface, and ``DRAW_DESIGN_SAMPLES`` for the whole design (each
    object's share in proportion to its own count). A 1600-pixel image cannot show more; every
    breakpoint is always drawn, so corners stay sharp. An object of more than
    ``DRAW_CONTROL_POINTS`` control points is drawn without its points, knot markers and polygon."""
    wanted = []
    for obj in design.objects:
        if not obj.directions:                      # a point object: one dot, no samples
            wanted.append((0, 1))
            continue
        cap = DRAW_CURVE_SAMPLES if len(obj.directions) == 1 else DRAW_SURFACE_SAMPLES
        per = drawn_per_span(obj.directions, obj.display.samples_per_span, cap)
        wanted.append((per, drawn_count(obj.directions, per)))
    total = sum(count for _, count in wanted)
    share = min(1.0, DRAW_DESIGN_SAMPLES / total) if total else 1.0
    objects: list[DesignObject] = []
    notes: list[str] = []
    for obj, (per, count) in zip(design.objects, wanted):
        if not obj.directions:
            objects.append(obj)
            continue
        if share < 1.0:
            per = drawn_per_span(obj.directions, per, max(1, int(count * share)))
        asked = obj.display.samples_per_span
        if per < asked:
            notes.append(f"object {obj.name[:60]!r}: drawn with {per} samples per span instead of {asked} "
                         f"({drawn_count(obj.directions, per):,} samples; the drawing budget is "
                         f"{DRAW_CURVE_SAMPLES:,} per curve, {DRAW_SURFACE_SAMPLES:,} per surface and "
                         f"{DRAW_DESIGN_SAMPLES:,} per design)")
            obj = with_display(obj, samples_per_span=per)
        points = obj.points3d().shape[0]
        shown = [k for k in ("show_points", "show_knots", "show_polygon", "show_net") if getattr(obj.display, k, False)]
        if points > DRAW_CONTROL_POINTS and shown:
            notes.append(f"object {obj.name[:60]!r}: its {points:,} control points, knot markers and control "
                         f"{'polygon' if len(obj.directions) == 1 else 'net'} are not drawn (a render draws "
                         f"them for at most {DRAW_CONTROL_POINTS:,} control points)")
            obj = with_display(obj, **{k: False for k in shown})
        tube = getattr(obj.display, "tube_radius", 0) > 0 or getattr(obj.display, "radii", None) is not None
        if len(obj.directions) == 1 and tube:
            count = drawn_count(obj.directions, per)
            if count > DRAW_TUBE_SAMPLES:
                notes.append(f"object {obj.name[:60]!r}: its tube is drawn through {DRAW_TUBE_SAMPLES:,} of its "
                             f"{count:,} samples (each becomes a ring of vertices)")
        objects.append(obj)
    return Design(tuple(objects), design.camera, design.description), notes


def _tell_screen(plotter: object, scale: float) -> None:
    """Tell the views the image's screen, as the editor's still frames do (:mod:`.quality`): a
    large object then draws the samples, points and knot markers the image can tell apart
    rather than every one of them. Marks are ``scale`` times the editor's size (see
    :func:`scale_marks`), so points closer than ``scale`` pixels are one mark: a 10^6-point curve
    drew ~300,000 overlapping spheres 40 pixels wide (21 s of software GL) before."""
    from dataclasses import replace

    from . import quality
    from .screen_detail import STILL, screen_of

    spacing = replace(STILL, points=STILL.points * max(scale, 1.0))
    detail = quality.Detail(screen_of(plotter.renderer), spacing)  # type: ignore[attr-defined]
    quality._told[plotter] = detail
    for listener in list(quality._listeners.get(plotter, [])):
        listener(detail)


def render_design(design: Design, out: str | os.PathLike[str], size: tuple[int, int] = (1600, 1200),
                  view: str | None = None, transparent: bool = False) -> Path:
    """Render ``design`` to ``out`` (PNG) within the drawing budget (:func:`drawing_budget`);
    :class:`.drawn_check.NothingDrawn` (nothing written) where the image would show none of its
    visible objects.
    ``view`` None uses the design's camera, else :func:`default_view` (top for flat designs,
    iso otherwise)."""
    _prepare_headless()
    import pyvista as pv

    from .drawn_check import drawn_image, save_png
    from .scene import Scene
    from .views import apply_view

    plotter = pv.Plotter(off_screen=True, window_size=list(size), lighting="three lights")
    try:
        plotter.enable_anti_aliasing("ssaa")     # FXAA is not supported by the EGL / OSMesa builds
        Scene(plotter).show_design(drawing_budget(design)[0])
        scale = SSAA_FACTOR * max(size) / EDITOR_VIEW_PIXELS
        scale_marks(plotter, scale)
        cam = drawable_camera(design.camera)
        if view is None and cam is not None:
            plotter.camera_position = [cam.position, cam.focal_point, cam.view_up]
        else:
            apply_view(plotter, view or default_view(design))
        _tell_screen(plotter, scale)
        target = Path(out)
        if transparent:
            cast(Any, plotter).set_background("white")   # a gradient cannot be transparent; typing varies by release
        save_png(drawn_image(plotter, design, transparent, size), target)   # never a blank image said to be it
        return target
    finally:
        plotter.close()
