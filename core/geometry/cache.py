"""Cached basis matrices for fixed knots, degree and parameters.

While the user drags a control point, only the points change: the basis matrix ``B`` (rows =
samples, columns = basis functions) stays the same. A sampler builds it once (sparse, at most
p+1 non-zeros per row) and then

* ``evaluate(obj)`` re-evaluates everything with one sparse product ``B @ P``;
* ``update(obj, indices)`` recomputes only the samples whose basis functions support the moved
  points (local support: at most p+1 spans per point), returning which rows changed.

Rational objects are handled in homogeneous coordinates. Surfaces use one matrix per direction
and update the sub-grid ``rows_u x rows_v`` of a moved net point.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .basis import assemble, assemble_dense
from .curve import BSplineCurve
from .direction import Direction
from .surface import BSplineSurface, grid_product

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]


def stored_indices(direction: Direction, user_index: int) -> list[int]:
    """Basis-function (column) indices that carry a user point (two for wrapped copies)."""
    cols = [user_index]
    if direction.mode == "closed" and user_index < direction.degree:
        cols.append(user_index + direction.n_user)
    return cols


#: up to this many rows one einsum is the faster (7.5 against 16 us for a moved point's ~40
#: rows); beyond, p + 1 scaled gathers (2.2 against 3.6 ms for 30,000 rows)
EINSUM_UP_TO = 1024


def _local_product(local: FloatArray, columns: IntArray, points: FloatArray) -> FloatArray:
    """Rows ``sum_k local[r, k] * points[columns[r, k]]`` (``take`` gathers the rows four times
    faster than fancy indexing: 5 against 20 us for a moved point's ~400 rows)."""
    if len(local) <= EINSUM_UP_TO:
        return np.einsum("rk,rkd->rd", local, points.take(columns, axis=0))
    out = local[:, :1] * points.take(columns[:, 0], axis=0)
    for k in range(1, local.shape[1]):
        out += local[:, k:k + 1] * points.take(columns[:, k], axis=0)
    return out


class DirectionMatrix:
    """Basis matrix of one direction at fixed parameters, with point -> sample rows lookup.

    Keeps the local form (span and p+1 non-zero values per sample) next to the sparse matrix,
    so that a moved point re-evaluates its rows with a few small dense operations.
    """

    __slots__ = ("direction", "params", "spans", "local", "columns", "_matrix", "_sorted")

    #: below this many samples a full evaluation combines the local form (a few dense
    #: products) instead of building the sparse matrix: no ``scipy.sparse`` for a small design
    #: (start-up); above it the sparse product is the faster (0.56 against 2.2 ms
    #: for 30,000 samples of a cubic)
    SPARSE_FROM = 4096

    def __init__(self, direction: Direction, params: ArrayLike) -> None:
        p = direction.degree
        self.direction = direction
        self.params = direction.parameters(params)
        self.spans, self.local, _ = direction.local(self.params)
        self.columns = (self.spans - p)[:, None] + np.arange(p + 1)
        self._matrix: sp.csr_matrix | None = None
        self._sorted = bool(np.all(np.diff(self.spans) >= 0))

    @property
    def matrix(self) -> sp.csr_matrix:
        """The sparse (samples x stored points) basis matrix, built on first use."""
        if self._matrix is None:
            self._matrix = assemble(self.local, self.spans, self.direction.degree, self.direction.stored_count)
        return self._matrix

    def dense(self) -> FloatArray:
        """The basis matrix as a dense array, from the local form."""
        return assemble_dense(self.local, self.spans, self.direction.degree, self.direction.stored_count)

    def product(self, points: FloatArray) -> FloatArray:
        """``B @ points`` for every sample: the sparse product for many samples, else the local form."""
        if len(self.spans) >= self.SPARSE_FROM:
            return np.asarray(self.matrix @ points)
        return _local_product(self.local, self.columns, points)

    def matches(self, direction: Direction) -> bool:
        return self.direction.n_user == direction.n_user and self.direction.same_as(direction)

    def row_ranges(self, user_indices: ArrayLike) -> list[IntArray | slice]:
        """Sample rows influenced by the user points, as slices when the samples are sorted."""
        p = self.direction.degree
        cols = sorted({c for i in np.atleast_1d(user_indices)
                       for c in stored_indices(self.direction, int(i))})
        if not self._sorted:
            hit = np.any((self.columns[:, :, None] == np.array(cols)).reshape(len(self.spans), -1),
                         axis=1)
            return [np.flatnonzero(hit)]
        ranges: list[IntArray | slice] = []
        for c in cols:      # span s supports columns s-p..s, so column c touches spans c..c+p
            a = int(np.searchsorted(self.spans, c, side="left"))
            b = int(np.searchsorted(self.spans, c + p, side="right"))
            if b > a:
                ranges.append(slice(a, b))
        return ranges

    def rows_for(self, user_indices: ArrayLike) -> IntArray:
        """Sorted sample rows influenced by any of the user points."""
        parts = [np.arange(r.start, r.stop) if isinstance(r, slice) else r
                 for r in self.row_ranges(user_indices)]
        return np.unique(np.concatenate(parts)) if parts else np.empty(0, dtype=np.intp)

    def combine(self, rows: IntArray | slice, points: FloatArray) -> FloatArray:
        """``B[rows] @ points`` from the local form."""
        return _local_product(self.local[rows], self.columns[rows], points)


class CurveSampler:
    """Samples of a curve at fixed parameters, updated locally when points move.

    Examples
    --------
    >>> import numpy as np
    >>> c = BSplineCurve(np.random.default_rng(0).random((50, 3)))
    >>> s = CurveSampler(c, np.linspace(0, 1, 1000))
    >>> c2 = c.with_point(10, [0, 0, 5])
    >>> rows = s.update(c2, [10])
    >>> bool(np.allclose(s.values, c2.evaluate(s.params)))
    True
    """

    def __init__(self, curve: BSplineCurve, params: ArrayLike) -> None:
        self.basis = DirectionMatrix(curve.direction, params)
        self.values = self.evaluate(curve)

    @property
    def params(self) -> FloatArray:
        return self.basis.params

    def matches(self, curve: BSplineCurve) -> bool:
        """True when ``curve`` has the knots, degree, mode and dimension (2-D or 3-D) this
        sampler was built for."""
        return self.basis.matches(curve.direction) and self.values.shape[-1] == curve.dimension

    def evaluate(self, curve: BSplineCurve) -> FloatArray:
        """All samples (one sparse product for many); also stored as ``values``."""
        if curve.is_rational:
            h = self.basis.product(curve.homogeneous_points())
            self.values = h[:, :-1] / h[:, -1:]
        else:
            self.values = self.basis.product(curve.wrapped_control_points)
        return self.values

    def update(self, curve: BSplineCurve, user_indices: ArrayLike) -> list[IntArray | slice]:
        """Recompute the samples supported by the moved points; returns the changed row ranges.
        A curve of another dimension (a 2-D curve moved out of its plane) is evaluated whole."""
        if self.values.shape[-1] != curve.dimension:
            self.evaluate(curve)
            return [slice(None)]
        ranges = self.basis.row_ranges(user_indices)
        if curve.is_rational:
            source = curve.homogeneous_points()
            for rows in ranges:
                h = self.basis.combine(rows, source)
                self.values[rows] = h[:, :-1] / h[:, -1:]
        else:
            source = curve.wrapped_control_points
            for rows in ranges:
                self.values[rows] = self.basis.combine(rows, source)
        return ranges


class SurfaceSampler:
    """Grid samples of a surface at fixed ``u`` and ``v``, with optional first partials for
    normals, updated on the sub-grid a moved net point supports."""

    def __init__(self, surface: BSplineSurface, u: ArrayLike, v: ArrayLike) -> None:
        du, dv = surface.directions
        self.u = DirectionMatrix(du, u)
        self.v = DirectionMatrix(dv, v)
        self._bu = self.u.dense()
        self._bv = self.v.dense()
        self.values = self.evaluate(surface)

    def matches(self, surface: BSplineSurface) -> bool:
        du, dv = surface.directions
        return self.u.matches(du) and self.v.matches(dv)

    def evaluate(self, surface: BSplineSurface) -> FloatArray:
        self.values = self._block(surface, slice(None), slice(None))
        return self.values

    def update(self, surface: BSplineSurface, indices: ArrayLike) -> tuple[IntArray, IntArray]:
        """Recompute the block of samples supported by the moved (i, j) net points."""
        pairs = np.atleast_2d(np.asarray(indices, dtype=int))
        rows = self.u.rows_for(pairs[:, 0])
        cols = self.v.rows_for(pairs[:, 1])
        if rows.size and cols.size:
            lo_r, hi_r, lo_c, hi_c = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
            if hi_r - lo_r == rows.size and hi_c - lo_c == cols.size:
                self.values[lo_r:hi_r, lo_c:hi_c] = self._block(surface, slice(lo_r, hi_r),
                                                                slice(lo_c, hi_c))
            else:
                self.values[np.ix_(rows, cols)] = self._block(surface, rows, cols)
        return rows, cols

    def _block(self, surface: BSplineSurface, rows: IntArray | slice, cols: IntArray | slice) -> FloatArray:
        values = grid_product(self._bu[rows], surface.homogeneous_net(), self._bv[cols])
        if surface.is_rational:
            return values[..., :3] / values[..., 3:]
        return values
