"""Convex hulls of control points (scipy's Qhull), degenerate cases included.

The convex hull property: a B-spline with positive weights lies in the hull of its control
points, and each span lies in the hull of its p+1 supporting points (the *strong* hull).
``convex_hull`` never raises for finite input: it returns a 3-D polyhedron, the in-plane polygon
when the points are coplanar, a segment when collinear, and a point when they coincide.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


@dataclass(frozen=True)
class Hull:
    """A convex hull: ``kind`` is "polyhedron", "polygon", "segment" or "point".

    ``vertices`` are hull vertices in the input coordinates; ``triangles`` index them (the
    boundary of a polyhedron, a fan over a polygon; empty otherwise); for a polygon ``loop``
    orders the vertices around the boundary.
    """

    kind: str
    vertices: FloatArray
    triangles: IntArray
    loop: IntArray

    def contains(self, points: ArrayLike, tol: float = 1e-9) -> NDArray[np.bool_]:
        """Which ``points`` lie in the hull, within ``tol`` times its size."""
        q = np.atleast_2d(np.asarray(points, dtype=float))
        centre = self.vertices.mean(axis=0)
        size = max(float(np.abs(self.vertices - centre).max()), 1e-300)
        eps = tol * size
        if self.kind == "point":
            return np.linalg.norm(q - centre, axis=1) <= eps
        basis, rank = _frame(self.vertices)
        local = (q - centre) @ basis.T
        off_plane = np.linalg.norm(local[:, rank:], axis=1) if local.shape[1] > rank else 0.0
        inside = np.asarray(off_plane <= eps)
        verts = (self.vertices - centre) @ basis[:rank].T
        if rank == 1:
            lo, hi = verts.min(), verts.max()
            return inside & (local[:, 0] >= lo - eps) & (local[:, 0] <= hi + eps)
        from scipy.spatial import ConvexHull  # imported when first needed: see convex_hull

        hull = ConvexHull(verts)
        signed = local[:, :rank] @ hull.equations[:, :-1].T + hull.equations[:, -1]
        return inside & np.all(signed <= eps, axis=1)


def _frame(points: FloatArray, rel_tol: float = 1e-10) -> tuple[FloatArray, int]:
    """Orthonormal axes of the points' spread (rows) and the affine rank."""
    centred = points - points.mean(axis=0)
    _, sing, vt = np.linalg.svd(centred, full_matrices=True)
    scale = sing[0] if sing.size else 0.0
    rank = int(np.count_nonzero(sing > rel_tol * scale)) if scale > 0 else 0
    return vt, rank


def convex_hull(points: ArrayLike) -> Hull:
    """Convex hull of 2-D or 3-D points (Qhull via scipy), degrading gracefully with rank."""
    # scipy.spatial takes ~0.1 s to import and the editor's first frame shows no hull: import it
    # on the first hull instead of at start-up
    from scipy.spatial import ConvexHull, QhullError

    pts = np.atleast_2d(np.asarray(points, dtype=float))
    empty = np.empty((0, 3), dtype=np.intp)
    if pts.shape[0] == 0:
        raise ValueError("points: need at least one point for a convex hull")
    basis, rank = _frame(pts)
    centre = pts.mean(axis=0)
    if rank == 0:
        return Hull("point", pts[:1].copy(), empty, np.zeros(1, dtype=np.intp))
    local = (pts - centre) @ basis[:rank].T
    if rank == 1:
        ends = np.array([np.argmin(local[:, 0]), np.argmax(local[:, 0])])
        return Hull("segment", pts[ends], empty, np.arange(2))
    if rank == 2 or pts.shape[1] == 2:
        try:
            hull = ConvexHull(local[:, :2])
        except QhullError:
            return _segment_fallback(pts, local)
        verts = hull.vertices                       # counter-clockwise loop in 2-D
        fan = np.array([[0, i, i + 1] for i in range(1, len(verts) - 1)], dtype=np.intp)
        return Hull("polygon", pts[verts], fan.reshape(-1, 3), np.arange(len(verts)))
    try:
        hull = ConvexHull(pts)
    except QhullError:
        return convex_hull(_flatten(pts, basis, centre))
    used = np.unique(hull.simplices)
    remap = np.full(pts.shape[0], -1, dtype=np.intp)
    remap[used] = np.arange(used.size)
    return Hull("polyhedron", pts[used], remap[hull.simplices], np.arange(used.size))


def _segment_fallback(pts: FloatArray, local: FloatArray) -> Hull:
    ends = np.array([np.argmin(local[:, 0]), np.argmax(local[:, 0])])
    return Hull("segment", pts[ends], np.empty((0, 3), dtype=np.intp), np.arange(2))


def _flatten(pts: FloatArray, basis: FloatArray, centre: FloatArray) -> FloatArray:
    """Project nearly coplanar points onto their best plane (Qhull refused a thin 3-D hull)."""
    local = (pts - centre) @ basis[:2].T
    return centre + local @ basis[:2]


def strong_convex_hulls(curve: "object") -> list[Hull]:
    """One hull per non-empty span of a curve, from the p+1 control points supporting it."""
    from core.geometry.curve import BSplineCurve

    if not isinstance(curve, BSplineCurve):
        raise TypeError("curve: must be a BSplineCurve")
    p = curve.degree
    pts = curve.wrapped_control_points
    return [convex_hull(pts[s - p: s + 1]) for s in curve.span_basis.spans]
