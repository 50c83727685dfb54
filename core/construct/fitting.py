"""Curves through or near data points: global interpolation (The NURBS Book A9.1, with end
derivatives section 9.2.2, periodic for closed curves) and least-squares approximation (A9.7).

Parameters by eq. 9.3 (uniform), 9.5 (chord length) or 9.6 (centripetal); knots by averaging
(eq. 9.8, or eq. 9.22 with end derivatives) for interpolation and by eqs. 9.68-9.69 for
approximation. The banded systems are solved with scipy's sparse LU.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import PointCountError, SplineError
from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.knots import check_degree
from core.geometry.validation import check_points
from core.ops.errors import DegenerateParametersError, RepeatedPointError
from core.ops.insertion import periodic_knot_vector
from core.ops.maps import user_basis

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]
PARAMETERIZATIONS = ("uniform", "chord_length", "centripetal")


def check_data(points: ArrayLike, closed: bool = False, name: str = "points") -> FloatArray:
    """Data points (m, d) with no two consecutive ones equal (for a closed set, a last point
    equal to the first is the closing point and is dropped)."""
    q = check_points(points, ndim=2, name=name)
    if closed and q.shape[0] > 1 and np.array_equal(q[0], q[-1]):
        q = q[:-1]
    following = np.roll(q, -1, axis=0) if closed else q[1:]
    same = np.flatnonzero(np.all(following == q[:following.shape[0]], axis=1))
    if same.size:
        i = int(same[0])
        j = (i + 1) % q.shape[0]
        raise RepeatedPointError(f"{name}[{i}] and {name}[{j}]: consecutive points are equal "
                                 f"({q[i].tolist()}); remove the repeated point")
    return q


def data_parameters(points: FloatArray, parameterization: str = "chord_length",
                    closed: bool = False) -> FloatArray:
    """Parameters in [0, 1] of the points (eq. 9.3 / 9.5 / 9.6); the last is exactly 1. A closed
    set gets m + 1 values, the last (1) for the return to the first point."""
    if parameterization not in PARAMETERIZATIONS:
        raise SplineError(f"parameterization: must be one of {', '.join(PARAMETERIZATIONS)}, "
                          f"got {parameterization!r}")
    ends = np.vstack([points, points[:1]]) if closed else points
    chords = np.diff(ends, axis=0)
    size = float(np.max(np.abs(chords), initial=0.0))
    if size > 0 and np.isfinite(size):     # parameters are scale-free: chords near 1 by an exact 2^k
        chords = chords * 2.0 ** -np.round(np.log2(size))     # (1e-200 underflowed, 1e200 overflowed)
    steps = np.linalg.norm(chords, axis=1)
    if parameterization == "uniform" or steps.sum() == 0:
        steps = np.ones_like(steps)
    elif parameterization == "centripetal":
        steps = np.sqrt(steps)
    u = np.concatenate([[0.0], np.cumsum(steps) / steps.sum()])
    u[-1] = 1.0                        # the sum's rounding must not push the end past the domain
    return u


def chord_length_parameters(points: np.ndarray) -> np.ndarray:
    """Parameters in [0, 1] proportional to the accumulated chord length (eq. 9.5)."""
    return data_parameters(np.asarray(points, float), "chord_length")


def averaged_knots(u: FloatArray, degree: int, count: int) -> FloatArray:
    """Clamped knots for ``count`` control points whose interior knots average ``p`` consecutive
    parameters (eq. 9.8): ``t_{j+p} = (u_j + ... + u_{j+p-1}) / p``; with two more points than
    parameters (end derivatives) the windows start at ``u_0`` (eq. 9.22)."""
    p = degree
    start = 1 if count == u.size else 0
    sums = np.concatenate([[0.0], np.cumsum(u)])
    j = np.arange(start, start + count - p - 1)
    inner = (sums[j + p] - sums[j]) / p
    return np.concatenate([np.full(p + 1, u[0]), inner, np.full(p + 1, u[-1])])


def solve_collocation(matrix: sp.spmatrix, rhs: FloatArray) -> FloatArray:
    """Solve a square B-spline system: banded LAPACK (gbsv) when the band is narrow, as it is
    for interpolation and normal equations, sparse LU otherwise (periodic systems)."""
    import scipy.linalg as sla  # the solvers are loaded with the first fit, not at start-up
    import scipy.sparse.linalg as spla

    coo = sp.coo_matrix(matrix)
    lower = int(max(0, (coo.row - coo.col).max(initial=0)))
    upper = int(max(0, (coo.col - coo.row).max(initial=0)))
    try:
        if lower + upper < 64:
            band = np.zeros((lower + upper + 1, coo.shape[1]))
            band[upper + coo.row - coo.col, coo.col] = coo.data
            return np.asarray(sla.solve_banded((lower, upper), band, rhs, check_finite=False))
        return np.asarray(spla.splu(sp.csc_matrix(matrix)).solve(np.ascontiguousarray(rhs)))
    except (RuntimeError, np.linalg.LinAlgError):
        raise DegenerateParametersError(
            "points: the fitting system is singular for these parameters; try another "
            "parameterization or other points") from None


def _open_interpolant(q: FloatArray, u: FloatArray, p: int, tangents: FloatArray | None) -> BSplineCurve:
    m = q.shape[0]
    count = m if tangents is None else m + 2
    knots = averaged_knots(u, p, count)
    rows = basis_functions(knots, p, u)
    if tangents is None:
        return BSplineCurve(solve_collocation(rows, q), p, knots=knots)
    ends = basis_functions(knots, p, u[[0, -1]], derivative=1)
    matrix = sp.vstack([rows[:1], ends[:1], rows[1:-1], ends[1:], rows[-1:]])
    rhs = np.vstack([q[:1], tangents[:1], q[1:-1], tangents[1:], q[-1:]])
    return BSplineCurve(solve_collocation(matrix, rhs), p, knots=knots)


def _closed_interpolant(q: FloatArray, u: FloatArray, p: int) -> BSplineCurve:
    """Periodic interpolant: knots at the parameters for odd degrees, halfway between them for
    even degrees (where knots at the data would make the system singular for uniform data)."""
    m = q.shape[0]
    period = u[:m] if p % 2 else 0.5 * (u[:m] + u[1:])
    knots = periodic_knot_vector(period, 1.0, p)
    direction = Direction(m, p, "closed", knots)
    params = direction.parameters(u[:m])
    matrix = sp.csc_matrix(user_basis(direction, params))
    return BSplineCurve(solve_collocation(matrix, q), p, knots=knots, mode="closed")


def interpolate(points: ArrayLike, degree: int = 3, parameterization: str = "chord_length",
                closed: bool = False, end_tangents: ArrayLike | None = None) -> BSplineCurve:
    """B-spline of ``degree`` (1-10) through every point (A9.1).

    Open: clamped on [0, 1], knots by averaging (eq. 9.8). ``end_tangents = (D_0, D_end)`` adds
    the first derivatives at both ends (with respect to the [0, 1] parameter; two more control
    points, knots by eq. 9.22; degree >= 2). ``closed=True``: a periodic curve, C^(p-1) across the
    seam, through every point (the editor's closed mode with given knots).

    >>> c = interpolate([[0, 0], [1, 1], [2, 0], [3, 1]], degree=2, parameterization="uniform")
    >>> np.round(c.evaluate([1 / 3]), 12).tolist()
    [[1.0, 1.0]]
    """
    p = check_degree(degree)
    q = check_data(points, closed)
    m = q.shape[0]
    extra = 0 if end_tangents is None else 2
    if m + extra < p + 1 or m < 2:
        raise PointCountError(f"points: degree {p} interpolation needs at least {max(p + 1 - extra, 2)} "
                              f"points, got {m}")
    u = data_parameters(q, parameterization, closed)
    if closed:
        if end_tangents is not None:
            raise SplineError("end_tangents: a closed curve has no ends; leave end_tangents out")
        return _closed_interpolant(q, u, p)
    tangents = None
    if end_tangents is not None:
        if p < 2:
            raise SplineError("end_tangents: degree 1 cannot take end tangents; use degree >= 2")
        tangents = check_points(end_tangents, ndim=2, name="end_tangents", dims=(q.shape[1],))
        if tangents.shape[0] != 2:
            raise SplineError(f"end_tangents: give two vectors (start, end), got {tangents.shape[0]}")
    return _open_interpolant(q, u, p, tangents)


def approximation_knots(u: FloatArray, degree: int, count: int) -> FloatArray:
    """Clamped knots for ``count`` control points from ``m`` parameters (eqs. 9.68-9.69):
    ``d = m / (count - p)``, ``t_{p+j} = (1 - a) u_{i-1} + a u_i`` with ``i = int(j d)``,
    ``a = j d - i``; every span then holds a parameter (Schoenberg-Whitney)."""
    p, m = degree, u.size
    d = m / (count - p)
    j = np.arange(1, count - p)
    i = (j * d).astype(int)
    a = j * d - i
    inner = (1 - a) * u[i - 1] + a * u[i]
    return np.concatenate([np.full(p + 1, u[0]), inner, np.full(p + 1, u[-1])])


DENSE_QR_ENTRIES = 2**22       # a dense least-squares matrix of at most 32 MB is solved by QR


def least_squares(matrix: sp.spmatrix, rhs: FloatArray) -> FloatArray:
    """``argmin |N P - R|`` for the sparse basis matrix ``N``.

    A9.7 solves the normal equations ``N^T N P = N^T R``, which square the condition number:
    degree 6 with 29 control points for 32 data points lost 6 digits of the residual. A matrix of
    at most :data:`DENSE_QR_ENTRIES` entries is solved by Householder QR, ``R P = Q^T R`` (the
    condition number enters once; LAPACK's SVD-based ``lstsq`` lost 30 times more on that case);
    a larger one (banded, bandwidth p) by the sparse normal
    equations followed by two steps of iterative refinement on the true residual, which recover
    the QR accuracy as long as ``cond(N)^2 * eps < 1``.
    """
    rows, cols = matrix.shape
    if rows * cols <= DENSE_QR_ENTRIES:
        import scipy.linalg as sla

        q, r = np.linalg.qr(matrix.toarray())
        return np.asarray(sla.solve_triangular(r, q.T @ rhs))
    normal = (matrix.T @ matrix).tocsc()
    solution = solve_collocation(normal, np.asarray(matrix.T @ rhs))
    for _ in range(2):
        residual = rhs - matrix @ solution
        solution = solution + solve_collocation(normal, np.asarray(matrix.T @ residual))
    return np.asarray(solution)


def approximate(points: ArrayLike, n_control: int, degree: int = 3, parameterization: str = "chord_length",
                fixed_ends: bool = True) -> tuple[BSplineCurve, float]:
    """Least-squares clamped B-spline of ``n_control`` points near the data (A9.7) and the
    largest distance from a data point to the curve at its parameter. ``fixed_ends`` makes the
    curve start and end exactly at the first and last points (as A9.7 does)."""
    p = check_degree(degree)
    q = check_data(points)
    m = q.shape[0]
    if isinstance(n_control, bool) or not isinstance(n_control, (int, np.integer)) or n_control < p + 1:
        raise PointCountError(f"n_control: degree {p} needs at least {p + 1} control points, got {n_control!r}")
    if n_control > m:
        raise PointCountError(f"n_control: {n_control} control points need at least as many data points, got {m}")
    u = data_parameters(q, parameterization)
    knots = approximation_knots(u, p, n_control)
    basis = basis_functions(knots, p, u).tocsc()
    ctrl = np.empty((n_control, q.shape[1]))
    free = np.arange(n_control)
    rhs = q
    if fixed_ends:
        ctrl[0], ctrl[-1] = q[0], q[-1]
        rhs = q - basis[:, [0]] @ q[:1] - basis[:, [n_control - 1]] @ q[-1:]
        free = free[1:-1]
    ctrl[free] = least_squares(basis[:, free], np.asarray(rhs))
    curve = BSplineCurve(ctrl, p, knots=knots)
    return curve, float(np.linalg.norm(curve.evaluate(u) - q, axis=1).max())
