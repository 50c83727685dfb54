"""Surfaces through data: a grid of points (The NURBS Book A9.4) and a loft (skinning, section
10.3) through compatible curves. Both interpolate curve-wise along one axis with the curve
machinery of :mod:`core.construct.fitting`: parameters averaged over the rows (eqs. 9.5 / 9.3 / 9.6 per
row, then their mean), knots by averaging (eq. 9.8)."""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.errors import PointCountError
from .fitting import solve_collocation, averaged_knots, data_parameters
from core.geometry.knots import check_degree
from core.ops.errors import DegenerateParametersError, IncompatibleCurvesError
from core.geometry.surface import BSplineSurface, _pair
from core.geometry.validation import check_points

FloatArray = NDArray[np.float64]


def averaged_parameters(grid: FloatArray, axis: int, parameterization: str) -> FloatArray:
    """Parameters along ``axis``: each line's (eq. 9.5 etc.) averaged over the lines (A9.4)."""
    lines = np.moveaxis(grid, axis, 0).reshape(grid.shape[axis], -1, grid.shape[-1])
    u = np.mean([data_parameters(lines[:, j], parameterization) for j in range(lines.shape[1])], axis=0)
    u[0], u[-1] = 0.0, 1.0
    if np.any(np.diff(u) <= 0):
        raise DegenerateParametersError(f"points: lines {np.flatnonzero(np.diff(u) <= 0)[0]} and the next "
                                        f"along axis {axis} coincide everywhere")
    return u


def interpolate_along(values: FloatArray, axis: int, degree: int,
                      u: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Control values of the clamped interpolants through every line of ``values`` along
    ``axis`` at the parameters ``u`` (one LU for all lines), and their knots."""
    knots = averaged_knots(u, degree, u.size)
    lines = np.moveaxis(values, axis, 0)
    solved = solve_collocation(basis_functions(knots, degree, u), lines.reshape(u.size, -1))
    return np.moveaxis(solved.reshape(lines.shape), 0, axis), knots


def interpolate_grid(points: ArrayLike, degree: object = 3,
                     parameterization: str = "chord_length") -> BSplineSurface:
    """Clamped surface through a (r, s, 3) grid of points, u along the first index (A9.4)."""
    grid = check_points(points, ndim=3, name="points", dims=(3,))
    degrees = [check_degree(p, f"degree[{name}]") for p, name in zip(_pair(degree, "degree"), "uv")]
    for axis, p in enumerate(degrees):
        if grid.shape[axis] < p + 1:
            raise PointCountError(f"points: degree {p} along {'uv'[axis]} needs at least {p + 1} "
                                  f"lines of points, got {grid.shape[axis]}")
    net, knots = grid, []
    for axis, p in enumerate(degrees):
        net, k = interpolate_along(net, axis, p, averaged_parameters(grid, axis, parameterization))
        knots.append(k)
    return BSplineSurface(net, (degrees[0], degrees[1]), knots=(knots[0], knots[1]))


def _check_compatible(curves: Sequence[BSplineCurve]) -> None:
    first = curves[0]
    for i, c in enumerate(curves[1:], start=1):
        if not isinstance(c, BSplineCurve):
            raise IncompatibleCurvesError(f"curves[{i}]: must be a BSplineCurve, got {type(c).__name__}")
        if (c.degree, c.mode, c.control_points.shape[0]) != (first.degree, first.mode, first.control_points.shape[0]):
            raise IncompatibleCurvesError(
                f"curves[{i}]: degree {c.degree}, mode {c.mode!r}, {c.control_points.shape[0]} points differ "
                f"from curves[0] (degree {first.degree}, mode {first.mode!r}, {first.control_points.shape[0]} "
                f"points); make them compatible first (elevate_degree, refine_knots)")
        if not np.array_equal(c.knots, first.knots):
            raise IncompatibleCurvesError(f"curves[{i}]: knots differ from curves[0]'s; refine both to "
                                          f"the union of their knots first")


def loft(curves: Sequence[BSplineCurve], degree: int = 3, parameterization: str = "chord_length") -> BSplineSurface:
    """Surface through compatible curves (same degree, mode, knots): u along the curves, v across
    them, interpolating corresponding control points (homogeneous when rational) at averaged
    parameters; the v degree is at most ``len(curves) - 1``."""
    if len(curves) < 2:
        raise PointCountError(f"curves: a loft needs at least 2 curves, got {len(curves)}")
    if not isinstance(curves[0], BSplineCurve):
        raise IncompatibleCurvesError(f"curves[0]: must be a BSplineCurve, got {type(curves[0]).__name__}")
    _check_compatible(curves)
    q = min(check_degree(degree), len(curves) - 1)
    pts = np.stack([np.pad(c.control_points, ((0, 0), (0, 3 - c.dimension))) for c in curves], axis=1)
    weights = np.stack([c.weights for c in curves], axis=1)
    rational = any(c.is_rational for c in curves)
    v = averaged_parameters(pts, 1, parameterization)
    homogeneous = np.concatenate([pts * weights[..., None], weights[..., None]], axis=2) if rational else pts
    net, v_knots = interpolate_along(homogeneous, 1, q, v)
    first = curves[0]
    u_knots = None if first.knots_generated else first.knots
    if not rational:
        return BSplineSurface(net, (first.degree, q), knots=(u_knots, v_knots), mode=(first.mode, "clamped"))
    w = net[..., 3]
    return BSplineSurface(net[..., :3] / w[..., None], (first.degree, q), knots=(u_knots, v_knots),
                          weights=w, mode=(first.mode, "clamped"))
