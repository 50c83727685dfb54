"""Least-squares projection of one direction's spline space onto another, as a linear map.

When the target space contains the source curve (an inserted knot removed again, an elevated
degree lowered again) the projection reproduces it up to rounding; otherwise it is the best fit
in the least-squares sense on dense samples of every span, in homogeneous coordinates for a
rational object. Used by knot removal without a tolerance and by degree reduction (a
least-squares equivalent of The NURBS Book A5.11).
"""
from __future__ import annotations

import numpy as np

from ..direction import Direction
from .maps import DirectionMap, domain_samples, user_basis


def projection_map(source: Direction, target: Direction, fix_ends: bool) -> DirectionMap:
    """Map from ``source``'s user points to the best fit in ``target``'s space (same domain).

    ``fix_ends`` keeps the curve's end points exactly: the first and last target points (the
    ends of a clamped target) are the source curve's ends, the others are fitted.
    """
    low, high = source.domain
    u = np.unique(np.concatenate([domain_samples(source, 4), domain_samples(target, 4)]))
    u = u[(u >= low) & (u <= high)]
    old = user_basis(source, u)                                  # (m, n_source)
    new = user_basis(target, u)                                  # (m, n_target)
    n = new.shape[1]
    matrix = np.empty((n, old.shape[1]))
    free = np.arange(n)
    rhs = old
    if fix_ends:
        ends = user_basis(source, np.array([low, high]))
        matrix[0], matrix[-1] = ends
        rhs = old - np.outer(new[:, 0], ends[0]) - np.outer(new[:, -1], ends[1])
        free = free[1:-1]
    matrix[free] = np.linalg.lstsq(new[:, free], rhs, rcond=None)[0]
    return DirectionMap(matrix, target.degree, target.knots, target.mode)
