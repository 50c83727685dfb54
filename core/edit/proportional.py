"""Proportional editing (as Blender and Class-A tools have it), with optional X / Y / Z symmetry.

A dragged control point (or row / column of a net) carries its neighbours: a point at distance
``d`` (in space, from the nearest dragged point) moves by ``f(d / radius)`` times the drag, with
the falloff ``f`` (1 at the dragged points, 0 at and beyond the radius):

* ``constant``: 1 inside the radius;
* ``linear``: ``1 - x``;
* ``smooth``: ``3 s^2 - 2 s^3`` with ``s = 1 - x`` (Blender's "smooth": zero slope at both ends).

Symmetry about the planes through ``centre`` normal to the chosen axes: the point that mirrors
the dragged one (found within ``tolerance``) moves by the mirrored drag, and its neighbours by the
falloff about it. Each point follows the source (dragged point or partner) that pulls it most,
and the mean of the tied ones (a point on a symmetry plane between a point and its partner stays
on the plane), so a symmetric net stays symmetric. Only positions change: knots, degree and weights are the
caller's to keep (they are not inputs here).
"""
from __future__ import annotations

from itertools import combinations
from typing import Iterable, Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import PointIndexError, SplineError

FloatArray = NDArray[np.float64]
FALLOFFS = ("constant", "linear", "smooth")
AXES = "xyz"


class ProportionalError(SplineError):
    """A proportional-editing setting breaks its rule (radius, falloff, symmetry axis)."""


def falloff(x: ArrayLike, kind: str) -> FloatArray:
    """The falloff at relative distances ``x = d / radius`` (1 at 0, 0 for x >= 1)."""
    if kind not in FALLOFFS:
        raise ProportionalError(f"falloff: must be one of {', '.join(FALLOFFS)}, got {kind!r}")
    x = np.asarray(x, dtype=float)
    inside = x < 1.0
    s = np.clip(1.0 - x, 0.0, 1.0)
    value = {"constant": np.ones_like(s), "linear": s, "smooth": s * s * (3.0 - 2.0 * s)}[kind]
    return np.where(inside, value, 0.0)


def _is_key(item: object, ndim: int) -> bool:
    if ndim == 1:
        return isinstance(item, (int, np.integer)) and not isinstance(item, bool)
    return isinstance(item, tuple) and len(item) == ndim and all(isinstance(k, (int, np.integer)) for k in item)


def _keys(points: FloatArray, dragged: object) -> list[tuple[int, ...]]:
    """Dragged point keys as tuples: an int (curve), an (i, j) pair (net), or a list of them."""
    shape = points.shape[:-1]
    try:
        items = [dragged] if _is_key(dragged, len(shape)) else list(dragged)  # type: ignore[call-overload]
    except TypeError:
        raise PointIndexError(f"dragged: {dragged!r} is not a control point key or a list of them") from None
    keys = []
    for item in items:
        if not _is_key(item, len(shape)):
            raise PointIndexError(f"dragged: {item!r} is not a control point key of a net of shape {shape}")
        key = (int(item),) if len(shape) == 1 else tuple(int(k) for k in item)  # type: ignore[arg-type, union-attr]
        if not all(0 <= k < n for k, n in zip(key, shape)):
            raise PointIndexError(f"dragged: {item!r} is outside the control points (shape {shape})")
        keys.append(key)
    if not keys:
        raise PointIndexError("dragged: no control point given")
    return keys


def net_line(shape: Sequence[int], axis: int, index: int) -> list[tuple[int, int]]:
    """The keys of row ``index`` along ``axis`` of a net: axis 0 fixes i (the points (index, j)),
    axis 1 fixes j."""
    if axis not in (0, 1) or not 0 <= index < shape[axis]:
        raise PointIndexError(f"line: axis must be 0 or 1 and index in 0..{shape[axis if axis in (0, 1) else 0] - 1}")
    return [(index, j) for j in range(shape[1])] if axis == 0 else [(i, index) for i in range(shape[0])]


def _check_radius(radius: float) -> float:
    if not (np.isfinite(radius) and radius >= 0):
        raise ProportionalError(f"radius: must be finite and >= 0, got {radius!r}")
    return float(radius)


def _factors_from(points: FloatArray, sources: FloatArray, radius: float, kind: str) -> FloatArray:
    """Falloff (shape of the net) about the nearest of the source positions (k, 3)."""
    flat = points.reshape(-1, points.shape[-1])
    d = np.min(np.linalg.norm(flat[:, None, :] - sources[None, :, :], axis=2), axis=1)
    x = d / radius if radius > 0 else np.where(d == 0, 0.0, np.inf)
    return falloff(x, kind).reshape(points.shape[:-1])


