"""A 3-D curve carried into a surface's (u, v) domain: the pcurve of its projection, along the
surface's normal (each point to its closest point on the surface: Newton on the two equations
of The NURBS Book, section 6.1, eq. 6.6) or along a direction (the view: Newton on
``S(u, v) - t d = q`` for (u, v, t)). Points are taken at even parameters of the curve, more
until the pcurve's image is within the tolerance of the projected points between them; the
pcurve is the cubic through them (A9.1, closed for a closed curve).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .pointwise import point_derivatives

FloatArray = NDArray[np.float64]
NEWTON_STEPS = 30
GRID = 41
MAX_DOUBLINGS = 8


class ProjectionError(SplineError):
    """A curve that does not project onto the surface (it misses it, or leaves its domain)."""


def seam_periods(surface: BSplineSurface) -> list[float | None]:
    """The period of each direction whose two ends are one seam (closed mode, or a clamped net
    that meets itself, as a cylinder from Rhino does), else None."""
    out: list[float | None] = []
    size = max(float(np.max(np.ptp(surface.control_net.reshape(-1, 3), axis=0))), 1e-300)
    (u0, u1), (v0, v1) = surface.domain
    for axis, ((lo, hi), mode) in enumerate(zip(surface.domain, surface.mode)):
        if mode == "closed":
            out.append(hi - lo)
            continue
        across = np.linspace(*(surface.domain[1 - axis]), 7)
        if axis == 0:
            a, b = surface.evaluate([u0], across)[0], surface.evaluate([u1], across)[0]
        else:
            a, b = surface.evaluate(across, [v0])[:, 0], surface.evaluate(across, [v1])[:, 0]
        out.append(hi - lo if float(np.max(np.linalg.norm(a - b, axis=1))) <= 1e-12 * size else None)
    return out


def _start(surface: BSplineSurface, points: FloatArray, direction: FloatArray | None) -> FloatArray:
    """Starting (u, v) for each point: the nearest grid sample (across the view: nearest to the ray)."""
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, GRID), np.linspace(v0, v1, GRID)
    grid = surface.evaluate(u, v).reshape(-1, 3)
    diff = grid[None, :, :] - points[:, None, :]
    if direction is not None:
        diff = diff - (diff @ direction)[..., None] * direction
    best = np.argmin(np.einsum("kmd,kmd->km", diff, diff), axis=1)
    return np.column_stack([u[best // GRID], v[best % GRID]])


def project_points(surface: BSplineSurface, points: ArrayLike, direction: ArrayLike | None = None) -> FloatArray:
    """The (u, v) of each point's projection (K, 2); raises ProjectionError where one misses."""
    q = np.asarray(points, float).reshape(-1, 3)
    d = None if direction is None else np.asarray(direction, float) / np.linalg.norm(direction)
    (u0, u1), (v0, v1) = surface.domain
    uv = _start(surface, q, d)
    periods = seam_periods(surface)
    size = float(np.max(np.ptp(surface.control_net.reshape(-1, 3), axis=0)))
    for _ in range(NEWTON_STEPS):
        s, su, sv = point_derivatives(surface, uv[:, 0], uv[:, 1])
        r = s - q
        if d is None:                 # closest point: grad of |r|^2 / 2 = (r.Su, r.Sv) = 0 (Gauss-Newton)
            jac = np.stack([np.stack([np.einsum("kd,kd->k", su, su), np.einsum("kd,kd->k", su, sv)], -1),
                            np.stack([np.einsum("kd,kd->k", su, sv), np.einsum("kd,kd->k", sv, sv)], -1)], -2)
            rhs = -np.stack([np.einsum("kd,kd->k", r, su), np.einsum("kd,kd->k", r, sv)], -1)
        else:                         # r minus its part along d must vanish: two equations across the view
            pu, pv = su - (su @ d)[:, None] * d, sv - (sv @ d)[:, None] * d
            pr = r - (r @ d)[:, None] * d
            jac = np.stack([np.stack([np.einsum("kd,kd->k", pu, pu), np.einsum("kd,kd->k", pu, pv)], -1),
                            np.stack([np.einsum("kd,kd->k", pu, pv), np.einsum("kd,kd->k", pv, pv)], -1)], -2)
            rhs = -np.stack([np.einsum("kd,kd->k", pr, pu), np.einsum("kd,kd->k", pr, pv)], -1)
        det = jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] ** 2
        ok = np.abs(det) > 1e-300
        step = np.zeros_like(uv)
        step[ok] = np.linalg.solve(jac[ok], rhs[ok][..., None])[..., 0]
        uv = uv + step
        for axis, ((lo, hi), period) in enumerate(zip(surface.domain, periods)):
            # across a seam the parameter wraps (clipping would hold a point on the wrong side)
            uv[:, axis] = lo + np.mod(uv[:, axis] - lo, period) if period else np.clip(uv[:, axis], lo, hi)
        if np.all(np.abs(step) <= 1e-14 * max(u1 - u0, v1 - v0)):
            break
    if d is not None:
        s = point_derivatives(surface, uv[:, 0], uv[:, 1])[0]
        r = s - q
        miss = np.linalg.norm(r - (r @ d)[:, None] * d, axis=1)
        if np.any(miss > 1e-6 * max(size, 1e-300)):
            k = int(np.argmax(miss))
            raise ProjectionError(f"curve: point {k} does not project onto the surface along the view "
                                  f"(it misses it by {miss[k]:.3g})")
    return uv


