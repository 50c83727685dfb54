"""Isoparametric lines of a trimmed surface, cut at its trim loops: only the parts whose (u, v)
lie in the trimmed region, their ends on the loops' exact pcurves.

A line ``u = c`` (or ``v = c``) is cut where a pcurve crosses it. The loops are sampled to a
chordal tolerance (:mod:`.sampling`); each polygon segment whose ends lie on either side of
the line (the half-open rule of point-in-polygon crossing counts, so a vertex on the line is
counted once) brackets a root of ``c_u(t) - c`` on its pcurve, since the samples are points of
the pcurve. That root is found by regula falsi with the Illinois modification (Dowell &
Jarratt 1971), all crossings of all lines at once, to a few ulps of the parameters. The pieces
between consecutive crossings (and the line's two ends) are then kept or dropped by the class
of their midpoint (by the loops' polygon, and near it by :func:`core.trim.classify.classify`; a
point on the boundary is kept, so an isoline along the outer loop, such as the domain's own
edge, is drawn whole).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import AxisError, ParameterError
from core.geometry.curve import BSplineCurve

from .classify import ON, classify
from .model import TrimmedSurface
from .sampling import loop_samples, segment_ends

FloatArray = NDArray[np.float64]
MAX_ITERATIONS = 60


def trimmed_isolines(trimmed: TrimmedSurface, constants: ArrayLike, params: ArrayLike, axis: int,
                     tolerance: float, span: tuple[float, float] | None = None) -> list[FloatArray]:
    """The (u, v) polylines (k, 2) of the isolines at ``constants``: ``u = c`` running along
    ``v`` through ``params`` for ``axis`` 0, ``v = c`` running along ``u`` for ``axis`` 1, each
    cut to the trimmed region. A kept piece runs from its exact end on a loop (or the domain's
    edge) through the ``params`` strictly inside it to its other end. ``tolerance`` is the loops'
    chordal tolerance in (u, v) and the classification's. ``span`` limits the lines to a part of
    the running parameter's domain (a rectangle's side, say)."""
    if axis not in (0, 1):
        raise AxisError(f"axis: 0 (lines u = c) or 1 (lines v = c), got {axis!r}")
    constants = np.asarray(constants, float).ravel()
    params = np.asarray(params, float).ravel()
    if not (np.all(np.isfinite(constants)) and np.all(np.isfinite(params)) and np.isfinite(tolerance)
            and tolerance > 0):
        raise ParameterError(f"constants, params and tolerance: must be finite (tolerance > 0), got "
                             f"tolerance {tolerance!r}")
    lo, hi = trimmed.surface.domain[1 - axis] if span is None else (float(span[0]), float(span[1]))
    crossing_line, crossing_at = _crossings(trimmed, constants, axis, tolerance)
    lines: list[FloatArray] = []
    breaks_of = [np.unique(np.clip(np.concatenate([[lo, hi], crossing_at[crossing_line == k]]), lo, hi))
                 for k in range(constants.size)]
    mids = [0.5 * (b[:-1] + b[1:]) for b in breaks_of]
    which = np.concatenate([np.full(m.size, k) for k, m in enumerate(mids)]) if mids else np.zeros(0, int)
    at = np.concatenate(mids) if mids else np.zeros(0)
    if at.size == 0:
        return lines
    fixed = constants[which]
    uu, vv = (fixed, at) if axis == 0 else (at, fixed)
    kept = _kept(trimmed, uu, vv, tolerance)
    start = 0
    for k, breaks in enumerate(breaks_of):
        keep = kept[start:start + breaks.size - 1]
        start += breaks.size - 1
        for a, b in _runs(breaks, keep):
            inner = params[(params > a) & (params < b)]
            running = np.concatenate([[a], inner, [b]])
            piece = np.empty((running.size, 2))
            piece[:, axis], piece[:, 1 - axis] = constants[k], running
            lines.append(piece)
    return lines


def _kept(trimmed: TrimmedSurface, u: FloatArray, v: FloatArray, tolerance: float) -> NDArray[np.bool_]:
    """Inside or on the trimmed region: by the loops' polygon (within ``tolerance`` of the exact
    loops, so right for points farther than that from it), and by :func:`classify` against the
    exact pcurves for the points nearer than twice that."""
    import shapely

    rings = trimmed.rings(tolerance)
    region = shapely.Polygon(rings[0], holes=list(rings[1:]))
    shapely.prepare(region)
    kept = np.asarray(shapely.intersects_xy(region, u, v), bool)
    near = np.flatnonzero(np.asarray(shapely.distance(region.boundary, shapely.points(u, v))) <= 2 * tolerance)
    if near.size:
        kept[near] = classify(trimmed, u[near], v[near], tolerance=tolerance) >= ON
    return kept


def _runs(breaks: FloatArray, keep: NDArray[np.bool_]) -> list[tuple[float, float]]:
    """The maximal runs of kept intervals ``[breaks[i], breaks[i + 1]]`` as (start, end)."""
    out: list[tuple[float, float]] = []
    for i in np.flatnonzero(keep).tolist():
        a, b = float(breaks[i]), float(breaks[i + 1])
        if out and out[-1][1] == a:
            out[-1] = (out[-1][0], b)
        else:
            out.append((a, b))
    return out


def _crossings(trimmed: TrimmedSurface, constants: FloatArray, axis: int,
               tolerance: float) -> tuple[NDArray[np.intp], FloatArray]:
    """Where the pcurves cross each line: the line's index and the running parameter there."""
    curves: list[BSplineCurve] = []
    lines, owners, starts, ends, chords = [], [], [], [], []
    for loop in trimmed.loops:
        ring, which, params = loop_samples(loop.curves, tolerance)
        a, b = ring, np.roll(ring, -1, axis=0)
        t_end = segment_ends(loop.curves, which, params)
        k, s = np.nonzero((a[:, axis][None, :] > constants[:, None]) != (b[:, axis][None, :] > constants[:, None]))
        fa, fb = a[s, axis] - constants[k], b[s, axis] - constants[k]
        chords.append(a[s, 1 - axis] + fa / (fa - fb) * (b[s, 1 - axis] - a[s, 1 - axis]))
        lines.append(k)
        owners.append(which[s] + len(curves))
        starts.append(params[s])
        ends.append(t_end[s])
        curves.extend(loop.curves)
    line = np.concatenate(lines)
    if line.size == 0:
        return np.zeros(0, np.intp), np.zeros(0)
    at = _refine(curves, np.concatenate(owners), np.concatenate(starts), np.concatenate(ends),
                 constants[line], axis)
    return line, np.where(np.isfinite(at), at, np.concatenate(chords))


