"""Dragging a surface by a point ON it (issue 22 §4): with Surface › Drag by a Point on It ticked,
a press on a visible surface (not on a control point, which the point dragger takes first) grabs
the point S(u, v) under the cursor, and the net moves by the least change that makes S(u, v)
follow the mouse exactly (:func:`core.edit.point_on.move_surface_point`, the surface form of
Fowler & Bartels 1993; The NURBS Book §11.5). The net points that move (the support of S(u, v),
(p + 1)(q + 1) at most) are marked while the button is down; one undo step; Escape puts it back.

(u, v) under the cursor: the triangles of a 33 × 33 parameter grid that contain the cursor on
screen (the one nearest the camera), then Newton on S(u, v) = o + s d, the cursor's ray, from
the middle of that cell: the grabbed point lies on the ray to rounding, wherever the surface bends.
When the surface is off, a press on it turns the camera as before.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from app.scene.projection import display_ray, world_to_display
from core.edit.point_on import move_surface_point, surface_point_support

from .curve_drag import OnObjectDrag
from .object_pick import SURFACE_GRID, cells_under, geometry_samples

NEWTON_STEPS = 30


def ray_hit(surface: Any, origin: np.ndarray, direction: np.ndarray, u: float, v: float) -> tuple[float, float] | None:
    """(u, v) where the ray ``origin + s direction`` meets ``surface``, by Newton from (u, v) on
    F(u, v, s) = S(u, v) - origin - s direction (the step kept in the domain); None when it does
    not converge (the ray grazes the surface there)."""
    (u0, u1), (v0, v1) = surface.domain
    s = float((surface.evaluate([u], [v])[0, 0] - origin) @ direction)
    size = float(np.linalg.norm(np.ptp(surface.control_net.reshape(-1, 3), axis=0))) or 1.0
    for _ in range(NEWTON_STEPS):
        d = surface.derivatives([u], [v], 1)[:, :, 0, 0]
        residual = d[0, 0] - origin - s * direction
        if float(np.linalg.norm(residual)) <= 1e-13 * size:
            return u, v
        jacobian = np.column_stack([d[1, 0], d[0, 1], -direction])
        try:
            step = np.linalg.solve(jacobian, -residual)
        except np.linalg.LinAlgError:
            return None
        u, v, s = min(max(u + step[0], u0), u1), min(max(v + step[1], v0), v1), s + step[2]
    residual = surface.evaluate([u], [v])[0, 0] - origin - s * direction
    return (u, v) if float(np.linalg.norm(residual)) <= 1e-9 * size else None


class SurfaceDrag(OnObjectDrag):
    """The surface-point drag of one dragger; ``enabled`` is the menu's tick."""

    word = "surface"

    def __init__(self, dragger: Any) -> None:
        super().__init__(dragger)
        self.enabled = False

    def find(self, x: float, y: float) -> tuple[int, tuple[float, ...]] | None:
        return self.surface_at(x, y) if self.enabled else None

    def surface_at(self, x: float, y: float) -> tuple[int, tuple[float, float]] | None:
        """(object id, (u, v)) of the visible surface nearest the camera under display pixel
        (x, y), the point on the cursor's ray; None off every surface."""
        doc, renderer = self.dragger.doc, self.dragger.renderer
        eye = np.asarray(renderer.GetActiveCamera().GetPosition(), float)
        origin, direction = display_ray(renderer, x, y)
        point = np.array([x, y], float)
        best: tuple[float, int, tuple[float, float]] | None = None
        n = SURFACE_GRID
        for object_id in doc.ids():
            obj = doc.object(object_id)
            if len(obj.directions) != 2 or not (obj.display.visible and obj.display.show_surface):
                continue
            surface = obj.geometry
            (u0, u1), (v0, v1) = surface.domain
            us, vs = np.linspace(u0, u1, n), np.linspace(v0, v1, n)     # the grid geometry_samples draws on
            grid = geometry_samples(obj).reshape(n, n, 3)
            cells = cells_under(world_to_display(renderer, grid.reshape(-1, 3)), point)
            for i, j in cells:
                depth = float(np.linalg.norm(grid[i, j] - eye))
                if best is not None and depth >= best[0]:
                    continue
                hit = ray_hit(surface, origin, direction, 0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1]))
                if hit is not None:
                    depth = float(np.linalg.norm(surface.evaluate([hit[0]], [hit[1]])[0, 0] - eye))
                    if best is None or depth < best[0]:
                        best = (depth, object_id, hit)
        return None if best is None else (best[1], best[2])

    def solve(self, geometry: Any, params: tuple[float, ...], target: np.ndarray) -> Any:
        return move_surface_point(geometry, params[0], params[1], target)

    def support_of(self, geometry: Any, params: tuple[float, ...]) -> np.ndarray:
        rows = geometry.control_net.shape[1]
        return np.array([i * rows + j for i, j in surface_point_support(geometry, params[0], params[1])], int)

    def describe(self, params: tuple[float, ...]) -> str:
        return f"Drag surface at u = {params[0]:.4g}, v = {params[1]:.4g}"
