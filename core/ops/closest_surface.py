"""The global closest point of a surface, every Bézier patch at once (The NURBS Book section 6.1's
point inversion, eqs. 6.6-6.7, made global by branch and bound).

A surface's Bézier patches (:func:`.subdivision.surface_pieces`) and what the search needs of them
that does not depend on the point (corner boxes, Bernstein samples; the Bernstein coefficients of
the gradient's and the Hessian's parts, :mod:`.patch_bernstein`, per patch when first kept) are
prepared once per surface object (surfaces are immutable) and searched together, each numpy pass
handling all patches:

1. the best Bernstein sample of every patch is the first candidate (so the answer is never worse
   than any sample), polished by projected Newton inside its patch;
2. a patch whose corner box is further away than the best distance cannot hold a nearer point and
   is dropped (:func:`.subdivision.box_distance`);
3. *gradient signs*: ``g_u = S_u . (S - q)`` is, times ``w^3``, the tensor Bernstein polynomial
   ``(A_u w - A w_u) . (A - w q)`` (A the homogeneous point, w the weight). When all its
   coefficients are positive the distance grows with u across the whole closed patch, so the
   patch's nearest point lies on its ``u = u0`` side and the patch is dropped. Likewise for
   negative coefficients (side ``u1``) and for v. A side on a *crease line* (a domain edge, a
   closed direction's seam, a joint whose knot has multiplicity >= the degree: where the surface
   may not be C1) is searched as a curve first (:mod:`.closest_curve`, global), and there a sign
   within rounding of zero suffices (a collapsed side, a sphere's pole, has a zero gradient). The
   global minimiser is either at a zero of a continuous gradient (no test passes on a patch
   holding it) or on a crease line (found by that line's search), so no drop loses it;
4. a non-rational patch whose Hessian entries' Bernstein coefficients certify it positive definite
   (:func:`_convex`), or a rational one whose gradient map is certified strictly monotone
   (:func:`_monotone`), holds one KKT point, its minimum: projected Newton finds it and the patch
   is done; the others are quartered (de Casteljau, A1.5, the gradient's and Hessian's
   coefficients with them) and searched again.
"""
from __future__ import annotations

from collections import OrderedDict
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.surface import BSplineSurface

from .closest_curve import _bernstein, search_curve
from .patch_bernstein import derivative_nets, gradient_bound, gradient_parts, halve, hessian_parts, partials
from .subdivision import box_distance, corner_boxes, surface_pieces

FloatArray = NDArray[np.float64]
EPS = float(np.finfo(float).eps)

#: quarterings at most (a patch of 2^-60 of a span is a point)
DEPTH = 60
#: patches kept at most: past it (a point equidistant from a whole region, where no bound
#: prunes) the search stops after Newton's iteration has run from the patches nearest by bound
MAX_PIECES = 4096
#: Newton's iteration runs from this many of the patches nearest by their bound, every few rounds
NEWTON_STARTS = 4
NEWTON_EVERY = 4
#: a patch is dropped when it cannot be nearer than the best distance by this share of it
RELATIVE = 1e-13
#: surfaces whose prepared patches are kept (the last ones searched), and the most bytes they
#: may hold together (a 100 x 100 bicubic's patches, samples and coefficients are ~75 MB; the
#: last one searched is kept whatever its size)
CACHED = 16
CACHE_BYTES = 128 * 2 ** 20


class _Patches(NamedTuple):
    """A stack of K patches: homogeneous points (K, p+1, q+1, 4), parameter boxes (K, 4) as
    ``(u0, u1, v0, v1)``, corner boxes, and the gradient parts: ``g_u = gu[..., 3] - gu[..., :3] . q``
    (tensor Bernstein coefficients, likewise ``g_v``) and, for a non-rational surface, the
    Hessian's entries in the same form (:func:`hessian_parts`; (K, 1, 1, 4) zeros otherwise)."""
    h: FloatArray
    box: FloatArray
    origin: FloatArray
    frame: FloatArray
    extent: FloatArray
    gu: FloatArray
    gv: FloatArray
    h00: FloatArray
    h01: FloatArray
    h11: FloatArray

    def take(self, mask: NDArray[np.bool_] | NDArray[np.intp]) -> _Patches:
        return _Patches(*(field[mask] for field in self))


