"""The global closest point of a curve or surface to a point (The NURBS Book section 6.1's point
inversion, made global by branch and bound).

The best of dense samples (span by span) is the first candidate, so the answer is never worse
than any sample. The Bézier pieces (:mod:`.subdivision`) are then searched: a piece whose chord
cylinder (surface: corner box) is further away than the best distance so far cannot hold a
nearer point and is dropped; the others are halved (de Casteljau) until they are flat to
``FLAT`` of the object's size, when Newton's iteration on ``C'(u) . (C(u) - P) = 0`` (eqs.
6.3-6.4; surfaces eqs. 6.6-6.7), kept inside the piece, finds the piece's own minimum. Every
piece of every span is considered, so the minimum found is the global one.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ControlPointError
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import span_samples
from core.geometry.surface import BSplineSurface, rational_surface_derivatives

from .closest_curve import search_curve
from .subdivision import (
    box_distance,
    cartesian,
    corner_boxes,
    split_halves,
    surface_pieces,
)

FloatArray = NDArray[np.float64]

#: halvings at most (a piece of 2^-60 of a span is a point)
DEPTH = 60
#: pieces kept at most: past it (a point equidistant from a whole arc, where no bound prunes)
#: the search stops and Newton's iteration runs from the pieces kept
MAX_PIECES = 4096
#: Newton's iteration runs from this many of the pieces nearest by their bound, every few rounds
NEWTON_STARTS = 4
NEWTON_EVERY = 6
#: a piece is searched by Newton's iteration and dropped once ``thickness * (distance + size) <=
#: CONVEX * size^2``: the squared distance is then convex along it, with one minimum
CONVEX = 0.05
#: a piece is dropped when it cannot be nearer than the best distance by this share of it
RELATIVE = 1e-13


def _checked_point(point: ArrayLike, dimension: int) -> FloatArray:
    try:
        q = np.asarray(point, dtype=float).ravel()
    except (TypeError, ValueError):
        raise ControlPointError(f"point: must be a finite {dimension}-D point, got {point!r}") from None
    if q.size != dimension or not np.all(np.isfinite(q)):
        raise ControlPointError(f"point: must be a finite {dimension}-D point, got {point!r}")
    return q


def closest_point_curve(curve: BSplineCurve, point: ArrayLike) -> tuple[float, FloatArray, float]:
    """Parameter, point and distance of the point of ``curve`` nearest ``point`` (global; all
    Bézier pieces searched at once, :mod:`.closest_curve`)."""
    return search_curve(curve, _checked_point(point, curve.dimension))


def _surface_newton(surface: BSplineSurface, q: FloatArray, u: FloatArray, v: FloatArray,
                    box: FloatArray, steps: int = 40) -> tuple[FloatArray, FloatArray]:
    """Projected Newton on ``|S - q|^2 / 2`` (eqs. 6.6-6.7) for many starts at once, each kept
    in its (u0, u1, v0, v1) box: a coordinate on its bound with the gradient pointing out is
    held and the other minimised along that edge; a non-convex step is a scaled gradient step."""
    def dot(a: FloatArray, b: FloatArray) -> FloatArray:
        return np.einsum("md,md->m", a, b)

    for _ in range(steps):
        d = _derivatives_at(surface, u, v)
        r = d[:, 0, 0] - q
        su, sv, suu, suv, svv = d[:, 1, 0], d[:, 0, 1], d[:, 2, 0], d[:, 1, 1], d[:, 0, 2]
        gu, gv = dot(r, su), dot(r, sv)
        h00, h01, h11 = dot(su, su) + dot(r, suu), dot(su, sv) + dot(r, suv), dot(sv, sv) + dot(r, svv)
        held_u = ((u <= box[:, 0]) & (gu > 0)) | ((u >= box[:, 1]) & (gu < 0))
        held_v = ((v <= box[:, 2]) & (gv > 0)) | ((v >= box[:, 3]) & (gv < 0))
        det = h00 * h11 - h01 * h01
        convex = (det > 0) & (h00 > 0)
        safe = np.where(convex, det, 1.0)
        one_u = np.where(h00 > 0, -gu / np.where(h00 > 0, h00, 1.0), -gu / np.maximum(dot(su, su), 1e-300))
        one_v = np.where(h11 > 0, -gv / np.where(h11 > 0, h11, 1.0), -gv / np.maximum(dot(sv, sv), 1e-300))
        du = np.where(convex, -(h11 * gu - h01 * gv) / safe, one_u)
        dv = np.where(convex, -(h00 * gv - h01 * gu) / safe, one_v)
        du = np.where(held_u, 0.0, np.where(held_v, one_u, du))
        dv = np.where(held_v, 0.0, np.where(held_u, one_v, dv))
        nu, nv = np.clip(u + du, box[:, 0], box[:, 1]), np.clip(v + dv, box[:, 2], box[:, 3])
        done = np.all(np.abs(nu - u) <= 2e-15 * np.maximum(1.0, np.abs(u))) and \
            np.all(np.abs(nv - v) <= 2e-15 * np.maximum(1.0, np.abs(v)))
        u, v = nu, nv
        if done:
            break
    return u, v


def _derivatives_at(surface: BSplineSurface, u: FloatArray, v: FloatArray, order: int = 2) -> FloatArray:
    """Partials (m, order+1, order+1, 3) at the parameter pairs ``(u_i, v_i)`` (not a grid)."""
    du, dv = surface.directions
    bu, bv = du.dense_basis(du.parameters(u), order), dv.dense_basis(dv.parameters(v), order)
    net = surface.homogeneous_net()
    raw = np.einsum("kmi,ijd,lmj->klmd", bu, net, bv)
    if surface.is_rational:
        raw = rational_surface_derivatives(raw, order)
    return raw.transpose(2, 0, 1, 3)


def _surface_at(surface: BSplineSurface, u: FloatArray, v: FloatArray) -> FloatArray:
    return _derivatives_at(surface, u, v, 0)[:, 0, 0]


def closest_point_surface(surface: BSplineSurface, point: ArrayLike) -> tuple[tuple[float, float], FloatArray, float]:
    """Parameters ``(u, v)``, point and distance of the point of ``surface`` nearest ``point``
    (global; see the module docstring)."""
    q = _checked_point(point, 3)
    du, dv = surface.directions
    us, vs = span_samples(du, 4 * (du.degree + 1)), span_samples(dv, 4 * (dv.degree + 1))
    grid = np.linalg.norm(surface.evaluate(us, vs) - q, axis=2)
    i, j = np.unravel_index(int(np.argmin(grid)), grid.shape)
    best, best_uv = float(grid[i, j]), (float(us[i]), float(vs[j]))

    def polish(boxes: FloatArray, starts: FloatArray | None = None) -> None:
        nonlocal best, best_uv
        start = (boxes[:, [0, 2]] + boxes[:, [1, 3]]) / 2 if starts is None else starts
        u, v = _surface_newton(surface, q, start[:, 0].copy(), start[:, 1].copy(), boxes)
        found = np.linalg.norm(_surface_at(surface, u, v) - q, axis=1)
        k = int(np.argmin(found))
        if found[k] < best:
            best, best_uv = float(found[k]), (float(u[k]), float(v[k]))

    domain = np.array([[*surface.domain[0], *surface.domain[1]]])
    polish(domain, np.array([best_uv]))
    patches, iu, iv = surface_pieces(surface)
    su, sv = patches.shape[:2]
    points = patches.reshape((su * sv,) + patches.shape[2:])
    boxes = np.column_stack([np.repeat(iu, sv, axis=0), np.tile(iv, (su, 1))])      # (K, 4)
    scale = max(float(np.abs(surface.control_net).max()), float(np.abs(q).max()), 1e-300)
    for level in range(DEPTH):
        origin, frame, extent = corner_boxes(cartesian(points))
        lower = box_distance(origin, frame, extent, q)
        keep = lower < best * (1 - RELATIVE) - 1e-15 * scale
        points, boxes, lower, extent = points[keep], boxes[keep], lower[keep], extent[keep]
        if points.shape[0] == 0:
            break
        size = extent[:, :, 1] - extent[:, :, 0]
        across = size[:, :2].max(axis=1)
        convex = size[:, 2] * (best + across) <= CONVEX * across ** 2
        if np.any(convex):
            polish(boxes[convex])
            points, boxes, lower = points[~convex], boxes[~convex], lower[~convex]
            if points.shape[0] == 0:
                break
        if level % NEWTON_EVERY == 0:
            polish(boxes[np.argsort(lower)[:NEWTON_STARTS]])
        if points.shape[0] > MAX_PIECES:
            polish(boxes[np.argsort(lower)[:MAX_PIECES // 16]])
            break
        points, boxes = _quarters(points, boxes)
    return best_uv, surface.evaluate([best_uv[0]], [best_uv[1]])[0, 0], best


def _quarters(points: FloatArray, boxes: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Every patch split in four (de Casteljau at the middle of u, then of v)."""
    left, right = split_halves(points, axis=1)
    halves = np.concatenate([left, right])
    mu = boxes[:, :2].mean(axis=1)
    ub = np.concatenate([np.column_stack([boxes[:, 0], mu, boxes[:, 2:]]),
                         np.column_stack([mu, boxes[:, 1], boxes[:, 2:]])])
    low, high = split_halves(halves, axis=2)
    mv = ub[:, 2:].mean(axis=1)
    vb = np.concatenate([np.column_stack([ub[:, :3], mv]), np.column_stack([ub[:, :2], mv, ub[:, 3]])])
    return np.concatenate([low, high]), vb


def closest_point(geometry: BSplineCurve | BSplineSurface, point: ArrayLike) -> tuple[object, FloatArray, float]:
    """``(parameter, point, distance)`` of the nearest point of a curve (parameter a float) or of
    a surface (parameter ``(u, v)``): the global minimum of the distance."""
    if isinstance(geometry, BSplineSurface):
        return closest_point_surface(geometry, point)
    if isinstance(geometry, BSplineCurve):
        return closest_point_curve(geometry, point)
    from core.errors import SplineError

    raise SplineError(f"geometry: must be a BSplineCurve or BSplineSurface, got {type(geometry).__name__}")
