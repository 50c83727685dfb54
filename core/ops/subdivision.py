"""Bézier pieces, their subdivision and the bounds a global search prunes with.

A curve (surface) is cut into its Bézier pieces (A5.6's result, :func:`core.ops.insertion.bezier_map`)
in homogeneous form; a piece is split in halves by de Casteljau (The NURBS Book A1.5, all pieces
at once). With positive weights every piece lies in the convex hull of its Cartesian control
points, which lies in the *chord cylinder* (surface: the *corner box*) computed here: its axis the
chord ``B_p - B_0``, its radius the largest distance of a control point from that axis. The
distance from a point to it is a lower bound of the distance to the piece, and its radius (the
piece's *thickness*) shrinks quadratically under subdivision, so a branch-and-bound search near a
minimum keeps a bounded number of pieces at every level.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .insertion import bezier_map

FloatArray = NDArray[np.float64]


def curve_pieces(curve: BSplineCurve) -> tuple[FloatArray, FloatArray]:
    """Homogeneous Bézier points (S, p+1, d+1) of every span and the spans' (S, 2) intervals."""
    dmap, breaks = bezier_map(curve.direction)
    w = curve.weights
    homogeneous = np.hstack([curve.control_points * w[:, None], w[:, None]])
    rows = np.asarray(dmap.matrix @ homogeneous)
    p = curve.degree
    index = (np.arange(breaks.size - 1) * p)[:, None] + np.arange(p + 1)
    return rows[index], np.column_stack([breaks[:-1], breaks[1:]])


def surface_pieces(surface: BSplineSurface) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Homogeneous Bézier patches (Su, Sv, p+1, q+1, 4) and the u and v intervals (Su, 2), (Sv, 2)."""
    du, dv = surface.directions
    (mu, bu), (mv, bv) = bezier_map(du), bezier_map(dv)
    w = surface.weights
    net = np.concatenate([surface.control_net * w[..., None], w[..., None]], axis=2)
    nu, nv = net.shape[:2]
    along_u = np.asarray(mu.matrix @ net.reshape(nu, -1)).reshape(-1, nv, 4)
    both = np.asarray(mv.matrix @ along_u.transpose(1, 0, 2).reshape(nv, -1)).reshape(-1, along_u.shape[0], 4)
    both = both.transpose(1, 0, 2)                                        # (rows u, rows v, 4)
    p, q = du.degree, dv.degree
    iu = (np.arange(bu.size - 1) * p)[:, None] + np.arange(p + 1)
    iv = (np.arange(bv.size - 1) * q)[:, None] + np.arange(q + 1)
    patches = both[iu[:, None, :, None], iv[None, :, None, :]]
    return patches, np.column_stack([bu[:-1], bu[1:]]), np.column_stack([bv[:-1], bv[1:]])


def split_halves(points: FloatArray, axis: int = 1) -> tuple[FloatArray, FloatArray]:
    """De Casteljau at 1/2 along ``axis`` of a stack of Bézier control polygons (A1.5)."""
    work = np.moveaxis(points, axis, 0).copy()
    n = work.shape[0]
    left, right = [work[0].copy()], [work[-1].copy()]
    for _ in range(1, n):
        work = 0.5 * (work[:-1] + work[1:])
        left.append(work[0].copy())
        right.append(work[-1].copy())
    return np.moveaxis(np.stack(left), 0, axis), np.moveaxis(np.stack(right[::-1]), 0, axis)


def cartesian(points: FloatArray) -> FloatArray:
    return points[..., :-1] / points[..., -1:]


def chord_cylinders(points: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Per piece (K, n, d) of Cartesian points: origin, unit axis, axial range (K, 2), radius.
    A degenerate chord takes the first coordinate axis."""
    origin = points[:, 0]
    chord = points[:, -1] - origin
    length = np.linalg.norm(chord, axis=1)
    axis = np.where(length[:, None] > 0, chord / np.where(length > 0, length, 1.0)[:, None], 0.0)
    axis[length == 0, 0] = 1.0
    rel = points - origin[:, None]
    a = np.einsum("knd,kd->kn", rel, axis)
    radial = np.linalg.norm(rel - a[..., None] * axis[:, None], axis=2)
    return origin, axis, np.column_stack([a.min(axis=1), a.max(axis=1)]), radial.max(axis=1), length


def cylinder_distance(origin: FloatArray, axis: FloatArray, extent: FloatArray, radius: FloatArray,
                      point: FloatArray) -> FloatArray:
    """Distance from ``point`` to each chord cylinder (a lower bound of the distance to its piece)."""
    rel = point[None] - origin
    qa = np.einsum("kd,kd->k", rel, axis)
    qr = np.linalg.norm(rel - qa[:, None] * axis, axis=1)
    da = np.maximum(np.maximum(extent[:, 0] - qa, qa - extent[:, 1]), 0.0)
    dr = np.maximum(qr - radius, 0.0)
    return np.hypot(da, dr)


def corner_boxes(points: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Per patch (K, n, m, 3): origin, orthonormal frame (K, 3, 3) from the corners' edges and the
    patch's box (K, 3, 2) in that frame; the third axis is the patch's thickness direction."""
    origin = points[:, 0, 0]
    e1 = points[:, -1, 0] - origin + points[:, -1, -1] - points[:, 0, -1]
    e2 = points[:, 0, -1] - origin + points[:, -1, -1] - points[:, -1, 0]
    k = points.shape[0]
    first = _unit(e1, np.zeros(k), np.tile(np.eye(3)[0], (k, 1)))
    second = e2 - np.einsum("kd,kd->k", e2, first)[:, None] * first
    other_x, other_y = np.cross(first, np.eye(3)[0]), np.cross(first, np.eye(3)[1])
    other = np.where((np.linalg.norm(other_x, axis=1) > np.linalg.norm(other_y, axis=1))[:, None], other_x, other_y)
    second = _unit(second, np.linalg.norm(e2, axis=1), other)
    second = second - np.einsum("kd,kd->k", second, first)[:, None] * first     # once more: orthogonal
    second /= np.linalg.norm(second, axis=1)[:, None]
    frame = np.stack([first, second, np.cross(first, second)], axis=1)
    rel = (points - origin[:, None, None]).reshape(points.shape[0], -1, 3)
    coords = np.einsum("knd,kjd->knj", rel, frame)
    return origin, frame, np.stack([coords.min(axis=1), coords.max(axis=1)], axis=2)


def _unit(vectors: FloatArray, reference: FloatArray, spare: FloatArray) -> FloatArray:
    """Rows scaled to length 1; a row shorter than 1e-8 of its ``reference`` length (no reliable
    direction) takes the ``spare`` row instead, scaled to length 1."""
    size = np.linalg.norm(vectors, axis=1)
    good = size > 1e-8 * reference
    spare = spare / np.linalg.norm(spare, axis=1)[:, None]
    return np.where(good[:, None], vectors / np.where(good, size, 1.0)[:, None], spare)


def box_distance(origin: FloatArray, frame: FloatArray, box: FloatArray, point: FloatArray) -> FloatArray:
    """Distance from ``point`` to each oriented box of :func:`corner_boxes`."""
    coords = np.einsum("kd,kjd->kj", point[None] - origin, frame)
    excess = np.maximum(np.maximum(box[..., 0] - coords, coords - box[..., 1]), 0.0)
    return np.linalg.norm(excess, axis=1)