class _Prepared(NamedTuple):
    top: _Patches
    samples: FloatArray          # (K, n, n, 3) Cartesian samples of every top patch
    grid: FloatArray             # (n,) the samples' local parameters
    scale: float                 # the largest control-point coordinate
    gscale: tuple[FloatArray, FloatArray]   # abs-sum bounds of gu, gv: (4,) each, for rounding
    creases: tuple[FloatArray, FloatArray]  # u and v values of the lines searched as curves
    patches: FloatArray                     # (Su, Sv, p+1, q+1, 4), for those lines
    breaks: tuple[FloatArray, FloatArray]   # the (Su, 2) and (Sv, 2) intervals
    lines: dict[tuple[int, float], BSplineCurve]   # the lines' curves, made when first needed
    rational: bool
    ready: NDArray[np.bool_]                # top patches whose gradient / Hessian parts are made


_cache: OrderedDict[int, tuple[BSplineSurface, _Prepared]] = OrderedDict()


def _convex(level: _Patches, q: FloatArray, tol: float) -> NDArray[np.bool_]:
    """Patches on which ``|S - q|^2 / 2`` is certainly strictly convex: with ``min h00 > 0``,
    ``min h11 > 0`` and ``min h00 * min h11 > max |h01|^2`` over the Hessian entries' Bernstein
    coefficients (the convex hull property), each with ``tol`` of rounding, the Hessian is
    positive definite across the patch, so the patch holds one minimum, which projected Newton
    (kept in the patch) finds."""
    h00, h01, h11 = (e[..., 3] - e[..., :3] @ q for e in (level.h00, level.h01, level.h11))
    lo00, lo11 = h00.min(axis=(1, 2)), h11.min(axis=(1, 2))
    hi01 = np.abs(h01).max(axis=(1, 2)) + tol
    return (lo00 > tol) & (lo11 > tol) & ((lo00 - tol) * (lo11 - tol) > hi01 * hi01)


def _monotone(gu: FloatArray, gv: FloatArray, tol_u: float, tol_v: float) -> NDArray[np.bool_]:
    """Patches on which the map ``G = (g_u, g_v)`` (the gradient of the squared distance times
    ``w^3 / 2``, Bernstein coefficients (K, m, n) each, in the patch's own parameters) is strictly
    monotone: its Jacobian's symmetric part is positive definite across the patch (diagonal
    coefficients' minima positive, their product above the off-diagonal's bound squared, each
    with its rounding). Then the box-constrained minimum has one KKT point (two would give
    ``(G(x) - G(y)) . (x - y) <= 0``), which is the patch's minimum and what projected Newton
    converges to (Gale and Nikaido's univalence, for rational patches too)."""
    mu, nu = gu.shape[1] - 1, gu.shape[2] - 1
    mv, nv = gv.shape[1] - 1, gv.shape[2] - 1
    if min(mu, nu, mv, nv) < 1:
        return np.zeros(gu.shape[0], dtype=bool)
    a = mu * np.diff(gu, axis=1).min(axis=(1, 2)) - 2 * mu * tol_u
    d = nv * np.diff(gv, axis=2).min(axis=(1, 2)) - 2 * nv * tol_v
    b = (nu * (np.abs(np.diff(gu, axis=2)).max(axis=(1, 2)) + 2 * tol_u)
         + mv * (np.abs(np.diff(gv, axis=1)).max(axis=(1, 2)) + 2 * tol_v)) / 2
    return (a > 0) & (d > 0) & (a * d > b * b)


