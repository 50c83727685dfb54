"""Which object a click in the view means when it is not on a control point: the curve or point
object drawn within a few pixels of it (the nearest), else the surface under it (the nearest to the camera);
and where on a curve a pixel is (:func:`curve_at`, for the curve drag and the point pick).

Everything is measured on the screen from the objects' own geometry, sampled here (a curve at 16
points per knot span, a surface on a 33 x 33 grid), so the answer does not depend on what the
scene happens to draw at the moment. Hidden objects are never picked.
"""
from __future__ import annotations

from typing import Any, Iterable

import numpy as np

from app.scene.projection import world_to_display
from core.design.model import DesignObject
from core.geometry.points import pad3
from core.geometry.sampling import breakpoint_parameters, span_samples

PICK_PIXELS = 8.0
PER_SPAN = 16
SURFACE_GRID = 33
#: samples per knot span of the curve search (refined on the screen segments either side)
SAMPLES_PER_SPAN = 12


def geometry_samples(obj: DesignObject) -> np.ndarray:
    """Points on the object (n, 3): a polyline along a curve, a row-major grid on a surface, the
    location of a point object."""
    if not obj.directions:
        return obj.points3d()
    if len(obj.directions) == 1:                 # narrows obj to a CurveObject
        curve = obj.geometry
        breaks = breakpoint_parameters(curve.direction)
        steps = np.linspace(0.0, 1.0, PER_SPAN, endpoint=False)
        params = np.append((breaks[:-1, None] + np.diff(breaks)[:, None] * steps).ravel(), breaks[-1])
        return pad3(curve.evaluate(params))
    surface = obj.geometry
    (u0, u1), (v0, v1) = surface.domain
    grid = surface.evaluate(np.linspace(u0, u1, SURFACE_GRID), np.linspace(v0, v1, SURFACE_GRID))
    return grid.reshape(-1, 3)


def _segment_distance(xy: np.ndarray, point: np.ndarray) -> float:
    """Smallest distance in pixels from ``point`` to the polyline through ``xy``."""
    if len(xy) == 1:
        return float(np.hypot(*(xy[0] - point)))
    a, b = xy[:-1], xy[1:]
    ab = b - a
    length2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-24)
    t = np.clip(np.einsum("ij,ij->i", point - a, ab) / length2, 0.0, 1.0)
    nearest = a + t[:, None] * ab
    return float(np.min(np.hypot(*(nearest - point).T)))


def cells_under(xy: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Indices of the grid quads' triangles (as the quad's first corner) containing ``point``."""
    n = SURFACE_GRID
    g = xy.reshape(n, n, 2)
    hits = []
    for a, b, c in ((g[:-1, :-1], g[1:, :-1], g[1:, 1:]), (g[:-1, :-1], g[1:, 1:], g[:-1, 1:])):
        v0, v1, v2 = c - a, b - a, point - a
        d00 = np.sum(v0 * v0, -1)
        d01 = np.sum(v0 * v1, -1)
        d11 = np.sum(v1 * v1, -1)
        d20 = np.sum(v2 * v0, -1)
        d21 = np.sum(v2 * v1, -1)
        denom = d00 * d11 - d01 * d01
        with np.errstate(divide="ignore", invalid="ignore"):      # degenerate triangles: refused below
            s = (d11 * d20 - d01 * d21) / denom
            t = (d00 * d21 - d01 * d20) / denom
            inside = (np.abs(denom) > 1e-12) & (s >= 0) & (t >= 0) & (s + t <= 1)
        hits.append(np.argwhere(inside))
    return np.vstack(hits)


def pick_object(renderer: Any, objects: Iterable[tuple[int, DesignObject]], x: float, y: float,
                pixels: float = PICK_PIXELS) -> int | None:
    """Id of the visible object under display pixel (x, y), or None (a click on empty space)."""
    point = np.array([x, y], float)
    eye = np.asarray(renderer.GetActiveCamera().GetPosition(), float)
    best_curve: tuple[float, int] | None = None
    best_surface: tuple[float, int] | None = None
    for object_id, obj in objects:
        if not obj.display.visible:
            continue
        samples = geometry_samples(obj)
        xy = world_to_display(renderer, samples)
        if len(obj.directions) <= 1:                  # a curve's line, a point object's dot
            distance = _segment_distance(xy, point)
            if distance <= pixels and (best_curve is None or distance < best_curve[0]):
                best_curve = (distance, object_id)
            continue
        cells = cells_under(xy, point)
        if len(cells):
            grid = samples.reshape(SURFACE_GRID, SURFACE_GRID, 3)
            depth = float(min(np.linalg.norm(grid[i, j] - eye) for i, j in cells))
            if best_surface is None or depth < best_surface[0]:
                best_surface = (depth, object_id)
    chosen = best_curve or best_surface
    return None if chosen is None else chosen[1]


def inside_rectangle(renderer: Any, points: np.ndarray, rect: tuple[float, float, float, float]) -> np.ndarray:
    """Mask of the world points (n, 3) whose screen position lies in the display rectangle."""
    x0, y0, x1, y1 = rect
    xy = world_to_display(renderer, points)
    return (xy[:, 0] >= x0) & (xy[:, 0] <= x1) & (xy[:, 1] >= y0) & (xy[:, 1] <= y1)


def nearest_parameter(screen: np.ndarray, params: np.ndarray, xy: np.ndarray) -> tuple[float, float]:
    """(t, pixel distance) of the point of the screen polyline ``screen`` (n, 2) sampled at
    ``params`` nearest to ``xy``: the nearest sample, refined on its two segments."""
    d = np.linalg.norm(screen - xy, axis=1)
    i = int(np.argmin(d))
    best_t, best_d = float(params[i]), float(d[i])
    for j in (i - 1, i):
        if j < 0 or j + 1 >= len(params):
            continue
        a, b = screen[j], screen[j + 1]
        ab = b - a
        length2 = float(ab @ ab)
        if length2 == 0.0:
            continue
        s = min(max(float((xy - a) @ ab) / length2, 0.0), 1.0)
        dist = float(np.linalg.norm(a + s * ab - xy))
        if dist < best_d:
            best_t, best_d = float(params[j] + s * (params[j + 1] - params[j])), dist
    return best_t, best_d


def curve_at(renderer: Any, objects: Iterable[tuple[int, DesignObject]], x: float, y: float,
             pixels: float = PICK_PIXELS) -> tuple[int, float] | None:
    """(object id, t) of the visible curve whose line passes within ``pixels`` of display pixel
    (x, y) (the nearest), if any."""
    xy = np.array([x, y], float)
    best: tuple[float, int, float] | None = None
    for object_id, obj in objects:
        if len(obj.directions) != 1 or not (obj.display.visible and obj.display.show_curve):
            continue
        curve = obj.geometry
        params = span_samples(curve.direction, SAMPLES_PER_SPAN)
        screen = world_to_display(renderer, pad3(curve.evaluate(params)))
        t, dist = nearest_parameter(screen, params, xy)
        if dist <= pixels and (best is None or dist < best[0]):
            best = (dist, object_id, t)
    return None if best is None else (best[1], best[2])
