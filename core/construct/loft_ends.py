"""End conditions of a loft: the surface leaves its first section and arrives at its last along
a chosen direction -- normal to the (planar) section, or a given vector -- as FreeCAD's and
Onshape's lofts offer.

Method: the loft interpolates corresponding control points across the sections (The NURBS
Book section 10.3). With end conditions each such row is interpolated with end derivatives
(section 9.2.2, eqs. 9.21-9.22: the derivative rows ``N'_i(v_0) = D_0`` / ``N'_i(v_end) = D_end``
added to the collocation system, one more control point per condition, knots averaged over
``v_0, v_0, v_1, ...``). Giving every row a derivative ``lambda_i d`` with one direction ``d``
makes ``S_v(u, v_0) = sum_i N_i(u) lambda_i d`` parallel to ``d`` for every ``u``, exactly. For
rational sections the homogeneous derivative is ``(lambda_i w_i d, 0)``: the weight's derivative
vanishes, so ``S_v = S^w_v / w`` is parallel to ``d`` too. ``lambda_i`` is the row's chord to
the next section over the parameter step, times ``magnitude`` (1: the plain interpolant's size).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.basis import basis_functions

from .fitting import averaged_knots, solve_collocation

if TYPE_CHECKING:
    import scipy.sparse as sp
else:
    from ..lazy import sparse as sp  # loaded on first use (start-up)

FloatArray = NDArray[np.float64]
ENDS = ("start", "end")


class EndConditionError(SplineError):
    """A loft end condition that cannot be met: a non-planar section asked to be left normally,
    a zero or non-finite direction, an unknown condition, or a closed loft (it has no ends)."""


def section_normal(points: FloatArray, name: str) -> FloatArray:
    """The unit normal of the plane a section's control points span (a planar B-spline lies in
    the plane of its control points); :class:`EndConditionError` when they span none."""
    rel = points - points.mean(axis=0)
    _, s, vt = np.linalg.svd(rel, full_matrices=True)
    scale = max(float(s[0]), 1e-300)
    if s.size < 2 or not s[1] > 1e-9 * scale:
        raise EndConditionError(f"{name}: the section is straight (or a point); it has no plane to be normal to. "
                                f"Give a direction instead")
    if s.size > 2 and s[2] > 1e-9 * scale:
        raise EndConditionError(f"{name}: the section is not planar (its control points leave their best plane "
                                f"by {s[2] / scale:.3g} of its size); give a direction instead of 'normal'")
    return vt[2]


def end_direction(condition: object, points: FloatArray, towards: FloatArray, name: str) -> FloatArray | None:
    """The unit direction of one end: None (free), "normal" (the section's plane normal, turned
    along ``towards``, the rows' chords into the loft) or a 3-vector (used as given)."""
    if condition is None or (isinstance(condition, str) and condition == "free"):
        return None
    if isinstance(condition, str):
        if condition != "normal":
            raise EndConditionError(f"{name}: must be None, 'free', 'normal' or a 3-D direction, got {condition!r}")
        n = section_normal(points, name)
        return -n if float(np.sum(towards @ n)) < 0 else n
    d = np.asarray(condition, dtype=float).ravel()
    if d.size == 2:
        d = np.append(d, 0.0)
    length = float(np.linalg.norm(d)) if d.size == 3 and np.all(np.isfinite(d)) else 0.0
    if not length > 0:
        raise EndConditionError(f"{name}: the direction must be a finite non-zero 3-D vector, got {condition!r}")
    return d / length


def row_derivatives(pts: FloatArray, weights: FloatArray, v: FloatArray, direction: FloatArray, end: str,
                    magnitude: float, rational: bool) -> FloatArray:
    """Every row's end derivative ``lambda_i d`` (homogeneous ``(lambda_i w_i d, 0)`` when
    rational), ``lambda_i = magnitude * |chord_i| / dv`` with the row's chord to the next section."""
    k = (0, 1) if end == "start" else (-1, -2)
    chord = np.linalg.norm(pts[:, k[1]] - pts[:, k[0]], axis=1)
    lam = magnitude * chord / abs(v[k[1]] - v[k[0]])
    if not np.any(lam > 0):
        raise EndConditionError(f"{end}: the first two sections coincide; the end has no length to give a tangent")
    lam = np.where(lam > 0, lam, lam.max())         # a shared point (a pole) still leaves along d
    d = lam[:, None] * direction[None, :]
    if not rational:
        return d
    return np.concatenate([d * weights[:, k[0], None], np.zeros((d.shape[0], 1))], axis=1)


def interpolate_with_ends(values: FloatArray, v: FloatArray, degree: int, start: FloatArray | None,
                          end: FloatArray | None) -> tuple[FloatArray, FloatArray]:
    """Control values (rows, m + e, dim) and knots of the clamped interpolants of every row of
    ``values`` (rows, m, dim) through the columns at ``v``, with the first derivative ``start``
    (rows, dim) at ``v_0`` and/or ``end`` at ``v_end`` (P&T section 9.2.2, one LU for all rows)."""
    m = v.size
    count = m + (start is not None) + (end is not None)
    knots = averaged_knots(v, degree, count) if count != m + 1 else _one_end_knots(v, degree, start is not None)
    rows = basis_functions(knots, degree, v)
    ends = basis_functions(knots, degree, v[[0, -1]], derivative=1)
    blocks, rhs = [rows[:1]], [values[:, :1]]
    if start is not None:
        blocks.append(ends[:1])
        rhs.append(start[:, None])
    blocks.append(rows[1:-1])
    rhs.append(values[:, 1:-1])
    if end is not None:
        blocks.append(ends[1:])
        rhs.append(end[:, None])
    blocks.append(rows[-1:])
    rhs.append(values[:, -1:])
    columns = np.concatenate(rhs, axis=1)                       # (rows, count, dim)
    flat = np.moveaxis(columns, 1, 0).reshape(count, -1)
    solved = solve_collocation(sp.vstack(blocks).tocsr(), flat)
    return np.moveaxis(solved.reshape(count, values.shape[0], values.shape[2]), 0, 1), knots


def _one_end_knots(v: FloatArray, degree: int, at_start: bool) -> FloatArray:
    """Knots for one end condition (m + 1 control points): averaged (eq. 9.8) over the
    parameters with the constrained end's parameter counted twice, as eq. 9.22 does for two."""
    doubled = np.concatenate([[v[0]], v]) if at_start else np.concatenate([v, [v[-1]]])
    return averaged_knots(doubled, degree, doubled.size)