def _make(h: FloatArray, box: FloatArray, gu: FloatArray, gv: FloatArray,
          hessian: tuple[FloatArray, FloatArray, FloatArray]) -> _Patches:
    origin, frame, extent = corner_boxes(h[..., :3] / h[..., 3:])
    return _Patches(h, box, origin, frame, extent, gu, gv, *hessian)


def _edge_curve(pieces: FloatArray, breaks: FloatArray, degree: int, rational: bool) -> BSplineCurve:
    """The clamped B-spline of a chain of homogeneous Bézier pieces (S, degree+1, 4)."""
    points = np.concatenate([pieces[0], *(piece[1:] for piece in pieces[1:])])
    knots = np.concatenate([[breaks[0, 0]], np.repeat(np.append(breaks[:, 0], breaks[-1, 1]), degree),
                            [breaks[-1, 1]]])
    w = points[:, 3]
    return BSplineCurve(points[:, :3] / w[:, None], degree, knots=knots, weights=w if rational else None)


def _creases(direction: Direction, breaks: FloatArray) -> FloatArray:
    """The parameters of a direction where the surface may not be C1 across: the domain's ends
    (a closed direction's seam too, whatever its continuity) and every joint whose knot has
    multiplicity of at least the degree. A nearest point on such a line need not zero the
    gradient, so the line is searched as a curve."""
    ends = np.append(breaks[:, 0], breaks[-1, 1])
    knots, p = direction.knots, direction.degree
    width = float(ends[-1] - ends[0])
    inner = ends[1:-1]
    multiplicity = np.count_nonzero(np.abs(knots[None, :] - inner[:, None]) <= 1e-12 * width, axis=1)
    return np.concatenate([ends[:1], inner[multiplicity >= p], ends[-1:]])


def _line(prep: _Prepared, axis: int, value: float) -> BSplineCurve:
    """The isoparametric curve ``u = value`` (axis 0) or ``v = value`` (axis 1), from the patches."""
    key = (axis, value)
    if key not in prep.lines:
        breaks = prep.breaks[axis]
        ends = np.append(breaks[:, 0], breaks[-1, 1])
        i = int(np.argmin(np.abs(ends - value)))
        patches = prep.patches if axis == 0 else prep.patches.transpose(1, 0, 3, 2, 4)
        rows = patches[i, :, 0] if i < breaks.shape[0] else patches[-1, :, -1]
        other = prep.breaks[1 - axis]
        prep.lines[key] = _edge_curve(rows, other, rows.shape[1] - 1, prep.rational)
    return prep.lines[key]


def _prepare(surface: BSplineSurface) -> _Prepared:
    patches, iu, iv = surface_pieces(surface)
    rational = surface.is_rational
    if not rational:
        patches = patches.copy()
        patches[..., 3] = 1.0
    su, sv, p1, q1 = patches.shape[:4]
    h = patches.reshape((su * sv,) + patches.shape[2:])
    box = np.column_stack([np.repeat(iu, sv, axis=0), np.tile(iv, (su, 1))])
    # the gradient's and Hessian's coefficients are made per patch when a search first keeps it
    # (:func:`_fill`); their rounding bounds, for the whole surface, now
    first = [gradient_parts(h[:1], axis, rational) for axis in (1, 2)]
    gu, gv = (np.zeros((h.shape[0],) + part.shape[1:]) for part in first)
    gu_abs, gv_abs = (gradient_bound(h, axis, rational) for axis in (1, 2))
    if rational:
        empty = np.zeros((h.shape[0], 1, 1, 4))
        hessian: tuple[FloatArray, FloatArray, FloatArray] = (empty, empty, empty)
    else:
        h00, h01, h11 = (np.zeros((h.shape[0],) + e.shape[1:]) for e in hessian_parts(h[:1]))
        hessian = (h00, h01, h11)
    top = _make(h, box, gu, gv, hessian)
    n = max(p1, q1) + 2
    grid = np.linspace(0.0, 1.0, n)
    bu, bv = _bernstein(grid, p1 - 1), _bernstein(grid, q1 - 1)
    k = h.shape[0]
    values = np.matmul(bu, h.reshape(k, p1, q1 * 4)).reshape(k, n, q1, 4)
    values = np.matmul(values.transpose(0, 1, 3, 2), bv.T).transpose(0, 1, 3, 2)
    samples = values[..., :3] / values[..., 3:]
    creases = (_creases(surface.directions[0], iu), _creases(surface.directions[1], iv))
    gscale = (gu_abs, gv_abs)
    for field in (top.h, top.box, top.origin, top.frame, top.extent, samples):
        field.setflags(write=False)
    return _Prepared(top, samples, grid, float(np.abs(surface.control_net).max()), gscale, creases, patches,
                     (iu, iv), {}, rational, np.zeros(h.shape[0], dtype=bool))


