"""Surfaces through data: a grid of points (The NURBS Book A9.4) and a loft (skinning, section
10.3) through section curves, made compatible first. Both interpolate curve-wise along one axis with the curve
machinery of :mod:`core.construct.fitting`: parameters averaged over the rows (eqs. 9.5 / 9.3 / 9.6 per
row, then their mean), knots by averaging (eq. 9.8)."""
from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Literal, overload

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import PointCountError, SplineError, WeightError
from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.knots import check_degree
from core.geometry.surface import BSplineSurface, _pair
from core.geometry.validation import check_points
from core.ops.errors import DegenerateParametersError
from core.ops.insertion import periodic_knot_vector
from core.ops.maps import user_basis

from .fitting import averaged_knots, data_parameters, solve_collocation
from .loft_ends import EndConditionError, end_direction, interpolate_with_ends, row_derivatives

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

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


def _section_parameters(pts: FloatArray, parameterization: object, closed: bool) -> FloatArray:
    """v of every section: given values (mapped onto [0, 1]), or averaged over the rows of
    corresponding control points (eq. 9.5 etc.); a closed loft has one more, 1, for the return."""
    count = pts.shape[1] + (1 if closed else 0)
    if isinstance(parameterization, str):
        if not closed:
            return averaged_parameters(pts, 1, parameterization)
        v = np.mean([data_parameters(row, parameterization, True) for row in pts], axis=0)
    else:
        v = np.asarray(parameterization, dtype=float).ravel()
        if v.size != count or not np.all(np.isfinite(v)):
            raise SplineError(f"parameterization: give {count} finite section parameters or a name, got {v.size}")
        v = (v - v[0]) / (v[-1] - v[0]) if v[-1] != v[0] else v
    v[0], v[-1] = 0.0, 1.0
    if np.any(np.diff(v) <= 0):
        raise DegenerateParametersError(f"curves: sections {int(np.flatnonzero(np.diff(v) <= 0)[0])} and the "
                                        f"next have the same parameter (they coincide); remove one")
    return v


