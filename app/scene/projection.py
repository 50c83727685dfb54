"""Screen <-> world geometry for picking and dragging (vectorised, no VTK picking needed)."""
from __future__ import annotations

from typing import Any

import numpy as np


def world_to_clip(renderer: Any) -> np.ndarray:
    """The camera's world -> clip matrix (4 x 4) for the renderer's current size."""
    width, height = renderer.GetSize()
    matrix = renderer.GetActiveCamera().GetCompositeProjectionTransformMatrix(width / max(height, 1), -1, 1)
    return np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])


def world_to_display(renderer: Any, points: np.ndarray) -> np.ndarray:
    """Display coordinates (pixels, origin bottom-left) of world points (n, 3)."""
    width, height = renderer.GetSize()
    h = np.column_stack([points, np.ones(len(points))]) @ world_to_clip(renderer).T
    ndc = h[:, :3] / h[:, 3:4]
    x0, y0 = renderer.GetOrigin()
    return np.column_stack([x0 + (ndc[:, 0] + 1) * 0.5 * width, y0 + (ndc[:, 1] + 1) * 0.5 * height])


def display_ray(renderer: Any, x: float, y: float) -> tuple[np.ndarray, np.ndarray]:
    """World-space ray (origin, unit direction) through the display pixel (x, y)."""
    ends = []
    for depth in (0.0, 1.0):
        renderer.SetDisplayPoint(float(x), float(y), depth)
        renderer.DisplayToWorld()
        w = np.array(renderer.GetWorldPoint(), dtype=float)
        ends.append(w[:3] / w[3])
    direction = ends[1] - ends[0]
    return ends[0], direction / np.linalg.norm(direction)


def ray_plane(origin: np.ndarray, direction: np.ndarray, point: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """Intersection of a ray with the plane through ``point`` with ``normal``."""
    denom = float(direction @ normal)
    if abs(denom) < 1e-12:
        return point.copy()
    t = float((point - origin) @ normal) / denom
    return origin + t * direction


def view_normal(renderer: Any) -> np.ndarray:
    cam = renderer.GetActiveCamera()
    d = np.array(cam.GetFocalPoint()) - np.array(cam.GetPosition())
    return d / np.linalg.norm(d)


def axis_target(renderer: Any, x: float, y: float, start: np.ndarray, axis: int) -> np.ndarray:
    """Point on the world axis line through ``start`` closest to the mouse ray."""
    origin, direction = display_ray(renderer, x, y)
    a = np.zeros(3)
    a[axis] = 1.0
    # closest points between the lines start + s a and origin + t direction
    w0 = start - origin
    b = float(a @ direction)
    d, e = float(a @ w0), float(direction @ w0)
    denom = 1.0 - b * b
    if denom < 1e-9:
        return start.copy()
    s = (b * e - d) / denom
    return start + s * a
