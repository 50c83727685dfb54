"""Normals and curvatures of a surface, including the points where its parametrisation degenerates.

At a pole or along a collapsed row of the net (all points of row ``u0`` equal) the partial
``S_v`` vanishes, so ``S_u x S_v`` and the fundamental forms give 0/0, though the surface itself is
usually smooth there. The values are then taken as limits:

* **normal** — near the row, ``S_v(u0 + d, v) = d S_uv(u0, v) + O(d^2)``, so the normal is the limit
  of ``sign(d) S_u x S_uv`` (``d > 0`` inside the domain, ``d < 0`` at its far end; the mirror case
  ``S_u = 0`` uses ``S_uv x S_v``);
* **curvatures** — every isoline ``u -> S(u, v_k)`` crosses the collapsed point with its own tangent
  ``S_u(u0, v_k)``, so it measures the normal curvature ``kappa_k = S_uu . n / |S_u|^2`` of the
  surface in that direction (Meusnier). Euler's formula ``kappa(t) = t^T B t`` over a fixed set of
  isolines is solved for the second fundamental form ``B`` of the tangent plane by least squares,
  and ``K = det B``, ``H = trace B / 2``.

Close to a collapsed end row the fundamental forms are ill-conditioned (``det`` ~ ``d^2``: the
error of K grows like ``eps / d^2``, 1e-9 at ``d`` = 1e-4 of the domain), so within a band of
:data:`BAND` of the domain next to such a row, normals, K and H are interpolated along the
degenerate direction by the cubic through the limit at the row and the regular values at 1, 2
and 3 band widths, where the forms are well conditioned again.

Whether a partial vanishes is decided per point against the scale of the control points that
support it (``diameter(local patch) / parameter range``, :func:`local_scales`), never against the
other points asked for, so a point's result does not depend on the rest of the grid, nor on a
control point far away (one coordinate of 1e16 once made every normal of a unit surface NaN).
NaN is returned only where no limit exists
(both partials vanish, or the limiting cross product does too, or the row is not collapsed).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from core.geometry.surface import BSplineSurface

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

# A partial (or cross product) below this fraction of the surface's scale counts as vanishing:
# at a pole the computed S_v is a few ulps of it.
VANISHING = 1e-10
# Isolines sampled through a collapsed point for the Euler fit (at (k + 1/2) / ISOLINES of the
# other direction's domain: well spread directions for a full or a half revolution).
ISOLINES = 6
# Width of the interpolated band next to a collapsed end row, as a fraction of the domain (capped
# at a third of the first knot span so the cubic never straddles a knot).
BAND = 1e-3


def _scales(surface: "BSplineSurface") -> tuple[float, float]:
    net = surface.control_net.reshape(-1, 3)
    diameter = float(np.linalg.norm(net.max(axis=0) - net.min(axis=0)))
    (u0, u1), (v0, v1) = surface.domain
    return diameter / (u1 - u0), diameter / (v1 - v0)


def row_scale(*vectors: FloatArray) -> FloatArray:
    """Per point, the largest absolute component of the given vectors (1 where all are 0): a
    divisor that brings them near 1, so products of two or four of them neither overflow nor
    underflow (coordinates of 1e150 squared in a cross product's length, of 1e-150 to 0)."""
    scale = np.max([np.max(np.abs(v), axis=-1) for v in vectors], axis=0)
    return np.where((scale > 0) & np.isfinite(scale), scale, 1.0)


def _dot(a: FloatArray, b: FloatArray) -> FloatArray:
    return np.einsum("...i,...i->...", a, b)


def _span_pairs(direction: object, params: FloatArray) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The first control index of the span of each parameter, and of the span before it (the
    same one except at an interior breakpoint, where both spans meet)."""
    p = direction.degree  # type: ignore[attr-defined]
    low = direction.domain[0]  # type: ignore[attr-defined]
    after = direction.spans(params) - p  # type: ignore[attr-defined]
    before = direction.spans(np.maximum(np.nextafter(params, -np.inf), low)) - p  # type: ignore[attr-defined]
    return after, before


def local_scales(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Per grid point: the scale of ``S_u`` and ``S_v`` there, ``diameter / parameter range``
    with the diameter of the (p+1) x (q+1) control points that support the point (the smaller of
    the two patches that meet at a breakpoint). Local, so one far-away control point (a
    coordinate of 1e16 in a unit surface) does not make every other partial "vanish"."""
    du, dv = surface.directions
    p, q = du.degree, dv.degree
    net = surface.wrapped_control_net
    iu, iu_before = _span_pairs(du, uu)
    iv, iv_before = _span_pairs(dv, vv)
    rows_u, rows_v = np.unique(np.concatenate([iu, iu_before])), np.unique(np.concatenate([iv, iv_before]))
    patches = net[np.add.outer(rows_u, np.arange(p + 1))][:, :, np.add.outer(rows_v, np.arange(q + 1))]
    diameter = np.linalg.norm(patches.max(axis=(1, 3)) - patches.min(axis=(1, 3)), axis=-1)   # (a, b)
    at_u = [np.searchsorted(rows_u, i) for i in (iu, iu_before)]
    at_v = [np.searchsorted(rows_v, j) for j in (iv, iv_before)]
    local = np.minimum.reduce([diameter[np.ix_(a, b)] for a in at_u for b in at_v])
    (u0, u1), (v0, v1) = surface.domain
    return local / (u1 - u0), local / (v1 - v0)


def vanishing_partials(surface: "BSplineSurface", su: FloatArray, sv: FloatArray,
                       uu: FloatArray | None = None, vv: FloatArray | None = None) -> tuple[BoolArray, BoolArray]:
    """Per point: does ``S_u`` vanish, does ``S_v`` vanish. On a grid ``(uu, vv)`` the test is
    against the local scale (:func:`local_scales`), else against the whole net's."""
    scale_u: FloatArray | float
    scale_v: FloatArray | float
    if uu is not None and vv is not None:
        scale_u, scale_v = term_scales(surface, np.asarray(uu, float), np.asarray(vv, float))
    else:
        scale_u, scale_v = _scales(surface)
    return (np.linalg.norm(su, axis=-1) <= VANISHING * scale_u,
            np.linalg.norm(sv, axis=-1) <= VANISHING * scale_v)


def _approach_signs(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``sign(d)`` of the one-sided limit: -1 at the far end of a non-closed direction."""
    (du, dv), ((_, u1), (_, v1)) = surface.directions, surface.domain
    su = np.where((uu == u1) & (du.mode != "closed"), -1.0, 1.0)
    sv = np.where((vv == v1) & (dv.mode != "closed"), -1.0, 1.0)
    return su, sv


def term_scales(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray,
                componentwise: bool = False) -> tuple[FloatArray, FloatArray]:
    """Per grid point: the size of the terms that sum to ``S_u`` and ``S_v`` there (the scale of
    their rounding), ``(sum |N'_i(u) M_j(v)| w_ij |P_ij| + |S| sum |N'_i M_j| w_ij) / w(u, v)``
    (and the same with ``M'``); per coordinate (a, b, 3) with ``componentwise``. A partial is a
    few ulps of it where it vanishes (the equal points of a pole cancel) and of its own size
    elsewhere, whatever the magnitude of control points that do not support the point: a
    coordinate of 1e16 in a unit patch no longer makes the partials beside it "vanish"."""
    du, dv = surface.directions
    bu, bv = du.dense_basis(uu, 1), dv.dense_basis(vv, 1)
    net, w = surface.wrapped_control_net, surface.wrapped_weights
    point = np.abs(surface.evaluate(uu, vv))                                    # (a, b, 3)
    weight = np.einsum("ai,ij,bj->ab", bu[0], w, bv[0])
    far = np.abs(net) * w[..., None]
    scales = []
    for first, second in ((np.abs(bu[1]), np.abs(bv[0])), (np.abs(bu[0]), np.abs(bv[1]))):
        terms = np.einsum("ai,ijd,bj->abd", first, far, second) + \
            point * np.einsum("ai,ij,bj->ab", first, w, second)[..., None]
        terms = terms / weight[..., None]
        scales.append(terms if componentwise else np.linalg.norm(terms, axis=-1))
    if componentwise:
        return scales[0], scales[1]
    local_u, local_v = local_scales(surface, uu, vv)
    return np.minimum(scales[0], local_u), np.minimum(scales[1], local_v)


def _abs_cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """``|a_2 b_3| + |a_3 b_2|`` and so on: the size of the terms of each component of ``a x b``."""
    a, b = np.abs(a), np.abs(b)
    return np.stack([a[..., 1] * b[..., 2] + a[..., 2] * b[..., 1], a[..., 2] * b[..., 0] + a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] + a[..., 1] * b[..., 0]], axis=-1)


def has_degenerate_points(surface: "BSplineSurface", d: FloatArray, uu: FloatArray | None = None,
                          vv: FloatArray | None = None) -> bool:
    """Whether any grid point of the first partials ``d`` needs a limit."""
    flat_u, flat_v = vanishing_partials(surface, d[1, 0], d[0, 1], uu, vv)
    return bool(np.any(flat_u | flat_v))


def unit_normals(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray, d: FloatArray) -> FloatArray:
    """Unit normals on the grid from partials ``d`` of order >= 2 (order 1 if no point is degenerate)."""
    su, sv = d[1, 0], d[0, 1]
    flat_u, flat_v = vanishing_partials(surface, su, sv, uu, vv)
    # each vector divided by its own largest component: every cross product below is compared
    # with the lengths of the same two vectors, so directions and tests do not change
    ru, rv = row_scale(su)[..., None], row_scale(sv)[..., None]
    su, sv = su / ru, sv / rv
    normal = np.cross(su, sv)
    reference = np.linalg.norm(su, axis=-1) * np.linalg.norm(sv, axis=-1)
    # the rounding of each coordinate of S_u and S_v is relative to that coordinate's own terms,
    # so the cross product's rounding is at most (|dS_u| x |S_v| + |S_u| x |dS_v|) with dS the
    # terms' sizes: partials nearly parallel because one huge coordinate dominates both (a 1e16
    # control point) still give a defined normal from their small, accurate coordinates
    tu, tv = term_scales(surface, uu, vv, componentwise=True)
    rounding = np.linalg.norm(_abs_cross(tu / ru, sv) + _abs_cross(su, tv / rv), axis=-1)
    reference = np.minimum(reference, rounding)
    if np.any(flat_u | flat_v):
        suv = d[1, 1] / row_scale(d[1, 1])[..., None]
        sign_u, sign_v = _approach_signs(surface, uu, vv)
        along_u = np.cross(su, suv) * sign_u[:, None, None]
        along_v = np.cross(suv, sv) * sign_v[None, :, None]
        only_v, only_u = flat_v & ~flat_u, flat_u & ~flat_v
        normal = np.where(only_v[..., None], along_u, np.where(only_u[..., None], along_v, normal))
        suv_norm = np.linalg.norm(suv, axis=-1)
        reference = np.where(only_v, np.linalg.norm(su, axis=-1) * suv_norm,
                             np.where(only_u, np.linalg.norm(sv, axis=-1) * suv_norm, reference))
        reference = np.where(flat_u & flat_v, 0.0, reference)
    length = np.linalg.norm(normal, axis=-1)
    defined = (length > VANISHING * reference) & (reference > 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(defined[..., None], normal / length[..., None], np.nan)


def fundamental_curvatures(d: FloatArray, normal: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``K = (LN - M^2) / (EG - F^2)``, ``H = (EN - 2FM + GL) / (2 (EG - F^2))`` (NaN where
    the first fundamental form is singular)."""
    first = row_scale(d[1, 0], d[0, 1])                  # scale-free: K ~ s2^2 / s1^4, H ~ s2 / s1^2
    second = row_scale(d[2, 0], d[1, 1], d[0, 2])
    su, sv = d[1, 0] / first[..., None], d[0, 1] / first[..., None]
    suu, suv, svv = (d[i, j] / second[..., None] for i, j in ((2, 0), (1, 1), (0, 2)))
    e_, f_, g_ = _dot(su, su), _dot(su, sv), _dot(sv, sv)
    l_, m_, n_ = _dot(suu, normal), _dot(suv, normal), _dot(svv, normal)
    det = e_ * g_ - f_ * f_
    ratio = second / first / first
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        gauss = np.where(det > 0, (l_ * n_ - m_ * m_) / det * ratio * ratio, np.nan)
        mean = np.where(det > 0, (e_ * n_ - 2 * f_ * m_ + g_ * l_) / (2 * det) * ratio, np.nan)
    return gauss, mean


def curvatures(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray,
               d: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Gaussian and mean curvature on the grid from partials ``d`` of order >= 2, as limits at
    collapsed rows and columns."""
    normal = unit_normals(surface, uu, vv, d)
    gauss, mean = fundamental_curvatures(d, normal)
    flat_u, flat_v = vanishing_partials(surface, d[1, 0], d[0, 1], uu, vv)
    gauss[flat_u & flat_v] = mean[flat_u & flat_v] = np.nan
    for i in np.unique(np.nonzero(flat_v & ~flat_u)[0]):
        cols = flat_v[i] & ~flat_u[i]
        gauss[i, cols], mean[i, cols] = _collapsed_point(surface, float(uu[i]), axis=0)
    for j in np.unique(np.nonzero(flat_u & ~flat_v)[1]):
        rows = flat_u[:, j] & ~flat_v[:, j]
        gauss[rows, j], mean[rows, j] = _collapsed_point(surface, float(vv[j]), axis=1)
    return gauss, mean


def _isolines(surface: "BSplineSurface", at: float, axis: int) -> tuple[FloatArray, ...]:
    """Along :data:`ISOLINES` isolines through row ``at`` (``axis`` 0: ``u = at``; 1: ``v = at``):
    their points, tangents, second derivatives, the vanishing partial, and limit normals."""
    low, high = surface.domain[1 - axis]
    others = low + (np.arange(ISOLINES) + 0.5) / ISOLINES * (high - low)
    fixed = np.array([at])
    if axis == 0:
        d = surface.derivatives(fixed, others, 2)[:, :, 0]
        points = surface.evaluate(fixed, others)[0]
        normal = unit_normals(surface, fixed, others, d[:, :, None])[0]
        return points, d[1, 0], d[2, 0], d[0, 1], normal
    d = surface.derivatives(others, fixed, 2)[:, :, :, 0]
    points = surface.evaluate(others, fixed)[:, 0]
    normal = unit_normals(surface, others, fixed, d[:, :, :, None])[:, 0]
    return points, d[0, 1], d[0, 2], d[1, 0], normal


def _collapsed_point(surface: "BSplineSurface", at: float, axis: int) -> tuple[float, float]:
    """K and H at the point a whole row collapses to, from Euler's formula over the isolines
    through it; NaN if the row is not collapsed or the isolines' normals disagree (a cone's apex:
    no tangent plane, so no limit)."""
    points, tangent, second, along, normal = _isolines(surface, at, axis)
    scale = _scales(surface)[1 - axis]
    low, high = surface.domain[1 - axis]
    collapsed = (np.all(np.linalg.norm(along, axis=-1) <= VANISHING * scale)
                 and np.all(np.linalg.norm(points - points[0], axis=-1) <= VANISHING * scale * (high - low)))
    if not collapsed or not _one_tangent_plane(normal):
        return np.nan, np.nan
    return _euler_fit(tangent, second, normal)


def _one_tangent_plane(normal: FloatArray) -> bool:
    return bool(np.all(np.isfinite(normal)) and np.all(normal @ normal[0] >= 1 - 1e-12))


def _euler_fit(tangent: FloatArray, second: FloatArray, normal: FloatArray) -> tuple[float, float]:
    """Second fundamental form from normal curvatures along several directions of one tangent plane."""
    speed2 = _dot(tangent, tangent)
    kappa = _dot(second, normal) / speed2
    e1 = tangent[0] / np.sqrt(speed2[0])
    e2 = np.cross(normal[0], e1)
    c, s = tangent @ e1 / np.sqrt(speed2), tangent @ e2 / np.sqrt(speed2)
    system = np.column_stack([c * c, 2 * c * s, s * s])
    singular_values = np.linalg.svd(system, compute_uv=False)
    if singular_values[-1] <= 1e-6 * singular_values[0]:   # the isolines share a tangent
        return np.nan, np.nan
    b11, b12, b22 = np.linalg.lstsq(system, kappa, rcond=None)[0]
    return float(b11 * b22 - b12 * b12), float(0.5 * (b11 + b22))


def collapsed_ends(surface: "BSplineSurface") -> list[tuple[int, float, float]]:
    """Net rows (axis 0) or columns (axis 1) that collapse to one point at a clamped end of the
    domain: ``(axis, parameter, inward sign)`` for each (the poles of a surface of revolution).
    "One point" is judged against the median step from the end row to the row next to it, not
    the whole net, so a control point far away does not collapse every end."""
    net = surface.control_net
    ends = []
    for axis, direction in enumerate(surface.directions):
        if direction.mode == "closed":
            continue
        t, p = direction.knots, direction.degree
        rows = np.moveaxis(net, axis, 0)
        for index, clamped, at, inward in ((0, t[0] == t[p], t[p], 1.0), (-1, t[-1] == t[-p - 1], t[-p - 1], -1.0)):
            row, beside = rows[index], rows[1 if index == 0 else -2]
            # each end point's distance to its neighbour, the median: one far neighbour (a
            # coordinate of 1e16) neither collapses the row nor keeps a true pole from collapsing
            steps = np.linalg.norm(beside - row, axis=-1)
            scale = float(np.median(steps))
            if scale == 0:
                pair = np.concatenate([row, beside]).reshape(-1, 3)
                scale = float(np.linalg.norm(pair.max(axis=0) - pair.min(axis=0)))
            if clamped and np.all(np.linalg.norm(row - row[0], axis=-1) <= VANISHING * scale):
                ends.append((axis, float(at), inward))
    return ends


def _band(surface: "BSplineSurface", axis: int, at: float) -> float:
    direction = surface.directions[axis]
    low, high = direction.domain
    breaks = np.unique(direction.knots[(direction.knots >= low) & (direction.knots <= high)])
    nearest = np.min(np.abs(breaks[breaks != at] - at))
    return float(min(BAND * (high - low), nearest / 3))


def _cubic_weights(x: FloatArray) -> FloatArray:
    """Lagrange weights (m, 4) of the cubic through the nodes 0, 1, 2, 3 at each ``x``."""
    nodes = np.arange(4.0)
    out = np.ones((x.size, 4))
    for k in range(4):
        for j in range(4):
            if j != k:
                out[:, k] *= (x - nodes[j]) / (nodes[k] - nodes[j])
    return out


def _bands(surface: "BSplineSurface", uu: FloatArray,
           vv: FloatArray) -> list[tuple[int, NDArray[np.intp], FloatArray, FloatArray, FloatArray]]:
    """For each collapsed end with grid points in its band: ``(axis, indices of those points along
    the axis, node grid u, node grid v, cubic weights (len(indices), 4))``; the nodes are the row
    itself and 1, 2, 3 band widths inside."""
    bands = []
    for axis, at, inward in collapsed_ends(surface):
        params = uu if axis == 0 else vv
        h = _band(surface, axis, at)
        near = np.flatnonzero((np.abs(params - at) < h) & (params != at))
        if near.size:
            nodes = at + inward * h * np.arange(4.0)
            nodes_u, nodes_v = (nodes, vv) if axis == 0 else (uu, nodes)
            bands.append((axis, near, nodes_u, nodes_v, _cubic_weights(np.abs(params[near] - at) / h)))
    return bands


def _blend(field: FloatArray, axis: int, near: NDArray[np.intp], at_nodes: FloatArray,
           weights: FloatArray) -> None:
    """Interpolated values in the band; where the row has no limit (NaN) the regular ones stay."""
    band = np.moveaxis(field, axis, 0)
    blended = np.tensordot(weights, np.moveaxis(at_nodes, axis, 0), axes=1)
    band[near] = np.where(np.isnan(blended), band[near], blended)


def blended_normals(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray, d: FloatArray) -> FloatArray:
    """:func:`unit_normals`, interpolated in the bands next to collapsed end rows."""
    normal = unit_normals(surface, uu, vv, d)
    for axis, at, _ in collapsed_ends(surface):
        on_row = (uu if axis == 0 else vv) == at
        if np.any(on_row) and not _one_tangent_plane(_isolines(surface, at, axis)[-1]):
            np.moveaxis(normal, axis, 0)[on_row] = np.nan
    for axis, near, nu_, nv_, weights in _bands(surface, uu, vv):
        _blend(normal, axis, near, unit_normals(surface, nu_, nv_, surface.derivatives(nu_, nv_, 2)),
               weights)
        normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return normal


def blended_curvatures(surface: "BSplineSurface", uu: FloatArray, vv: FloatArray,
                       d: FloatArray) -> tuple[FloatArray, FloatArray]:
    """:func:`curvatures`, interpolated in the bands next to collapsed end rows."""
    gauss, mean = curvatures(surface, uu, vv, d)
    for axis, near, nu_, nv_, weights in _bands(surface, uu, vv):
        node_gauss, node_mean = curvatures(surface, nu_, nv_, surface.derivatives(nu_, nv_, 2))
        _blend(gauss, axis, near, node_gauss, weights)
        _blend(mean, axis, near, node_mean, weights)
    return gauss, mean