def _closed_along(values: FloatArray, degree: int, v: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Periodic interpolation along axis 1 (knots as :func:`core.construct.fitting.interpolate`)."""
    m = values.shape[1]
    period = v[:m] if degree % 2 else 0.5 * (v[:m] + v[1:])
    knots = periodic_knot_vector(period, 1.0, degree)
    direction = Direction(m, degree, "closed", knots)
    matrix = sp.csc_matrix(user_basis(direction, direction.parameters(v[:m])))
    lines = np.moveaxis(values, 1, 0)
    solved = solve_collocation(matrix, lines.reshape(m, -1))
    return np.moveaxis(solved.reshape(lines.shape), 0, 1), knots


@overload
def loft(curves: Sequence[BSplineCurve], degree: int = ..., parameterization: object = ...,
         closed: bool = ..., with_parameters: Literal[False] = ..., *, start: object = ..., end: object = ...,
         magnitude: float = ...) -> BSplineSurface: ...
@overload
def loft(curves: Sequence[BSplineCurve], degree: int = ..., parameterization: object = ...,
         closed: bool = ..., *, with_parameters: Literal[True], start: object = ..., end: object = ...,
         magnitude: float = ...) -> tuple[BSplineSurface, FloatArray]: ...
@overload
def loft(curves: Sequence[BSplineCurve], degree: int = ..., parameterization: object = ...,
         closed: bool = ..., with_parameters: bool = ..., *, start: object = ..., end: object = ...,
         magnitude: float = ...) -> BSplineSurface | tuple[BSplineSurface, FloatArray]: ...


def loft(curves: Sequence[BSplineCurve], degree: int = 3, parameterization: object = "chord_length",
         closed: bool = False, with_parameters: bool = False, *, start: object = None, end: object = None,
         magnitude: float = 1.0) -> BSplineSurface | tuple[BSplineSurface, FloatArray]:
    """Skinned surface through the section curves (The NURBS Book section 10.3): u along the
    curves, v across them. The sections are made compatible first (:mod:`.compatible`: degree
    elevation, then knot merging; exact), then corresponding control points (homogeneous when
    rational) are interpolated across the sections at the section parameters ``v_k`` --
    averaged over the rows (``parameterization`` = "chord_length", "centripetal", "uniform") or
    given (one value per section, plus one for the return when closed). ``S(u, v_k)`` is section
    ``k``. The v degree is at most ``len(curves) - 1``; ``closed=True`` closes the loft back to the
    first section (periodic in v). ``with_parameters=True`` returns ``(surface, v)``.

    ``start`` / ``end``: how the loft leaves its first section and arrives at its last -- None
    (free), "normal" (normal to the planar section), a 3-D direction, or a BSplineSurface the
    section lies on, to leave tangentially (:mod:`.loft_tangent`) -- with the tangent's
    size scaled by ``magnitude``; ``S_v`` there is parallel to the direction for every u
    (:mod:`.loft_ends`: end-derivative interpolation, section 9.2.2, row by row). Each condition
    adds one control point across, so the v degree is at most ``len(curves) - 1`` plus their count."""
    from .compatible import as_3d, make_compatible

    if len(curves) < 2:
        raise PointCountError(f"curves: a loft needs at least 2 curves, got {len(curves)}")
    sections = [as_3d(c) for c in make_compatible(list(curves))]
    conditions = [c for c in (start, end) if c is not None and not (isinstance(c, str) and c == "free")]
    if closed and conditions:
        raise EndConditionError("start / end: a closed loft has no ends; leave the end conditions out")
    if conditions and not (np.isfinite(magnitude) and magnitude > 0):
        raise EndConditionError(f"magnitude: the end tangents' size factor must be positive, got {magnitude!r}")
    q = min(check_degree(degree), len(curves) - 1 + len(conditions))
    if conditions and q < 2:
        raise EndConditionError("degree: end conditions need degree 2 or more across the sections, got 1")
    if closed and len(curves) < 3:
        raise PointCountError(f"curves: a closed loft needs at least 3 sections, got {len(curves)}")
    pts = np.stack([c.control_points for c in sections], axis=1)
    weights = np.stack([c.weights for c in sections], axis=1)
    rational = any(c.is_rational for c in sections)
    v = _section_parameters(pts, parameterization, closed)
    homogeneous = np.concatenate([pts * weights[..., None], weights[..., None]], axis=2) if rational else pts
    if closed:
        net, v_knots = _closed_along(homogeneous, q, v)
    elif conditions:
        rows = [_end_rows(condition, which, sections[0 if which == "start" else -1], pts, weights, v, magnitude,
                          rational) for condition, which in ((start, "start"), (end, "end"))]
        net, v_knots = interpolate_with_ends(homogeneous, v, q, rows[0], rows[1])
    else:
        net, v_knots = interpolate_along(homogeneous, 1, q, v)
    first = sections[0]
    u_knots = None if first.knots_generated else first.knots
    mode = (first.mode, "closed" if closed else "clamped")
    if not rational:
        surface = BSplineSurface(net, (first.degree, q), knots=(u_knots, v_knots), mode=mode)
    else:
        w = net[..., 3]
        _check_lofted_weights(w, weights, q, any(len(c.control_points) != weights.shape[0] for c in curves))
        surface = BSplineSurface(net[..., :3] / w[..., None], (first.degree, q), knots=(u_knots, v_knots),
                                 weights=w, mode=mode)
    return (surface, v) if with_parameters else surface


def _check_lofted_weights(lofted: FloatArray, weights: FloatArray, q: int, refined: bool) -> None:
    """Refuse a rational loft whose weights, interpolated across the sections, are not all
    positive (interpolating homogeneous points can overshoot: sections with middle weights 3,
    0.3, 3 give -2.4), naming the sections and the control-point row, before any surface is
    built; degree 1 across interpolates linearly and always keeps positive weights."""
    bad = np.argwhere(~(np.isfinite(lofted) & (lofted > 0)))
    if bad.size == 0:
        return
    row = int(bad[0][0])
    across = ", ".join(f"{x:.6g}" for x in weights[row])
    which = " (of the sections made compatible)" if refined else ""
    raise WeightError(
        f"curves: the sections' weights at control point {row}{which} "
        f"({across} in sections 0..{weights.shape[1] - 1}) "
        f"vary too much to loft rationally at degree {q} across them: interpolating them gives the weight "
        f"{float(lofted[tuple(bad[0])]):.6g}, and weights must be > 0. Bring those sections' weights closer "
        "together, or loft with degree=1 across the sections (which keeps every weight positive)")


def _end_rows(condition: object, which: str, section: BSplineCurve, pts: FloatArray, weights: FloatArray,
              v: FloatArray, magnitude: float, rational: bool) -> FloatArray | None:
    """The rows' end derivatives for one end condition (None: free): a direction
    (:mod:`.loft_ends`) or tangency to a surface (:mod:`.loft_tangent`)."""
    from .loft_tangent import tangent_rows

    if isinstance(condition, BSplineSurface):
        return tangent_rows(condition, section, pts, weights, v, which, magnitude, rational)
    towards = pts[:, 1] - pts[:, 0] if which == "start" else pts[:, -1] - pts[:, -2]
    d = end_direction(condition, pts[:, 0 if which == "start" else -1], towards, which)
    return None if d is None else row_derivatives(pts, weights, v, d, which, magnitude, rational)