def _fill(prep: _Prepared, rows: NDArray[np.intp]) -> None:
    """The gradient's and Hessian's coefficients of the top patches ``rows`` not made yet."""
    rows = rows[~prep.ready[rows]]
    if rows.size == 0:
        return
    top, h = prep.top, prep.top.h[rows]
    top.gu[rows] = gradient_parts(h, 1, prep.rational)
    top.gv[rows] = gradient_parts(h, 2, prep.rational)
    if not prep.rational:
        for field, value in zip((top.h00, top.h01, top.h11), hessian_parts(h)):
            field[rows] = value
    prep.ready[rows] = True


def _prepared(surface: BSplineSurface) -> _Prepared:
    """Cached by identity (the entry holds the surface, so its id is not reused while cached)."""
    key = id(surface)
    hit = _cache.get(key)
    if hit is not None and hit[0] is surface:
        _cache.move_to_end(key)
        return hit[1]
    prepared = _prepare(surface)
    _cache[key] = (surface, prepared)
    while len(_cache) > CACHED or (len(_cache) > 1 and sum(map(_bytes, _cache.values())) > CACHE_BYTES):
        _cache.popitem(last=False)
    return prepared


def _bytes(entry: tuple[BSplineSurface, _Prepared]) -> int:
    prep = entry[1]
    return sum(a.nbytes for a in (*prep.top, prep.samples, prep.patches))


