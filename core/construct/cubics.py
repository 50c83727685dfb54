"""The classic cubic forms of the seed notes, each turned into an editable B-spline.

* :func:`natural_cubic` -- the C2 cubic spline through points with zero second derivative at
  both ends (one global system: every point moves the whole curve, the seed's non-local control);
* :func:`hermite` -- piecewise cubic with given points and tangents (C1, double knots);
* :func:`catmull_rom` -- Hermite with cardinal tangents ``tension (P_{i+1} - P_{i-1})``;
* :func:`cubic_through_four` -- seed 002's cubic through four points at u = 0, 1/3, 2/3, 1;
* :func:`composite_bezier` -- cubic (or degree-p) Bézier segments joined with C0, C1 or C2.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ControlPointError, PointCountError, SplineError
from core.geometry.basis import basis_functions
from core.geometry.bezier import bernstein
from core.geometry.curve import BSplineCurve
from core.geometry.knots import check_degree
from core.geometry.validation import check_points

from .fitting import check_data, data_parameters, solve_collocation

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]
CATMULL_ROM_ENDS = ("interior", "duplicate", "reflected")


def _params(points: FloatArray, params: ArrayLike | None) -> FloatArray:
    if params is None:
        return data_parameters(points, "chord_length")
    u = np.asarray(params, dtype=float)
    if u.shape != (points.shape[0],) or not np.all(np.isfinite(u)) or np.any(np.diff(u) <= 0):
        raise SplineError(f"params: must be {points.shape[0]} finite, strictly increasing numbers, "
                          f"got {np.asarray(params).tolist()!r}")
    return u


def natural_cubic(points: ArrayLike, params: ArrayLike | None = None) -> BSplineCurve:
    """The natural cubic spline through ``points`` at ``params`` (default chord length on
    [0, 1]): knots at the parameters, C'' = 0 at both ends; ``m + 2`` control points."""
    q = check_data(points)
    if q.shape[0] < 2:
        raise PointCountError(f"points: a natural cubic needs at least 2 points, got {q.shape[0]}")
    u = _params(q, params)
    knots = np.concatenate([np.full(3, u[0]), u, np.full(3, u[-1])])
    rows = basis_functions(knots, 3, u)
    ends = basis_functions(knots, 3, u[[0, -1]], derivative=2)
    matrix = sp.vstack([rows[:1], ends[:1], rows[1:-1], ends[1:], rows[-1:]])
    zero = np.zeros((1, q.shape[1]))
    rhs = np.vstack([q[:1], zero, q[1:-1], zero, q[-1:]])
    return BSplineCurve(solve_collocation(matrix, rhs), 3, knots=knots)


def hermite(points: ArrayLike, tangents: ArrayLike, params: ArrayLike | None = None) -> BSplineCurve:
    """The C1 piecewise cubic through ``points`` with derivative ``tangents[i]`` (with respect to
    the parameter) at ``params[i]``. Segment i is the Bézier ``P_i, P_i + h T_i / 3,
    P_{i+1} - h T_{i+1} / 3, P_{i+1}`` (h its parameter length); with double knots the joints
    are implied, so the B-spline keeps the two inner points of every segment and the ends."""
    q = check_data(points)
    tan = check_points(tangents, ndim=2, name="tangents", dims=(q.shape[1],))
    if tan.shape[0] != q.shape[0]:
        raise ControlPointError(f"tangents: need one per point ({q.shape[0]}), got {tan.shape[0]}")
    if q.shape[0] < 2:
        raise PointCountError(f"points: a Hermite curve needs at least 2 points, got {q.shape[0]}")
    u = _params(q, params)
    h = np.diff(u)[:, None]
    inner = np.stack([q[:-1] + h * tan[:-1] / 3, q[1:] - h * tan[1:] / 3], axis=1).reshape(-1, q.shape[1])
    ctrl = np.vstack([q[:1], inner, q[-1:]])
    knots = np.concatenate([[u[0]] * 4, np.repeat(u[1:-1], 2), [u[-1]] * 4])
    return BSplineCurve(ctrl, 3, knots=knots)


def catmull_rom(points: ArrayLike, tension: float = 0.5, ends: str = "interior") -> BSplineCurve:
    """Cardinal spline on uniform parameters: tangent ``tension (P_{i+1} - P_{i-1})`` per unit
    step (0.5 = Catmull-Rom). ``ends="interior"`` passes through ``points[1:-1]`` only;
    ``"duplicate"`` / ``"reflected"`` add a phantom ``P_{-1} = P_0`` / ``2 P_0 - P_1`` (and alike
    at the end) and pass through every point. The domain is [0, 1]."""
    q = check_data(points)
    if ends not in CATMULL_ROM_ENDS:
        raise SplineError(f"ends: must be one of {', '.join(CATMULL_ROM_ENDS)}, got {ends!r}")
    if not np.isfinite(tension):
        raise SplineError(f"tension: must be a finite number, got {tension!r}")
    need = 4 if ends == "interior" else 2
    if q.shape[0] < need:
        raise PointCountError(f"points: Catmull-Rom with ends={ends!r} needs at least {need} points, "
                              f"got {q.shape[0]}")
    if ends == "interior":
        extended = q
    else:
        before = q[0] if ends == "duplicate" else 2 * q[0] - q[1]
        after = q[-1] if ends == "duplicate" else 2 * q[-1] - q[-2]
        extended = np.vstack([before, q, after])
    through = extended[1:-1]
    steps = through.shape[0] - 1
    tangents = tension * (extended[2:] - extended[:-2]) * steps       # per unit of u in [0, 1]
    return hermite(through, tangents, np.linspace(0.0, 1.0, through.shape[0]))


def cubic_through_four(points: ArrayLike) -> BSplineCurve:
    """The cubic Bézier through four points at u = 0, 1/3, 2/3, 1 (seed 002): the control
    points solve ``B(u_k) P = Q_k`` with the Bernstein matrix."""
    q = check_points(points, ndim=2, name="points")
    if q.shape[0] != 4:
        raise PointCountError(f"points: need exactly 4 points, got {q.shape[0]}")
    matrix = bernstein(3, np.array([0.0, 1 / 3, 2 / 3, 1.0]))
    return BSplineCurve(np.linalg.solve(matrix, q), 3)


def composite_bezier(segments: ArrayLike, continuity: int = 0) -> BSplineCurve:
    """One B-spline from Bézier segments of degree p (``segments``: (k, p + 1, d)) on the
    parameter intervals [i, i + 1] / k of [0, 1], joined with ``continuity`` C0, C1 or C2.

    Each joint enforces the seed's conditions on the *following* segment: C0 moves its first
    point onto the previous end, C1 also sets its second point to ``2 P_p - P_{p-1}`` (equal
    first derivatives), C2 also its third to ``P_{p-2} + 4 (P_p - P_{p-1})`` (equal second
    derivatives; needs p >= 3 for C2, p >= 2 for C1). The joints then become knots of
    multiplicity ``p - continuity``: the curve is the piecewise Bézier with the knots removed
    where they are not needed (exact, A5.8)."""
    from core.ops import remove_knot

    shape: tuple[int, ...] = np.shape(segments)
    if len(shape) != 3 or shape[0] < 1:
        raise ControlPointError(f"segments: must have shape (k, p + 1, d), got {shape}")
    seg = np.array(check_points(np.reshape(segments, (-1, shape[2])), ndim=2, name="segments")).reshape(shape)
    k, p = shape[0], check_degree(shape[1] - 1, "segments (degree)")
    if continuity not in (0, 1, 2) or continuity > p - 1:
        raise SplineError(f"continuity: must be 0, 1 or 2 and below the degree {p}, got {continuity!r}")
    for i in range(1, k):
        prev, cur = seg[i - 1], seg[i]
        cur[0] = prev[-1]
        if continuity >= 1:
            cur[1] = 2 * prev[-1] - prev[-2]
        if continuity >= 2:
            cur[2] = prev[-3] + 4 * (prev[-1] - prev[-2])
    ctrl = np.vstack([seg[0]] + [s[1:] for s in seg[1:]])
    joints = np.arange(1, k) / k
    knots = np.concatenate([[0.0] * (p + 1), np.repeat(joints, p), [1.0] * (p + 1)])
    curve = BSplineCurve(ctrl, p, knots=knots)
    scale = max(1.0, float(np.abs(ctrl).max()))
    for joint in joints if continuity else ():
        curve, _ = remove_knot(curve, float(joint), continuity, tolerance=1e-9 * scale)
    return curve