def proportional_factors(points: ArrayLike, dragged: object, radius: float, kind: str = "smooth") -> FloatArray:
    """Per-point factors (the net's shape, without the coordinate axis): 1 at the dragged
    points, falling to 0 at ``radius`` from the nearest of them."""
    p = np.asarray(points, dtype=float)
    keys = _keys(p, dragged)
    factors = _factors_from(p, np.array([p[k] for k in keys]), _check_radius(radius), kind)
    for k in keys:
        factors[k] = 1.0
    return factors


def _check_axes(axes: Iterable[str]) -> tuple[int, ...]:
    out = []
    for axis in axes:
        if axis not in AXES:
            raise ProportionalError(f"symmetry: axes must be among 'x', 'y', 'z', got {axis!r}")
        out.append(AXES.index(axis))
    return tuple(sorted(set(out)))


def symmetric_partners(points: ArrayLike, index: object, axes: Iterable[str], tolerance: float = 1e-9,
                       centre: ArrayLike = (0.0, 0.0, 0.0)) -> list[tuple[tuple[int, ...], FloatArray]]:
    """``(key, signs)`` of the points mirroring point ``index`` across each non-empty set of the
    chosen symmetry planes (within ``tolerance``); ``signs`` (d,) turn the drag into the partner's.
    A point on a symmetry plane is its own mirror there and is not listed."""
    p = np.asarray(points, dtype=float)
    key = _keys(p, index)[0]
    dims = _check_axes(axes)
    c = np.asarray(centre, dtype=float)[: p.shape[-1]]
    flat = p.reshape(-1, p.shape[-1])
    found: list[tuple[tuple[int, ...], FloatArray]] = []
    for size in range(1, len(dims) + 1):
        for subset in combinations([d for d in dims if d < p.shape[-1]], size):
            signs = np.ones(p.shape[-1])
            signs[list(subset)] = -1.0
            image = c + signs * (p[key] - c)
            distance = np.linalg.norm(flat - image, axis=1)
            nearest = int(np.argmin(distance))
            partner = tuple(int(k) for k in np.unravel_index(nearest, p.shape[:-1]))
            if distance[nearest] <= tolerance and partner != key and all(partner != f[0] for f in found):
                found.append((partner, signs))
    return found


def proportional_offsets(points: ArrayLike, dragged: object, delta: ArrayLike, radius: float,
                         kind: str = "smooth", symmetry: Iterable[str] = (), tolerance: float = 1e-9,
                         centre: ArrayLike = (0.0, 0.0, 0.0)) -> FloatArray:
    """Offsets (the net's shape) of a proportional drag by ``delta``: each point follows the
    source (the dragged points, or their mirror partners across one set of symmetry planes) that pulls
    it most."""
    p = np.asarray(points, dtype=float)
    d = np.asarray(delta, dtype=float)
    if d.shape != p.shape[-1:] or not np.all(np.isfinite(d)):
        raise ProportionalError(f"delta: must be {p.shape[-1]} finite numbers, got {d.tolist()}")
    radius = _check_radius(radius)
    keys = _keys(p, dragged)
    mirrored: dict[tuple[float, ...], list[tuple[int, ...]]] = {}
    for key in keys:
        for partner, signs in symmetric_partners(p, key if len(key) > 1 else key[0], symmetry, tolerance, centre):
            if partner not in keys:
                mirrored.setdefault(tuple(signs), []).append(partner)
    groups = [(keys, d)] + [(partners, np.array(signs) * d) for signs, partners in mirrored.items()]
    best = np.full(p.shape[:-1], -1.0)
    total = np.zeros_like(p)
    count = np.zeros(p.shape[:-1])
    for group_keys, move in groups:
        factors = _factors_from(p, np.array([p[k] for k in group_keys]), radius, kind)
        for k in group_keys:
            factors[k] = 1.0
        ties = np.isclose(factors, best, rtol=0, atol=1e-12) & (factors > 0)
        wins = (factors > best) & ~ties
        total[wins], count[wins] = factors[wins][:, None] * move, 1.0
        total[ties] += factors[ties][:, None] * move
        count[ties] += 1.0
        best = np.maximum(best, factors)
    return total / np.maximum(count, 1.0)[..., None]
