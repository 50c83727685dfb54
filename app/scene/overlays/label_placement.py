"""Where text labels of points on a curve go on the screen: beside the curve, not on it.

Each label is a box of known pixel size. It is set off its anchor along the curve's normal on the
screen (the perpendicular of the projected tangent), a gap beyond the box's own extent in that
direction, on the side with more room: the side whose box keeps farther from the obstacles
(control points, the curve's samples, the anchors), above the curve when both have room. A box
whose anchor is in the view is then shifted, as little as possible, to lie wholly inside it;
a label whose anchor is outside the view stays beside it, out of sight, as its point is.
Rhino's and Blender's annotations follow the same rules: beside the point, never over it, never
cut by the view's edge.
"""
from __future__ import annotations

import numpy as np

GAP = 8.0                 # pixels between the curve and the nearest edge of its label
ROOM = 12.0               # clearance beyond which a side is as good as any
EDGE = 2.0                # pixels kept between a label and the view's edge


def box_clearance(centres: np.ndarray, sizes: np.ndarray, obstacles: np.ndarray) -> np.ndarray:
    """Per box (centre (n, 2), size (n, 2)) its distance to the nearest obstacle point (m, 2),
    0 when one lies inside it; ``inf`` without obstacles."""
    if len(obstacles) == 0:
        return np.full(len(centres), np.inf)
    dx = np.maximum(np.abs(obstacles[None, :, 0] - centres[:, None, 0]) - sizes[:, None, 0] / 2, 0.0)
    dy = np.maximum(np.abs(obstacles[None, :, 1] - centres[:, None, 1]) - sizes[:, None, 1] / 2, 0.0)
    return np.sqrt(dx * dx + dy * dy).min(axis=1)


def screen_normals(tangents: np.ndarray) -> np.ndarray:
    """Unit perpendiculars (n, 2) of screen tangents, turned to point up the screen (y grows
    upwards in display coordinates); straight up where a tangent has no length on the screen."""
    normals = np.column_stack([-tangents[:, 1], tangents[:, 0]])
    length = np.linalg.norm(normals, axis=1)
    flat = ~(length > 1e-9)
    normals = np.where(flat[:, None], [0.0, 1.0], normals / np.where(flat, 1.0, length)[:, None])
    down = (normals[:, 1] < 0) | ((normals[:, 1] == 0) & (normals[:, 0] < 0))
    return np.where(down[:, None], -normals, normals)


def place_labels(anchors: np.ndarray, tangents: np.ndarray, sizes: np.ndarray, obstacles: np.ndarray,
                 view: tuple[float, float], gap: float = GAP) -> np.ndarray:
    """Centres (n, 2) in display pixels of labels of ``sizes`` (n, 2) for points at ``anchors``
    (n, 2) whose curve runs along ``tangents`` (n, 2) on the screen, in a view of ``view``
    (width, height) pixels, avoiding ``obstacles`` (m, 2)."""
    anchors, sizes = np.asarray(anchors, float), np.asarray(sizes, float)
    normals = screen_normals(np.asarray(tangents, float))
    # the box's half extent along the normal (its support function), then the gap
    reach = (np.abs(normals[:, 0]) * sizes[:, 0] + np.abs(normals[:, 1]) * sizes[:, 1]) / 2 + gap
    width, height = view
    inside = ((anchors[:, 0] >= 0) & (anchors[:, 0] <= width) & (anchors[:, 1] >= 0) & (anchors[:, 1] <= height))
    candidates, scores = [], []
    for side in (1.0, -1.0):                         # up the screen first: it wins ties
        centres = anchors + side * reach[:, None] * normals
        lo = sizes / 2 + EDGE
        hi = np.array([width, height]) - sizes / 2 - EDGE
        fitted = np.clip(centres, lo, np.maximum(lo, hi))
        centres = np.where(inside[:, None], fitted, centres)
        candidates.append(centres)
        scores.append(np.minimum(box_clearance(centres, sizes, obstacles), ROOM))
    below = scores[1] > scores[0]
    return np.where(below[:, None], candidates[1], candidates[0])
