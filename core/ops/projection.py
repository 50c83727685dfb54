"""Least-squares fits of one direction's spline space onto another, as linear maps.

When the target space contains the source curve (an inserted knot removed again, an elevated
degree lowered again) a fit reproduces it up to rounding; otherwise it is the best fit in the
least-squares sense on dense samples of every span, in homogeneous coordinates for a rational
object. :func:`projection_map` fits the whole direction (degree reduction -- a least-squares
equivalent of The NURBS Book A5.11 -- and closed directions), by the sparse banded normal
equations; :func:`local_fit` refits only the points a local algorithm changed (knot removal).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from core.geometry.direction import Direction

from .maps import DirectionMap, domain_samples, user_basis

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)


def _samples(source: Direction, target: Direction) -> np.ndarray:
    low, high = source.domain
    u = np.unique(np.concatenate([domain_samples(source, 4), domain_samples(target, 4)]))
    return u[(u >= low) & (u <= high)]


def projection_map(source: Direction, target: Direction, fix_ends: bool) -> DirectionMap:
    """Map from ``source``'s user points to the best fit in ``target``'s space (same domain).

    ``fix_ends`` keeps the curve's end points exactly: the first and last target points (the
    ends of a clamped target) are the source curve's ends, the others are fitted.
    """
    low, high = source.domain
    u = _samples(source, target)
    old, new = user_basis(source, u), user_basis(target, u)
    n = new.shape[1]
    if fix_ends:
        ends = user_basis(source, np.array([low, high]))
        old = old - new[:, [0]] @ ends[[0]] - new[:, [n - 1]] @ ends[[1]]
        new = new[:, 1:n - 1]
    gram = (new.T @ new).tocsc()
    import scipy.sparse.linalg as spla  # loaded with the first projection, not at start-up

    fitted = spla.splu(gram).solve(np.asarray((new.T @ old).toarray()))
    rows = np.vstack([ends[[0]].toarray(), fitted, ends[[1]].toarray()]) if fix_ends else fitted
    return DirectionMap(sp.csr_matrix(rows), target.degree, target.knots, target.mode)


def local_fit(source: Direction, target: Direction, reference: DirectionMap) -> DirectionMap:
    """``reference`` (a map onto ``target``'s space) with the points it computes -- every row
    that is not a plain copy of one old point -- refitted by least squares to the source curve
    on the spans those points influence; the copied points stay."""
    matrix = reference.matrix.tocsr()
    counts = np.diff(matrix.indptr)
    copies = np.zeros(matrix.shape[0], bool)
    single = np.flatnonzero(counts == 1)
    copies[single] = matrix.data[matrix.indptr[single]] == 1.0
    free = np.flatnonzero(~copies)
    if free.size == 0:
        return reference
    p, t = target.degree, target.knots
    u = _samples(source, target)
    u = u[(u >= t[free[0]]) & (u <= t[free[-1] + p + 1])]
    new = user_basis(target, u)
    rhs = user_basis(source, u) - new[:, np.flatnonzero(copies)] @ matrix[np.flatnonzero(copies)]
    rhs = rhs.tocsc()
    used = np.flatnonzero(np.diff(rhs.indptr))                 # only old points near the fit
    fitted = np.linalg.lstsq(new[:, free].toarray(), rhs[:, used].toarray(), rcond=None)[0]
    refitted = matrix.tolil()
    refitted[free] = 0.0
    refitted[np.ix_(free, used)] = fitted
    return DirectionMap(refitted.tocsr(), reference.degree, reference.knots, reference.mode)
