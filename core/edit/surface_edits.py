"""Edits of a surface's net, as functions returning new surfaces: insert / delete a row or
column of control points, and knot insertion in one direction (The NURBS Book A5.3: curve
insertion applied to every row or column of the homogeneous net)."""
from __future__ import annotations

from typing import Any

import numpy as np

from core.errors import PointCountError, SplineError
from core.geometry.surface import BSplineSurface

AXIS_NAMES = ("u", "v")


def _knots_keeping(surface: BSplineSurface, axis: int) -> tuple[Any, Any]:
    """Knots for a rebuilt surface: ``axis`` regenerated, the other direction kept."""
    out: list[Any] = [None if gen else k for gen, k in zip(surface.knots_generated, surface.knots)]
    out[axis] = None
    return out[0], out[1]


def insert_net_line(surface: BSplineSurface, axis: int, index: int) -> BSplineSurface:
    """Insert a row (axis 0, along u) or column (axis 1, along v) of the net before ``index``:
    the midpoints of the neighbouring lines (a copy of the end line when ``index`` is at an end).
    Knots in that direction are generated anew for the new count."""
    net, w = surface.control_net, surface.weights
    count = net.shape[axis]
    if not 0 <= index <= count:
        raise SplineError(f"index: must be 0..{count}, got {index}")
    take = lambda a, i: np.take(a, [min(max(i, 0), count - 1)], axis=axis)  # noqa: E731
    new_line = 0.5 * (take(net, index - 1) + take(net, index))
    new_w = 0.5 * (take(w, index - 1) + take(w, index))
    net2 = np.concatenate([np.take(net, range(index), axis=axis), new_line,
                           np.take(net, range(index, count), axis=axis)], axis=axis)
    w2 = np.concatenate([np.take(w, range(index), axis=axis), new_w,
                         np.take(w, range(index, count), axis=axis)], axis=axis)
    return BSplineSurface(net2, surface.degree, knots=_knots_keeping(surface, axis), weights=w2, mode=surface.mode)


def remove_net_line(surface: BSplineSurface, axis: int, index: int) -> BSplineSurface:
    """Delete row / column ``index``; refused when the degree in that direction needs more."""
    net = surface.control_net
    count = net.shape[axis]
    p = surface.degree[axis]
    if not 0 <= index < count:
        raise SplineError(f"index: must be 0..{count - 1}, got {index}")
    if count - 1 < p + 1:
        what = "rows" if axis == 0 else "columns"
        raise PointCountError(f"control_net: degree {p} in {AXIS_NAMES[axis]} needs at least {p + 1} {what}; "
                              f"lower the degree before deleting")
    return BSplineSurface(np.delete(net, index, axis=axis), surface.degree, knots=_knots_keeping(surface, axis),
                          weights=np.delete(surface.weights, index, axis=axis), mode=surface.mode)