def _distance_to_image(surface: BSplineSurface, pcurve: BSplineCurve, targets: FloatArray, samples: int) -> float:
    """The largest distance from the targets to the pcurve's image, as a polyline of dense
    samples (the distance to its segments errs by their sagitta, not their length)."""
    from scipy.spatial import cKDTree

    image = point_derivatives(surface, *pcurve.evaluate(np.linspace(*pcurve.domain, samples)).T)[0]
    nearest = np.asarray(cKDTree(image).query(targets)[1])
    best = np.full(targets.shape[0], np.inf)
    for a, b in ((nearest - 1, nearest), (nearest, nearest + 1)):
        ok = (a >= 0) & (b < image.shape[0])
        pa, pb = image[np.clip(a, 0, image.shape[0] - 1)], image[np.clip(b, 0, image.shape[0] - 1)]
        d = pb - pa
        t = np.clip(np.einsum("kd,kd->k", targets - pa, d) / np.maximum(np.einsum("kd,kd->k", d, d), 1e-300), 0, 1)
        dist = np.linalg.norm(pa + t[:, None] * d - targets, axis=1)
        best = np.where(ok, np.minimum(best, dist), best)
    return float(np.max(best))


def _domain_size(surface: BSplineSurface) -> float:
    (u0, u1), (v0, v1) = surface.domain
    return max(u1 - u0, v1 - v0)


def _unwrapped(surface: BSplineSurface, uv: FloatArray) -> FloatArray:
    """Samples made continuous across the seam of a closed direction (np.unwrap by its period),
    then moved by whole periods so that they lie in the domain (their middle does)."""
    out = np.array(uv)
    for axis, ((lo, _hi), period) in enumerate(zip(surface.domain, seam_periods(surface))):
        if period:
            out[:, axis] = np.unwrap(out[:, axis], period=period)
            middle = 0.5 * (out[:, axis].min() + out[:, axis].max())
            out[:, axis] -= period * np.floor((middle - lo) / period)
    return out


def project_curve(surface: BSplineSurface, curve: BSplineCurve, tolerance: float,
                  direction: ArrayLike | None = None) -> BSplineCurve:
    """The pcurve (2-D, in the surface's domain) of ``curve`` projected onto ``surface``, its
    image on the surface within ``tolerance`` of the projected curve at the samples' midpoints."""
    from core.construct.fitting import interpolate  # scipy's solvers: loaded when first used

    if not (np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be finite and > 0, got {tolerance}")
    ends = curve.evaluate(np.array(curve.domain))
    closed = curve.mode == "closed" or bool(np.allclose(ends[0], ends[1], atol=1e-12))
    lo, hi = curve.domain
    points3 = np.asarray(curve.control_points, float)
    count = max(16, 4 * curve.stored_count)
    for _ in range(MAX_DOUBLINGS):
        t = np.linspace(lo, hi, count + 1)
        samples = curve.evaluate(t)
        samples = np.column_stack([samples, np.zeros(len(samples))]) if points3.shape[1] == 2 else samples
        uv = _unwrapped(surface, project_points(surface, samples, direction))
        closed_uv = closed and bool(np.linalg.norm(uv[0] - uv[-1]) <= 1e-9 * _domain_size(surface))
        pcurve = interpolate(uv[:-1], 3, closed=True) if closed_uv else interpolate(uv, 3)
        mid = curve.evaluate(0.5 * (t[:-1] + t[1:]))
        mid = np.column_stack([mid, np.zeros(len(mid))]) if points3.shape[1] == 2 else mid
        target = point_derivatives(surface, *project_points(surface, mid, direction).T)[0]
        if _distance_to_image(surface, pcurve, target, 16 * count) <= tolerance:
            return pcurve
        count *= 2
    raise ProjectionError(f"curve: its projection could not be followed within {tolerance:g}")
