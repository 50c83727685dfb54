"""Standard camera views (iso, top, front, side) and fitting the camera to the scene."""
from __future__ import annotations

from typing import Any

VIEWS = ("iso", "top", "front", "side")


def apply_view(plotter: Any, view: str) -> None:
    """Point the camera along a standard direction and fit everything visible."""
    if view == "iso":
        plotter.view_isometric(render=False)
    elif view == "top":
        plotter.view_xy(render=False)
    elif view == "front":
        plotter.view_xz(render=False)
    elif view == "side":
        plotter.view_yz(render=False)
    else:
        raise ValueError(f"view: must be one of {', '.join(VIEWS)}, got {view!r}")
    plotter.renderer.reset_camera(render=False)          # Plotter.reset_camera always renders