def _newton(h: FloatArray, q: FloatArray, s: FloatArray, t: FloatArray, rational: bool,
            steps: int = 30) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Projected Newton on ``|S - q|^2 / 2`` (eqs. 6.6-6.7) in each patch's [0, 1]^2 at once: a
    coordinate on its bound with the gradient pointing out is held and the other minimised along
    that edge; a non-convex step is a scaled gradient step; a step that makes the distance grow
    is halved (a line search). A start is done when its step is below 4 ulps or no halving helps.
    Returns s, t and the distances."""
    def dot(a: FloatArray, b: FloatArray) -> FloatArray:
        return np.einsum("md,md->m", a, b)

    s, t = s.copy(), t.copy()
    nets = derivative_nets(h)
    d = partials(nets, s, t, rational)
    value = np.einsum("md,md->m", d[0, 0] - q, d[0, 0] - q)
    active = np.arange(s.size)
    for _ in range(steps):
        sub = nets[active]
        da = d[:, :, active]
        sa, ta = s[active], t[active]
        r = da[0, 0] - q
        su, sv, suu, suv, svv = da[1, 0], da[0, 1], da[2, 0], da[1, 1], da[0, 2]
        gu, gv = dot(r, su), dot(r, sv)
        h00, h01, h11 = dot(su, su) + dot(r, suu), dot(su, sv) + dot(r, suv), dot(sv, sv) + dot(r, svv)
        held_u = ((sa <= 0) & (gu > 0)) | ((sa >= 1) & (gu < 0))
        held_v = ((ta <= 0) & (gv > 0)) | ((ta >= 1) & (gv < 0))
        det = h00 * h11 - h01 * h01
        convex = (det > 0) & (h00 > 0)
        safe = np.where(convex, det, 1.0)
        one_u = np.where(h00 > 0, -gu / np.where(h00 > 0, h00, 1.0), -gu / np.maximum(dot(su, su), 1e-300))
        one_v = np.where(h11 > 0, -gv / np.where(h11 > 0, h11, 1.0), -gv / np.maximum(dot(sv, sv), 1e-300))
        ds = np.where(convex, -(h11 * gu - h01 * gv) / safe, one_u)
        dt = np.where(convex, -(h00 * gv - h01 * gu) / safe, one_v)
        ds = np.where(held_u, 0.0, np.where(held_v, one_u, ds))
        dt = np.where(held_v, 0.0, np.where(held_u, one_v, dt))
        now = value[active]
        # a full Newton step (not halved) is converging quadratically: below 1e-9 it is the last
        quadratic = convex | (held_v & (h00 > 0)) | (held_u & (h11 > 0))
        for trial in range(6):                                  # the line search
            ns, nt = np.clip(sa + ds, 0.0, 1.0), np.clip(ta + dt, 0.0, 1.0)
            nd = partials(sub, ns, nt, rational)
            nr = nd[0, 0] - q
            new = dot(nr, nr)
            worse = new > now
            if trial == 0:
                quadratic &= ~worse
            if not np.any(worse):
                break
            ds, dt = np.where(worse, ds / 2, ds), np.where(worse, dt / 2, dt)
        better = new <= now
        moved = active[better]
        s[moved], t[moved], value[moved] = ns[better], nt[better], new[better]
        d[:, :, moved] = nd[:, :, better]
        step = np.maximum(np.abs(ns - sa), np.abs(nt - ta))
        tiny = (step <= 4 * EPS) | (quadratic & (step <= 1e-9))
        active = active[better & ~tiny & (new < now * (1 - 4 * EPS))]
        if active.size == 0:
            break
    return s, t, np.sqrt(value)


def search_surface(surface: BSplineSurface, q: FloatArray) -> tuple[tuple[float, float], FloatArray, float]:
    """Parameters, point and distance of the point of ``surface`` nearest the checked point ``q``."""
    prep = _prepared(surface)
    top, rational = prep.top, prep.rational
    scale = max(prep.scale, float(np.abs(q).max()), 1e-300)
    slack = 1e-15 * scale
    dist = np.linalg.norm(prep.samples - q, axis=3).reshape(top.h.shape[0], -1)
    at = np.argmin(dist, axis=1)
    near = dist[np.arange(at.size), at]
    k0 = int(np.argmin(near))
    n = prep.grid.size
    best = float(near[k0])
    box0 = top.box[k0]
    s0, t0 = prep.grid[at // n], prep.grid[at % n]
    best_uv = (float(box0[0] + s0[k0] * (box0[1] - box0[0])), float(box0[2] + t0[k0] * (box0[3] - box0[2])))

    def polish(level: _Patches, s: FloatArray, t: FloatArray) -> None:
        nonlocal best, best_uv
        if s.size == 0:
            return
        s, t, found = _newton(level.h, q, s, t, rational)
        k = int(np.argmin(found))
        if found[k] < best:
            b = level.box[k]
            best = float(found[k])
            best_uv = (float(np.clip(b[0] + s[k] * (b[1] - b[0]), b[0], b[1])),
                       float(np.clip(b[2] + t[k] * (b[3] - b[2]), b[2], b[3])))

    def centres(count: int) -> FloatArray:
        return np.full(count, 0.5)

    starts = np.argsort(near)[:NEWTON_STARTS]
    polish(top.take(starts), s0[starts], t0[starts])
    solved: set[tuple[int, float]] = set()
    tol_u = 64 * (3 * sum(surface.degree) + DEPTH) * EPS * float(prep.gscale[0][3] + prep.gscale[0][:3] @ np.abs(q))
    tol_v = 64 * (3 * sum(surface.degree) + DEPTH) * EPS * float(prep.gscale[1][3] + prep.gscale[1][:3] @ np.abs(q))
    p, q_ = surface.degree
    tol_h = 64 * (2 * (p + q_) + DEPTH) * EPS * 4 * scale * scale * (p + q_) ** 2
    level = top
    for depth in range(DEPTH):
        lower = box_distance(level.origin, level.frame, level.extent, q)
        keep = lower < best * (1 - RELATIVE) - slack
        if depth == 0:
            _fill(prep, np.flatnonzero(keep))
        gu = level.gu[..., 3] - level.gu[..., :3] @ q
        gv = level.gv[..., 3] - level.gv[..., :3] @ q
        strict = [np.all(gu > tol_u, axis=(1, 2)), np.all(gu < -tol_u, axis=(1, 2)),
                  np.all(gv > tol_v, axis=(1, 2)), np.all(gv < -tol_v, axis=(1, 2))]
        loose = [np.all(gu > -tol_u, axis=(1, 2)), np.all(gu < tol_u, axis=(1, 2)),
                 np.all(gv > -tol_v, axis=(1, 2)), np.all(gv < tol_v, axis=(1, 2))]
        for side in range(4):
            # the patch's nearest point lies on its side ``side`` (u0, u1, v0, v1): for certain
            # when the gradient's sign is strict; where the side is a crease line, which is
            # searched as a curve, a sign within rounding of zero is enough (a collapsed side,
            # a sphere's pole, has a zero gradient along it)
            axis = side // 2
            crease = np.isin(level.box[:, side], prep.creases[axis])
            sign = strict[side] | (loose[side] & crease)
            if not np.any(sign):
                continue
            for value in np.unique(level.box[keep & sign & crease, side]):
                if (axis, float(value)) in solved:
                    continue
                solved.add((axis, float(value)))
                c, _, dc = search_curve(_line(prep, axis, float(value)), q)
                if dc < best:
                    best = dc
                    best_uv = (float(value), c) if axis == 0 else (c, float(value))
            keep &= ~sign
        if not np.all(keep):
            level, lower = level.take(keep), lower[keep]
            if lower.size == 0:
                break
        if rational:
            convex = _monotone(level.gu[..., 3] - level.gu[..., :3] @ q,
                               level.gv[..., 3] - level.gv[..., :3] @ q, tol_u, tol_v)
        else:
            convex = _convex(level, q, tol_h)
        if np.any(convex):
            polish(level.take(convex), centres(int(convex.sum())), centres(int(convex.sum())))
            level, lower = level.take(~convex), lower[~convex]
            if lower.size == 0:
                break
        if depth % NEWTON_EVERY == NEWTON_EVERY - 1:
            near = np.zeros(lower.size, dtype=bool)
            near[np.argsort(lower)[:NEWTON_STARTS]] = True
            polish(level.take(near), centres(int(near.sum())), centres(int(near.sum())))
        if lower.size > MAX_PIECES:
            near = np.zeros(lower.size, dtype=bool)
            near[np.argsort(lower)[:MAX_PIECES // 16]] = True
            polish(level.take(near), centres(int(near.sum())), centres(int(near.sum())))
            break
        level = _quarters(level)
    return best_uv, surface.evaluate([best_uv[0]], [best_uv[1]])[0, 0], best


def _quarters(level: _Patches) -> _Patches:
    """Every patch split in four (de Casteljau at the middle of u, then of v), the gradient's
    coefficients with it."""
    b = level.box
    mu, mv = (b[:, 0] + b[:, 1]) / 2, (b[:, 2] + b[:, 3]) / 2
    first, second = b.copy(), b.copy()
    first[:, 1], second[:, 0] = mu, mu
    box = np.concatenate([first, second])
    mv = np.concatenate([mv, mv])
    first, second = box.copy(), box.copy()
    first[:, 3], second[:, 2] = mv, mv
    h, gu, gv, h00, h01, h11 = (halve(halve(a, 1), 2) for a in
                                (level.h, level.gu, level.gv, level.h00, level.h01, level.h11))
    return _make(h, np.concatenate([first, second]), gu, gv, (h00, h01, h11))
