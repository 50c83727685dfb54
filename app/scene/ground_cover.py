"""Which part of the ground plane the camera sees: the rectangle (in the plane's own u, v) that
the ground grid must cover so that it reaches every edge of the view, wherever the camera looks.

A point ``X(u, v) = origin + u U + v V`` of the plane has clip coordinates
``h = M [X, 1] = A [u, v, 1]``, linear in (u, v) (``M`` the camera's world -> clip matrix). It is
in the view when ``-w <= x <= w`` and ``-w <= y <= w``: four half-planes of (u, v), whose
intersection (with ``w >= 0`` and ``z >= -w``: beyond the near plane, in front of the eye in
both projections) is the seen part — a convex polygon, or
unbounded where the view reaches the horizon. It is cut to the square of half side ``reach``
about the view's centre on the plane, and the square is clipped by the half-planes one by one
(Sutherland and Hodgman's polygon clipping, exact for convex regions); the box of what is left
is the answer.
"""
from __future__ import annotations

import numpy as np

from core.geometry.planes import Plane

REACH = 6.0             # the cut, in camera distances (or drawing extents, the larger)

Box = tuple[float, float, float, float]       # u0, u1, v0, v1


def _clip(polygon: np.ndarray, line: np.ndarray) -> np.ndarray:
    """The part of the convex ``polygon`` (n, 2) where ``line @ [u, v, 1] >= 0``."""
    if len(polygon) == 0:
        return polygon
    value = polygon @ line[:2] + line[2]
    out = []
    for k in range(len(polygon)):
        a, b = polygon[k], polygon[(k + 1) % len(polygon)]
        fa, fb = value[k], value[(k + 1) % len(polygon)]
        if fa >= 0:
            out.append(a)
        if (fa >= 0) != (fb >= 0):
            out.append(a + (b - a) * (fa / (fa - fb)))
    return np.array(out, float).reshape(-1, 2)


def seen_polygon(clip_matrix: np.ndarray, plane: Plane, centre: np.ndarray, reach: float) -> np.ndarray:
    """The part of the plane a camera with world -> clip matrix ``clip_matrix`` (4 x 4) sees,
    within the square of half side ``reach`` about ``centre`` (a point on the plane): a convex
    polygon (n, 2) in ``plane``'s coordinates, empty when it sees none of it."""
    columns = np.column_stack([plane.u_axis, plane.v_axis, plane.origin])        # (u, v, 1) -> world
    a = np.asarray(clip_matrix, float) @ np.vstack([columns, [0.0, 0.0, 1.0]])   # (u, v, 1) -> clip (4 x 3)
    x, y, z, w = a
    cu, cv = plane.to_local(centre)
    polygon = np.array([[cu - reach, cv - reach], [cu + reach, cv - reach],
                        [cu + reach, cv + reach], [cu - reach, cv + reach]])
    for line in (w + x, w - x, w + y, w - y, w, w + z):
        polygon = _clip(polygon, line)
    return polygon


def seen_region(clip_matrix: np.ndarray, plane: Plane, centre: np.ndarray, reach: float) -> Box | None:
    """The bounding box (u0, u1, v0, v1) of :func:`seen_polygon`; None when it is empty."""
    polygon = seen_polygon(clip_matrix, plane, centre, reach)
    if len(polygon) == 0:
        return None
    (u0, v0), (u1, v1) = polygon.min(axis=0), polygon.max(axis=0)
    return float(u0), float(u1), float(v0), float(v1)
