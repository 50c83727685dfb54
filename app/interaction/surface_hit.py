"""Where the cursor's ray meets a visible surface: (u, v) under a display pixel (for the surface
drag and the point pick).

The triangles of a 33 × 33 parameter grid that contain the cursor on screen (the one nearest the
camera), then Newton on S(u, v) = o + s d, the cursor's ray, from the middle of that cell: the
point found lies on the ray to rounding, wherever the surface bends.
"""
from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from app.scene.projection import display_ray, world_to_display
from core.design.model import DesignObject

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


def surface_at(renderer: Any, objects: Iterable[tuple[int, DesignObject]], x: float, y: float
               ) -> tuple[int, tuple[float, float]] | None:
    """(object id, (u, v)) of the visible surface nearest the camera under display pixel (x, y),
    the point on the cursor's ray; None off every surface."""
    eye = np.asarray(renderer.GetActiveCamera().GetPosition(), float)
    origin, direction = display_ray(renderer, x, y)
    point = np.array([x, y], float)
    best: tuple[float, int, tuple[float, float]] | None = None
    n = SURFACE_GRID
    for object_id, obj in objects:
        if len(obj.directions) != 2 or not (obj.display.visible and obj.display.show_surface):
            continue
        surface = obj.geometry
        (u0, u1), (v0, v1) = surface.domain
        us, vs = np.linspace(u0, u1, n), np.linspace(v0, v1, n)     # the grid geometry_samples draws on
        grid = geometry_samples(obj).reshape(n, n, 3)
        for i, j in cells_under(world_to_display(renderer, grid.reshape(-1, 3)), point):
            depth = float(np.linalg.norm(grid[i, j] - eye))
            if best is not None and depth >= best[0]:
                continue
            hit = ray_hit(surface, origin, direction, 0.5 * (us[i] + us[i + 1]), 0.5 * (vs[j] + vs[j + 1]))
            if hit is not None:
                depth = float(np.linalg.norm(surface.evaluate([hit[0]], [hit[1]])[0, 0] - eye))
                if best is None or depth < best[0]:
                    best = (depth, object_id, hit)
    return None if best is None else (best[1], best[2])
