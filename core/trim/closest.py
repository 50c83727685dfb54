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

from .model import TrimmedSurface
from .pointwise import point_derivatives
from .sampling import loop_samples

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
    """The distance in (u, v) from each point (K, 2) to the exact boundary (all loops)."""
    best = np.full(points.shape[0], np.inf)
    for loop in trimmed.loops:
        ring, which, params = loop_samples(loop.curves, chord)
        nearest = _nearest(points, ring)
        for k, curve in enumerate(loop.curves):
            mine = which[nearest] == k
            if not mine.any():
                continue
            t = _newton_on_curve(curve, params[nearest[mine]], points[mine])
            d = np.linalg.norm(curve.evaluate(t) - points[mine], axis=1)
            at_sample = np.linalg.norm(ring[nearest[mine]] - points[mine], axis=1)
            best[mine] = np.minimum(best[mine], np.minimum(d, at_sample))
    return best


def _nearest(points: FloatArray, ring: FloatArray) -> NDArray[np.intp]:
    """The index of the ring's sample nearest to each point (a k-d tree)."""
    from scipy.spatial import cKDTree

    return np.asarray(cKDTree(ring).query(points)[1], np.intp)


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
