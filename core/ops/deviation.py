"""An upper bound of the distance between two non-rational B-spline surfaces of one shape family.

Sampling both surfaces on a grid misses the maxima between the grid lines: a removal of u = 1/3
from a 6 x 6 random bicubic net (seed 15) was measured 0.69155 where the true deviation is
0.69803, and a removal 1 % over the tolerance was accepted. Here the two surfaces are first put
on one representation, exactly: the lower degree elevated (A5.9) and each knot vector refined
to the union of both (A5.4), so that their difference is the B-spline surface whose control net
is the difference of the nets. Along the other direction the convex hull property bounds that
difference: for a fixed ``u``, ``|D(u, v)| <= max_j |sum_i N_i(u) dP_ij|`` for every ``v``; two
rounds of midpoint refinement of the other direction bring that bound to within ~1/16 of the
polygon's distance from the curve. Along the changed direction the bound is sampled on every span
and refined at its largest samples (golden section), as curves are.
"""
from __future__ import annotations

import numpy as np

from core.geometry.surface import BSplineSurface

from .maps import FloatArray, domain_samples

REFINEMENTS = 2            # midpoint rounds of the other direction (each cuts the hull gap ~4x)


def _multiplicities(knots: FloatArray) -> dict[float, int]:
    values, counts = np.unique(knots, return_counts=True)
    return {float(v): int(c) for v, c in zip(values, counts)}


def _common(a: BSplineSurface, b: BSplineSurface) -> tuple[BSplineSurface, BSplineSurface] | None:
    """``a`` and ``b`` on the same degrees and knots (exact), or None where that is not safe:
    a closed or open direction (elevation clamps open ends), a rational surface, other domains."""
    from .degree import elevate_degree
    from .insertion import refine_knots

    if a.is_rational or b.is_rational or a.domain != b.domain:
        return None
    for axis in (0, 1):
        if a.directions[axis].mode != "clamped" or b.directions[axis].mode != "clamped":
            return None
        pa, pb = a.degree[axis], b.degree[axis]
        if pa < pb:
            a = elevate_degree(a, pb - pa, axis)
        elif pb < pa:
            b = elevate_degree(b, pa - pb, axis)
        ma, mb = _multiplicities(a.knots[axis]), _multiplicities(b.knots[axis])
        need_a = [v for v, c in mb.items() for _ in range(c - ma.get(v, 0))]
        need_b = [v for v, c in ma.items() for _ in range(c - mb.get(v, 0))]
        if need_a:
            a = refine_knots(a, need_a, axis)
        if need_b:
            b = refine_knots(b, need_b, axis)
        if not np.array_equal(a.knots[axis], b.knots[axis]):
            return None
    return a, b


def surface_deviation_bound(old: BSplineSurface, new: BSplineSurface, axis: int,
                            within: tuple[float, float] | None = None) -> float | None:
    """An upper bound of ``max |old - new|`` over the domain (direction ``axis`` restricted to
    ``within``), or None where the two cannot be put on one representation exactly."""
    from .insertion import refine_knots

    pair = _common(old, new)
    if pair is None:
        return None
    a, b = pair
    difference = BSplineSurface(a.control_net - b.control_net, a.degree, a.knots)
    other = 1 - axis
    for _ in range(REFINEMENTS):
        direction = difference.directions[other]
        low, high = direction.domain
        breaks = np.unique(direction.knots[(direction.knots >= low) & (direction.knots <= high)])
        difference = refine_knots(difference, 0.5 * (breaks[:-1] + breaks[1:]), other)
    net = np.moveaxis(difference.control_net, axis, 0)          # (changed, other, 3)
    changed = difference.directions[axis]

    def bound(params: FloatArray) -> FloatArray:
        rows = changed.dense_basis(params)[0] @ net.reshape(net.shape[0], -1)
        return np.asarray(np.linalg.norm(rows.reshape(params.size, net.shape[1], 3), axis=-1).max(axis=1))

    u = domain_samples(changed, 16)
    if within is not None:
        u = u[(u >= within[0]) & (u <= within[1])]
    if u.size == 0:
        return 0.0
    from .maps import _refined_maximum

    values = bound(u)
    return max(float(values.max()), _refined_maximum(bound, u, values))
