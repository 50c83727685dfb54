"""Point inversion and intersections (The NURBS Book section 6.1): the closest point of a curve
or surface to a point (Newton on ``C'(u) . (C(u) - P) = 0``, eqs. 6.3-6.4, and its surface form,
eqs. 6.6-6.7, started from the best of dense samples), curve-curve intersections (Newton on
``A(s) - B(t) = 0`` from the local minima of the sampled distance) and curve-plane intersections
(sign changes of the signed distance, refined by Brent's method to the last ulp).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.errors import ControlPointError
from core.geometry.curve import BSplineCurve
from core.geometry.planes import Plane
from core.geometry.sampling import span_samples

from .closest import closest_point, closest_point_curve, closest_point_surface

__all__ = ["closest_point", "closest_point_curve", "closest_point_surface", "intersect", "intersect_curves",
           "intersect_plane"]

FloatArray = NDArray[np.float64]


def _pad(points: FloatArray) -> FloatArray:
    return points if points.shape[-1] == 3 else np.concatenate([points, np.zeros(points.shape[:-1] + (1,))], -1)


def _refine_pair(a: BSplineCurve, b: BSplineCurve, s: float, t: float) -> tuple[float, float, float]:
    """Gauss-Newton on ``A(s) - B(t)`` from (s, t), kept in the domains; the distance reached."""
    (al, ah), (bl, bh) = a.domain, b.domain
    for _ in range(60):
        da, db = a.derivatives([s], 1)[:, 0], b.derivatives([t], 1)[:, 0]
        f = da[0] - db[0]
        jac = np.column_stack([da[1], -db[1]])
        step = np.linalg.lstsq(jac, -f, rcond=None)[0]
        ns, nt = min(max(s + step[0], al), ah), min(max(t + step[1], bl), bh)
        done = abs(ns - s) <= 1e-16 * max(1.0, abs(s)) and abs(nt - t) <= 1e-16 * max(1.0, abs(t))
        s, t = ns, nt
        if done:
            break
    return s, t, float(np.linalg.norm(a.evaluate([s])[0] - b.evaluate([t])[0]))


def intersect_curves(a: BSplineCurve, b: BSplineCurve,
                     tolerance: float = 1e-9) -> list[tuple[float, float, FloatArray]]:
    """Every intersection ``(s, t, point)`` of two curves (sorted by s) where they come within
    ``tolerance`` (relative to their size) of each other."""
    if a.dimension != b.dimension:
        a3, b3 = (c.with_control_points(_pad(c.control_points)) for c in (a, b))
        return intersect_curves(a3, b3, tolerance)
    s = span_samples(a.direction, 8 * (a.degree + 1))
    t = span_samples(b.direction, 8 * (b.degree + 1))
    pa, pb = a.evaluate(s), b.evaluate(t)
    dist = np.linalg.norm(pa[:, None, :] - pb[None, :, :], axis=2)
    padded = np.pad(dist, 1, constant_values=np.inf)
    neighbours = np.min([padded[1 + di:1 + di + dist.shape[0], 1 + dj:1 + dj + dist.shape[1]]
                         for di in (-1, 0, 1) for dj in (-1, 0, 1) if di or dj], axis=0)
    reach = 2.0 * max(np.linalg.norm(np.diff(pa, axis=0), axis=1).max(),
                      np.linalg.norm(np.diff(pb, axis=0), axis=1).max())
    candidates = np.argwhere((dist <= neighbours) & (dist <= reach))
    scale = max(1.0, float(np.abs(pa).max()), float(np.abs(pb).max()))
    found: list[tuple[float, float, FloatArray]] = []
    for i, j in candidates:
        si, tj, gap = _refine_pair(a, b, float(s[i]), float(t[j]))
        if gap > tolerance * scale:
            continue
        if any(abs(si - f[0]) <= 1e-9 and abs(tj - f[1]) <= 1e-9 for f in found):
            continue
        found.append((si, tj, 0.5 * (a.evaluate([si])[0] + b.evaluate([tj])[0])))
    return sorted(found, key=lambda f: f[0])


def intersect_plane(curve: BSplineCurve, plane: Plane) -> list[tuple[float, FloatArray]]:
    """Every crossing ``(u, point)`` of ``curve`` through ``plane``, sorted by u (roots of the
    signed distance bracketed by dense samples and refined by Brent's method)."""
    from scipy.optimize import brentq

    origin = np.asarray(plane.origin, float)
    normal = np.asarray(plane.normal, float)
    if origin.size != 3 or normal.size != 3 or not np.linalg.norm(normal) > 0:
        raise ControlPointError(f"plane: needs a 3-D point and a non-zero 3-D normal, got {plane!r}")
    normal = normal / np.linalg.norm(normal)

    def signed(u: FloatArray) -> FloatArray:
        return (_pad(curve.evaluate(np.atleast_1d(u))) - origin) @ normal

    u = span_samples(curve.direction, 16 * (curve.degree + 1))
    f = signed(u)
    roots = [float(x) for x in u[f == 0]]
    for k in np.flatnonzero(f[:-1] * f[1:] < 0):
        roots.append(brentq(lambda x: float(signed(x)[0]), u[k], u[k + 1], xtol=1e-300, rtol=8.9e-16, maxiter=200))
    roots.sort()
    return [(r, curve.evaluate([r])[0]) for r in roots]


def intersect(curve: BSplineCurve, other: BSplineCurve | Plane, tolerance: float = 1e-9) -> list:
    """Intersections with another curve (``[(s, t, point), ...]``) or a :class:`Plane`
    (``[(u, point), ...]``)."""
    if isinstance(other, Plane):
        return intersect_plane(curve, other)
    return intersect_curves(curve, other, tolerance)
