"""Where a (u, v) point lies on a trimmed surface: inside the trimmed part, outside it, or on
its boundary (within a tolerance in (u, v)).

The loops are sampled to a quarter of the tolerance (:mod:`.sampling`) and the point tested
against that polygon with GEOS's point-in-polygon (shapely's ``contains_xy``); a point closer
than the tolerance plus the chordal error to the polygon is measured against the exact pcurve
(Newton from the nearest sample, :func:`core.trim.closest.loop_distance`), so "on" means within
``tolerance`` of the true boundary, and any point farther away is on the same side of the
polygon as of the exact loop (the polygon is nearer than that to the loop everywhere).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .model import TrimmedSurface

INSIDE, ON, OUTSIDE = 1, 0, -1
DEFAULT_TOLERANCE = 1e-9          # relative to the domain's size


def classify(trimmed: TrimmedSurface, u: ArrayLike, v: ArrayLike, tolerance: float | None = None) -> NDArray[np.int8]:
    """``INSIDE`` (1), ``ON`` (0) or ``OUTSIDE`` (-1) for each pair ``(u[k], v[k])``."""
    import shapely

    from .closest import loop_distance

    uu, vv = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
    shape = uu.shape
    uu, vv = uu.ravel(), vv.ravel()
    tol = DEFAULT_TOLERANCE * trimmed.domain_size if tolerance is None else float(tolerance)
    chord = max(tol / 4, 1e-7 * trimmed.domain_size)           # rings finer than that cost too much
    rings = trimmed.rings(chord)
    polygon = shapely.Polygon(rings[0], holes=list(rings[1:]))
    shapely.prepare(polygon)
    inside = shapely.contains_xy(polygon, uu, vv)
    near_polygon = shapely.distance(polygon.boundary, shapely.points(uu, vv)) <= tol + chord
    out = np.where(inside, INSIDE, OUTSIDE).astype(np.int8)
    near = np.flatnonzero(near_polygon)
    if near.size:
        exact = loop_distance(trimmed, np.column_stack([uu[near], vv[near]]), chord)
        out[near[exact <= tol]] = ON
        # between tol and tol + chord the polygon may be on the wrong side: ask the exact loop
        unsure = near[(exact > tol) & (exact <= tol + 2 * chord)]
        if unsure.size:
            out[unsure] = _side_exact(trimmed, uu[unsure], vv[unsure], chord)
    return out.reshape(shape)


def _side_exact(trimmed: TrimmedSurface, u: NDArray[np.float64], v: NDArray[np.float64],
                chord: float) -> NDArray[np.int8]:
    """The side of points close to the boundary, against a polygon ten times finer."""
    import shapely

    rings = trimmed.rings(chord / 10)
    polygon = shapely.Polygon(rings[0], holes=list(rings[1:]))
    return np.where(shapely.contains_xy(polygon, u, v), INSIDE, OUTSIDE).astype(np.int8)


def contains(trimmed: TrimmedSurface, u: ArrayLike, v: ArrayLike, tolerance: float | None = None) -> NDArray[np.bool_]:
    """True where the point is inside the trimmed part or on its boundary."""
    return classify(trimmed, u, v, tolerance) >= ON
