"""The 2-D basis function of one net point of a tensor-product surface, on a parameter grid.

A non-rational surface weights P_ij by N_i,p(u) N_j,q(v) (The NURBS Book Eq. 3.11); a NURBS
surface by R_ij(u, v) = N_i,p(u) N_j,q(v) w_ij / sum_kl N_k,p(u) N_l,q(v) w_kl (Eq. 4.12). The
one-dimensional values come from Algorithm A2.2 (``Direction.dense_basis``), the grid is their
outer product, so the whole grid costs two small matrix products and no loop per sample. A closed
direction stores its first p points twice (wrapped): such a point is weighted by the sum of both
stored functions.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import PointIndexError

from .direction import Direction
from .surface import BSplineSurface

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]


def stored_functions(direction: Direction, index: int) -> list[int]:
    """The stored basis functions weighting user point ``index`` (two for a wrapped point)."""
    if direction.mode == "closed" and index < direction.degree:
        return [index, index + direction.n_user]
    return [index]


def point_basis(direction: Direction, index: int, params: FloatArray) -> tuple[FloatArray, FloatArray]:
    """(all stored functions at ``params`` (m, n_stored), user point ``index``'s function (m,))."""
    dense = direction.dense_basis(params)[0]
    return dense, dense[:, stored_functions(direction, index)].sum(axis=1)


def surface_point_basis(surface: BSplineSurface, key: tuple[int, int], u: ArrayLike,
                        v: ArrayLike) -> FloatArray:
    """The basis function of net point ``key`` = (i, j) on the grid ``u`` x ``v``:
    (len(u), len(v)) values of N_i,p(u) N_j,q(v), or R_ij(u, v) when the weights differ.

    >>> import numpy as np
    >>> s = BSplineSurface(np.zeros((4, 4, 3)), 3)
    >>> float(surface_point_basis(s, (0, 0), [0.0], [0.0])[0, 0])
    1.0
    """
    du, dv = surface.directions
    i, j = key
    for name, index, direction in (("i", i, du), ("j", j, dv)):
        if not 0 <= index < direction.n_user:
            raise PointIndexError(f"net point {name}={index}: must be in 0..{direction.n_user - 1}")
    all_u, bu = point_basis(du, i, du.parameters(u, "u"))
    all_v, bv = point_basis(dv, j, dv.parameters(v, "v"))
    product = np.outer(bu, bv)
    if not surface.is_rational:
        return product
    weights = surface.wrapped_weights
    # sum_kl N_k(u) N_l(v) w_kl on the grid; only p + 1 functions per row are non-zero, so the
    # sparse product keeps a large net's weights (n_u x n_v) from costing m n_u n_v
    denominator = np.asarray(sp.csr_matrix(all_u) @ weights) @ all_v.T
    return product * surface.weights[i, j] / denominator