def _refine(curves: list[BSplineCurve], owner: NDArray[np.intp], t0: FloatArray, t1: FloatArray, constants: FloatArray,
            axis: int) -> FloatArray:
    """The running coordinate where each pcurve ``owner`` meets its line, from the bracket
    ``[t0, t1]`` (Illinois regula falsi); NaN where the pcurve's own ends do not bracket a root
    (a loop closed only within its tolerance: the caller keeps the chord's crossing there)."""
    n = owner.size

    def values(t: FloatArray, rows: NDArray[np.intp]) -> FloatArray:
        out = np.empty((rows.size, 2))
        for g in np.unique(owner[rows]).tolist():
            sel = owner[rows] == g
            out[sel] = curves[g].evaluate(t[sel])[:, :2]
        return out

    all_rows = np.arange(n)
    fa = values(t0, all_rows)[:, axis] - constants
    fb = values(t1, all_rows)[:, axis] - constants
    ok = np.sign(fa) * np.sign(fb) <= 0
    a, b = t0.copy(), t1.copy()
    side = np.zeros(n, np.int8)
    scale = np.maximum(np.abs(constants), 1.0)
    done = ~ok | (fa == 0) | (fb == 0)
    t = np.where(fa == 0, a, b)
    for _ in range(MAX_ITERATIONS):
        rows = np.flatnonzero(~done)
        if rows.size == 0:
            break
        denom = fb[rows] - fa[rows]
        tr = np.where(denom != 0, a[rows] - fa[rows] * (b[rows] - a[rows]) / np.where(denom != 0, denom, 1),
                      0.5 * (a[rows] + b[rows]))
        tr = np.clip(tr, np.minimum(a[rows], b[rows]), np.maximum(a[rows], b[rows]))
        fr = values(tr, rows)[:, axis] - constants[rows]
        t[rows] = tr
        same_a = np.sign(fr) == np.sign(fa[rows])
        # the end on fr's side moves to tr; the other end's value halves if it stayed twice (Illinois)
        ra, rb = rows[same_a], rows[~same_a]
        a[ra], fa[ra] = tr[same_a], fr[same_a]
        fb[ra] = np.where(side[ra] == 1, 0.5 * fb[ra], fb[ra])
        side[ra] = 1
        b[rb], fb[rb] = tr[~same_a], fr[~same_a]
        fa[rb] = np.where(side[rb] == -1, 0.5 * fa[rb], fa[rb])
        side[rb] = -1
        width = np.abs(b[rows] - a[rows])
        tiny = 4 * np.spacing(np.maximum(np.abs(a[rows]), np.abs(b[rows])))
        done[rows] = (np.abs(fr) <= 4 * np.spacing(scale[rows])) | (width <= tiny)
    out = values(t, all_rows)[:, 1 - axis]
    out[~ok] = np.nan
    return out
