"""Dragging a surface by a point ON it: with Surface › Drag by a Point on It ticked,
a press on a visible surface (not on a control point, which the point drag takes first) grabs
the point S(u, v) under the cursor (:func:`app.interaction.surface_hit.surface_at`), and the net
moves by the least change that makes S(u, v) follow the mouse exactly
(:mod:`core.edit.point_on`, the surface form of Fowler & Bartels 1993; The NURBS Book §11.5).
The net points that move (the support of S(u, v), (p + 1)(q + 1) at most) are marked while the
button is down; one undo step; Escape puts it back. With Keep Ends (the default) the corners of a
surface open in both directions stay where they are whenever the drag's support reaches them, so
a surface made from curves keeps its corners on them. When the mode is off, a
press on a surface turns the camera.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.edit.point_on import move_surface_point, move_surface_points, surface_basis, surface_point_support

from .on_object import OnObjectDrag
from .surface_hit import surface_at


def held_corners(surface: Any, u: float, v: float) -> list[tuple[float, float]]:
    """The corners a drag at (u, v) would move (their basis shares a net point with (u, v)'s):
    those Keep Ends holds. A surface closed in a direction has no corners."""
    if any(d.mode == "closed" for d in surface.directions):
        return []
    (u0, u1), (v0, v1) = surface.domain
    here = surface_basis(surface, u, v) != 0
    return [(cu, cv) for cu in (u0, u1) for cv in (v0, v1) if np.any(here & (surface_basis(surface, cu, cv) != 0))]


class SurfaceDrag(OnObjectDrag):
    """The surface-point drag of one view; ``enabled`` is the menu's tick."""

    name = "surface_drag"

    def __init__(self, ctx: Any) -> None:
        super().__init__(ctx)
        self.enabled = False

    def find(self, x: float, y: float) -> tuple[int, tuple[float, ...]] | None:
        return self.surface_at(x, y) if self.enabled else None

    def surface_at(self, x: float, y: float) -> tuple[int, tuple[float, float]] | None:
        return surface_at(self.ctx.renderer, self.objects(), x, y)

    def solve(self, geometry: Any, params: tuple[float, ...], target: np.ndarray) -> Any:
        u, v = params
        corners = held_corners(geometry, u, v) if self.keep_ends else []
        if not corners:
            return move_surface_point(geometry, u, v, target)
        fixed = [geometry.evaluate([cu], [cv])[0, 0] for cu, cv in corners]
        return move_surface_points(geometry, [(u, v), *corners], np.vstack([target, *fixed]))

    def support_of(self, geometry: Any, params: tuple[float, ...]) -> np.ndarray:
        corners = held_corners(geometry, *params) if self.keep_ends else []
        if not corners:
            rows = geometry.control_net.shape[1]
            return np.array([i * rows + j for i, j in surface_point_support(geometry, params[0], params[1])], int)
        moving = surface_basis(geometry, *params) != 0
        for cu, cv in corners:
            corner = surface_basis(geometry, cu, cv)
            moving |= corner != 0
            moving &= corner != 1.0                       # a clamped corner: its net point stays
        return np.flatnonzero(moving.ravel())

    def describe(self, params: tuple[float, ...]) -> str:
        return f"Drag surface at u = {params[0]:.4g}, v = {params[1]:.4g}"
