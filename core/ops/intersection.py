"""Intersections (The NURBS Book section 6.1): curve-curve intersections by Bézier subdivision
with box culling, refined by Gauss-Newton on ``A(s) - B(t) = 0`` (:func:`intersect_curves`), and
curve-plane intersections (sign changes of the signed distance, refined by Brent's method to the
last ulp). The closest point of a curve or surface to a point lives in :mod:`.closest` (re-exported).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.errors import ControlPointError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.planes import Plane
from core.geometry.sampling import span_samples

from .closest import closest_point, closest_point_curve, closest_point_surface
from .subdivision import cartesian, chord_cylinders, curve_pieces, split_halves

__all__ = ["closest_point", "closest_point_curve", "closest_point_surface", "intersect", "intersect_curves",
           "intersect_plane"]

FloatArray = NDArray[np.float64]


def _pad(points: FloatArray) -> FloatArray:
    return points if points.shape[-1] == 3 else np.concatenate([points, np.zeros(points.shape[:-1] + (1,))], -1)


#: Bézier pairs kept at most per round, beyond 4 times the pairs of whole pieces that meet (curves
#: that overlap along a stretch double their pairs at every halving); past it the pairs are all
#: refined as they are
MAX_PAIRS = 20000
#: halvings of a Bézier pair at most
DEPTH = 52


def _box_levels(lower: FloatArray, upper: FloatArray) -> list[tuple[FloatArray, FloatArray]]:
    """Bounding boxes of the pieces (S, d) and of every aligned run of 2^l of them, level by level
    up to one box; runs past the end are empty (+inf, -inf)."""
    levels = [(lower, upper)]
    while levels[-1][0].shape[0] > 1:
        lo, hi = levels[-1]
        if lo.shape[0] % 2:
            lo = np.vstack([lo, np.full((1, lo.shape[1]), np.inf)])
            hi = np.vstack([hi, np.full((1, hi.shape[1]), -np.inf)])
        levels.append((np.minimum(lo[0::2], lo[1::2]), np.maximum(hi[0::2], hi[1::2])))
    return levels


def _overlap(lo_a: FloatArray, hi_a: FloatArray, lo_b: FloatArray, hi_b: FloatArray, gap: float) -> NDArray[np.bool_]:
    return np.all((lo_a <= hi_b + gap) & (lo_b <= hi_a + gap), axis=-1)


def _piece_pairs(a_lo: FloatArray, a_hi: FloatArray, b_lo: FloatArray, b_hi: FloatArray,
                 gap: float) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """Every pair of pieces whose boxes come within ``gap``, by descending two box hierarchies
    together (output-sensitive: no all-pairs array)."""
    la, lb = _box_levels(a_lo, a_hi), _box_levels(b_lo, b_hi)
    level_a, level_b = len(la) - 1, len(lb) - 1
    ia, ib = np.zeros(1, np.intp), np.zeros(1, np.intp)
    while True:
        (alo, ahi), (blo, bhi) = la[level_a], lb[level_b]
        keep = _overlap(alo[ia], ahi[ia], blo[ib], bhi[ib], gap)
        ia, ib = ia[keep], ib[keep]
        if level_a == 0 and level_b == 0 or ia.size == 0:
            return ia, ib
        if level_a >= level_b and level_a > 0:
            ia, ib, level_a = np.concatenate([2 * ia, 2 * ia + 1]), np.concatenate([ib, ib]), level_a - 1
            valid = ia < la[level_a][0].shape[0]
        else:
            ia, ib, level_b = np.concatenate([ia, ia]), np.concatenate([2 * ib, 2 * ib + 1]), level_b - 1
            valid = ib < lb[level_b][0].shape[0]
        ia, ib = ia[valid], ib[valid]


def _refine_pairs(a: BSplineCurve, b: BSplineCurve, s: FloatArray, t: FloatArray,
                  steps: int = 40) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Gauss-Newton on ``A(s) - B(t)`` for many starts at once, kept in the domains; the gaps."""
    (al, ah), (bl, bh) = a.domain, b.domain
    for _ in range(steps):
        da, db = a.derivatives(s, 1), b.derivatives(t, 1)
        f = da[0] - db[0]
        j0, j1 = da[1], -db[1]
        m00, m01, m11 = (np.einsum("md,md->m", x, y) for x, y in ((j0, j0), (j0, j1), (j1, j1)))
        r0, r1 = -np.einsum("md,md->m", j0, f), -np.einsum("md,md->m", j1, f)
        det = m00 * m11 - m01 * m01
        regular = det > 1e-14 * np.maximum(m00 * m11, 1e-300)
        safe = np.where(regular, det, 1.0)
        ds = np.where(regular, (m11 * r0 - m01 * r1) / safe, r0 / np.maximum(m00 + m11, 1e-300))
        dt = np.where(regular, (m00 * r1 - m01 * r0) / safe, r1 / np.maximum(m00 + m11, 1e-300))
        ns, nt = np.clip(s + ds, al, ah), np.clip(t + dt, bl, bh)
        done = np.all(np.abs(ns - s) <= 2e-15 * np.maximum(1.0, np.abs(s))) and \
            np.all(np.abs(nt - t) <= 2e-15 * np.maximum(1.0, np.abs(t)))
        s, t = ns, nt
        if done:
            break
    return s, t, np.linalg.norm(a.evaluate(s) - b.evaluate(t), axis=1)


