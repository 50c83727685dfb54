"""Closest points: of a (u, v) point to the exact trim loops, and of a 3-D point to the
trimmed face.

On a pcurve, the foot of a point is found by Newton's method on ``(C(t) - q) . C'(t) = 0``
(The NURBS Book, section 6.1, eq. 6.3) from the nearest sample of the loop's polygon, the step
kept inside the pcurve's domain. On the face, the foot is first sought on the whole surface
(Newton on the two equations of section 6.1, eq. 6.6, from the nearest point of a grid); if it
falls outside the trim, the answer is the nearest point of the boundary (the 3-D trim edges),
as Rhino's and OpenCASCADE's projections onto a face do.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.geometry.curve import BSplineCurve

from .model import TrimLoop, TrimmedSurface
from .pointwise import point_derivatives
from .sampling import loop_samples, segment_ends

FloatArray = NDArray[np.float64]
NEWTON_STEPS = 12


def _newton_on_curve(curve: BSplineCurve, t: FloatArray, q: FloatArray) -> FloatArray:
    lo, hi = curve.domain
    for _ in range(NEWTON_STEPS):
        d = curve.derivatives(t, 2)
        r = d[0] - q
        f = np.einsum("kd,kd->k", r, d[1])
        df = np.einsum("kd,kd->k", d[1], d[1]) + np.einsum("kd,kd->k", r, d[2])
        step = np.where(np.abs(df) > 1e-300, f / np.where(df == 0, 1, df), 0.0)
        t = np.clip(t - step, lo, hi)
        if np.all(np.abs(step) <= 1e-15 * max(hi - lo, 1.0)):
            break
    return t


def loop_distance(trimmed: TrimmedSurface, points: FloatArray, chord: float) -> FloatArray:
    """The distance in (u, v) from each point (K, 2) to the exact boundary (all loops). Newton
    starts on the pcurve of the polygon's nearest segment (GEOS's ``line_locate_point``), at the
    parameter interpolated there, and from the samples either side of that segment, each on its
    own pcurve: the nearest sample alone may sit on another pcurve than the nearest part of a
    long segment, and a foot across a joint or seam is reached only from its other side."""
    import shapely

    best = np.full(points.shape[0], np.inf)
    samples = [loop_samples(loop.curves, chord) for loop in trimmed.loops]
    where = shapely.points(points)
    # the exact loop is within ``chord`` of its polygon: a loop whose polygon is farther than the
    # nearest polygon by more than twice that cannot hold the nearest point, and is skipped
    gaps = np.array([shapely.distance(shapely.LinearRing(np.vstack([r, r[:1]])), where) for r, _, _ in samples])
    bound = gaps.min(axis=0) + 2 * chord
    for loop, (ring, which, params), gap in zip(trimmed.loops, samples, gaps):
        near = np.flatnonzero(gap <= bound)
        if near.size:
            best[near] = np.minimum(best[near], _loop_distance(loop, ring, which, params, points[near]))
    return best


def _loop_distance(loop: TrimLoop, ring: FloatArray, which: NDArray[np.intp], params: FloatArray,
                   points: FloatArray) -> FloatArray:
    """The distance from each point to one loop (see :func:`loop_distance`)."""
    import shapely

    best = np.full(points.shape[0], np.inf)
    t_end = segment_ends(loop.curves, which, params)
    closed = np.vstack([ring, ring[:1]])
    lengths = np.linalg.norm(np.diff(closed, axis=0), axis=1)
    along = np.concatenate([[0.0], np.cumsum(lengths)])
    s = np.asarray(shapely.line_locate_point(shapely.LineString(closed), shapely.points(points)), float)
    k = np.clip(np.searchsorted(along, s, "right") - 1, 0, ring.shape[0] - 1)
    share = np.clip((s - along[k]) / np.where(lengths[k] > 0, lengths[k], 1.0), 0.0, 1.0)
    nxt, prv = (k + 1) % ring.shape[0], (k - 1) % ring.shape[0]
    # the foot may lie across a joint of the pcurves (or a closed pcurve's own seam), where Newton
    # from segment k stops at an end: the neighbouring segments' samples start it there too
    starts = ((which[k], params[k] + share * (t_end[k] - params[k])), (which[nxt], params[nxt]),
              (which[prv], params[prv]))
    for owner, t0 in starts:
        for c in np.unique(owner).tolist():
            mine = np.flatnonzero(owner == c)
            curve = loop.curves[c]
            t = _newton_on_curve(curve, t0[mine], points[mine])
            d = np.linalg.norm(curve.evaluate(t)[:, :2] - points[mine], axis=1)
            best[mine] = np.minimum(best[mine], d)
    for vertex in (k, nxt):                                   # samples are points of the loop
        best = np.minimum(best, np.linalg.norm(ring[vertex] - points, axis=1))
    return best


@dataclass(frozen=True)
class FacePoint:
    """The closest point of a trimmed face: its (u, v), the 3-D point and its distance."""

    uv: tuple[float, float]
    point: FloatArray
    distance: float
    on_boundary: bool


def closest_point(trimmed: TrimmedSurface, target: ArrayLike, grid: int = 33) -> FacePoint:
    """The point of the trimmed face nearest to ``target`` (3-D)."""
    from .classify import contains
    from .edges import loop_edges

    q = np.asarray(target, float).reshape(3)
    s = trimmed.surface
    (u0, u1), (v0, v1) = s.domain
    uu, vv = np.meshgrid(np.linspace(u0, u1, grid), np.linspace(v0, v1, grid), indexing="ij")
    inside = contains(trimmed, uu, vv)
    values = s.evaluate(uu[:, 0], vv[0])
    dist = np.where(inside, np.linalg.norm(values - q, axis=-1), np.inf)
    i, j = np.unravel_index(np.argmin(dist), dist.shape)
    u, v = float(uu[i, j]), float(vv[i, j])
    for _ in range(2 * NEWTON_STEPS):
        p, su, sv = (a[0] for a in point_derivatives(s, np.array([u]), np.array([v])))
        r = p - q
        jac = np.array([[su @ su, su @ sv], [su @ sv, sv @ sv]])
        rhs = -np.array([r @ su, r @ sv])
        try:
            du, dv = np.linalg.solve(jac, rhs)
        except np.linalg.LinAlgError:
            break
        u, v = float(np.clip(u + du, u0, u1)), float(np.clip(v + dv, v0, v1))
        if abs(du) + abs(dv) <= 1e-15 * trimmed.domain_size:
            break
    candidates: list[FacePoint] = []
    if contains(trimmed, [u], [v])[0]:
        p = s.evaluate([u], [v])[0, 0]
        candidates.append(FacePoint((u, v), p, float(np.linalg.norm(p - q)), False))
    for edge in loop_edges(trimmed, samples=grid):
        k = int(np.argmin(np.linalg.norm(edge.points - q, axis=1)))
        candidates.append(FacePoint(tuple(edge.uv[k]), edge.points[k], float(np.linalg.norm(edge.points[k] - q)), True))
    return min(candidates, key=lambda c: c.distance)