def _chord_starts(xa: FloatArray, xb: FloatArray, ia: FloatArray, ib: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Parameters of the closest points of the two chords of each pair (segment to segment),
    read linearly onto the pieces' intervals."""
    p0, d0 = xa[:, 0], xa[:, -1] - xa[:, 0]
    p1, d1 = xb[:, 0], xb[:, -1] - xb[:, 0]
    w = p0 - p1
    aa, bb, cc = (np.einsum("kd,kd->k", x, y) for x, y in ((d0, d0), (d0, d1), (d1, d1)))
    dd, ee = np.einsum("kd,kd->k", d0, w), np.einsum("kd,kd->k", d1, w)
    det = aa * cc - bb * bb
    regular = det > 1e-12 * np.maximum(aa * cc, 1e-300)
    x = np.clip(np.where(regular, (bb * ee - cc * dd) / np.where(regular, det, 1.0), 0.5), 0.0, 1.0)
    y = np.clip(np.where(cc > 0, (ee + bb * x) / np.where(cc > 0, cc, 1.0), 0.5), 0.0, 1.0)
    x = np.clip(np.where(aa > 0, (bb * y - dd) / np.where(aa > 0, aa, 1.0), 0.5), 0.0, 1.0)
    return ia[:, 0] + x * (ia[:, 1] - ia[:, 0]), ib[:, 0] + y * (ib[:, 1] - ib[:, 0])


def intersect_curves(a: BSplineCurve, b: BSplineCurve,
                     tolerance: float = 1e-9) -> list[tuple[float, float, FloatArray]]:
    """Every intersection ``(s, t, point)`` of two curves (sorted by s) where they come within
    ``tolerance`` (relative to their size) of each other: kinks, ends and tangencies included.

    Bézier pieces of the two curves whose boxes meet are found by descending two box hierarchies
    (memory linear in the pieces and the pairs that meet); each pair is halved by de Casteljau
    while both boxes still meet, until both pieces are flat (their chord cylinders thinner than
    1e-4 of their chords or than the tolerance), when Gauss-Newton from the closest points of
    the two chords finds the intersection (Sederberg's Bézier subdivision, The NURBS Book 6.1)."""
    for name, c in (("curve", a), ("other", b)):
        if not isinstance(c, BSplineCurve):
            raise SplineError(f"{name}: must be a BSplineCurve or a Plane, got {type(c).__name__}")
    if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be a finite number > 0, got {tolerance!r}")
    if a.dimension != b.dimension:
        a3, b3 = (c.with_control_points(_pad(c.control_points)) for c in (a, b))
        return intersect_curves(a3, b3, tolerance)
    scale = max(1.0, float(np.abs(a.control_points).max()), float(np.abs(b.control_points).max()))
    gap = tolerance * scale
    pa, inta = curve_pieces(a)
    pb, intb = curve_pieces(b)
    xa, xb = cartesian(pa), cartesian(pb)
    ia, ib = _piece_pairs(xa.min(axis=1), xa.max(axis=1), xb.min(axis=1), xb.max(axis=1), gap)
    pa, pb, inta, intb = pa[ia], pb[ib], inta[ia], intb[ib]
    starts_s: list[FloatArray] = []
    starts_t: list[FloatArray] = []
    most = MAX_PAIRS + 4 * pa.shape[0]
    for depth in range(DEPTH + 1):
        if pa.shape[0] == 0:
            break
        xa, xb = cartesian(pa), cartesian(pb)
        meet = _overlap(xa.min(axis=1), xa.max(axis=1), xb.min(axis=1), xb.max(axis=1), gap)
        pa, pb, inta, intb, xa, xb = pa[meet], pb[meet], inta[meet], intb[meet], xa[meet], xb[meet]
        *_, ra, la = chord_cylinders(xa)
        *_, rb, lb = chord_cylinders(xb)
        flat = ((ra <= 1e-4 * la) | (ra <= gap)) & ((rb <= 1e-4 * lb) | (rb <= gap))
        if depth == DEPTH or pa.shape[0] > most:
            flat[:] = True
        if np.any(flat):
            s0, t0 = _chord_starts(xa[flat], xb[flat], inta[flat], intb[flat])
            starts_s.append(s0)
            starts_t.append(t0)
        pa, pb, inta, intb = pa[~flat], pb[~flat], inta[~flat], intb[~flat]
        pa, pb, inta, intb = _halved_pairs(pa, pb, inta, intb)
    if not starts_s:
        return []
    s, t, gaps = _refine_pairs(a, b, np.concatenate(starts_s), np.concatenate(starts_t))
    hit = gaps <= gap
    return _distinct(a, b, s[hit], t[hit], gap)


def _halved_pairs(pa: FloatArray, pb: FloatArray, ia: FloatArray, ib: FloatArray
                  ) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Both pieces of every pair halved: four pairs each."""
    if pa.shape[0] == 0:
        return pa, pb, ia, ib
    a0, a1 = split_halves(pa)
    b0, b1 = split_halves(pb)
    ma, mb = ia.mean(axis=1), ib.mean(axis=1)
    ha = [np.column_stack([ia[:, 0], ma]), np.column_stack([ma, ia[:, 1]])]
    hb = [np.column_stack([ib[:, 0], mb]), np.column_stack([mb, ib[:, 1]])]
    pieces_a, pieces_b = (a0, a1), (b0, b1)
    return (np.concatenate([pieces_a[i] for i in (0, 0, 1, 1)]), np.concatenate([pieces_b[j] for j in (0, 1, 0, 1)]),
            np.concatenate([ha[i] for i in (0, 0, 1, 1)]), np.concatenate([hb[j] for j in (0, 1, 0, 1)]))


def _distinct(a: BSplineCurve, b: BSplineCurve, s: FloatArray, t: FloatArray,
              gap: float) -> list[tuple[float, float, FloatArray]]:
    """The refined intersections without repeats: several pairs converge on one crossing, and a
    tangency is a short stretch within the tolerance. Neighbours (by s) are one intersection
    when they are the same parameters, or when the curves stay within ``gap`` halfway between."""
    if s.size == 0:
        return []
    order = np.lexsort((t, s))
    s, t = s[order], t[order]
    width_a, width_b = a.domain[1] - a.domain[0], b.domain[1] - b.domain[0]
    same = (np.abs(np.diff(s)) <= 1e-9 * width_a) & (np.abs(np.diff(t)) <= 1e-9 * width_b)
    near = (np.abs(np.diff(s)) <= 1e-3 * width_a) & (np.abs(np.diff(t)) <= 1e-3 * width_b) & ~same
    if np.any(near):
        k = np.flatnonzero(near)
        halfway = np.linalg.norm(a.evaluate(0.5 * (s[k] + s[k + 1])) - b.evaluate(0.5 * (t[k] + t[k + 1])), axis=1)
        same[k] = halfway <= gap
    gaps = np.linalg.norm(a.evaluate(s) - b.evaluate(t), axis=1)
    starts = np.flatnonzero(np.concatenate([[True], ~same]))
    ends = np.append(starts[1:], s.size)
    best = np.array([i + int(np.argmin(gaps[i:j])) for i, j in zip(starts, ends)])
    points = 0.5 * (a.evaluate(s[best]) + b.evaluate(t[best]))
    return [(float(s[k]), float(t[k]), point) for k, point in zip(best, points)]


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
    if not isinstance(curve, BSplineCurve):
        raise SplineError(f"curve: must be a BSplineCurve, got {type(curve).__name__}")
    if isinstance(other, Plane):
        return intersect_plane(curve, other)
    return intersect_curves(curve, other, tolerance)
