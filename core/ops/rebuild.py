"""Rebuild (Rhino's Rebuild / RebuildSrf): a curve or surface remade with a chosen number of
control points and degree on uniform knots, by least squares on samples of the original, and
the deviation the change costs.

The original is sampled at parameters spread evenly over its domain (``SAMPLES_PER_SPAN`` per
span of the finer of the two knot vectors) and the new object is fitted at the *same*
parameters mapped onto [0, 1], so its parameterisation follows the old one (The NURBS Book
§9.4, A9.7's least squares, solved by QR: :func:`core.construct.fitting.least_squares`). An
open or clamped curve keeps its end points exactly (A9.7's fixed ends); a closed direction is
fitted periodic (the wrapped basis columns folded onto the user's points), so it stays closed.

The deviation is measured, not estimated: every sample of the original (and the midpoints
between them) is projected onto the new curve (:func:`core.ops.closest.closest_point_curve`),
and the largest distance is reported with the original's parameter there. For a surface it is
the largest distance between the original and the new one at the same parameters on a grid
twice as fine as the fit's, an upper bound of the distance from the original to the new surface.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.construct.fitting import least_squares
from core.errors import SplineError
from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.knots import MAX_DEGREE
from core.geometry.surface import BSplineSurface

from ..lazy import sparse as sp  # loaded with the first rebuild (the editor's first frame needs none)
from .closest import closest_point_curve

FloatArray = NDArray[np.float64]
SAMPLES_PER_SPAN = 12
MAX_POINTS = 1000


class RebuildError(SplineError):
    """A point count or degree that cannot be rebuilt to."""


@dataclass(frozen=True)
class Rebuilt:
    """The rebuilt geometry, its largest distance from the original, and where that is (the
    original's parameter: ``t`` for a curve, ``(u, v)`` for a surface)."""

    geometry: BSplineCurve | BSplineSurface
    deviation: float
    where: float | tuple[float, float]


def _check(count: object, degree: object, closed: bool, name: str) -> tuple[int, int]:
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)) or not 1 <= degree <= MAX_DEGREE:
        raise RebuildError(f"degree{name}: must be a whole number from 1 to {MAX_DEGREE}, got {degree!r}")
    least = int(degree) + (0 if closed else 1)
    if isinstance(count, bool) or not isinstance(count, (int, np.integer)) or not least <= count <= MAX_POINTS:
        raise RebuildError(f"points{name}: degree {degree} needs from {least} to {MAX_POINTS} control points"
                           f"{' on a closed curve' if closed else ''}, got {count!r}")
    return int(count), int(degree)


def _samples(direction: Direction, count: int) -> FloatArray:
    """Parameters of the original, evenly over its domain: enough for the new and old spans."""
    spans = max(int(np.unique(direction.knots[direction.degree:-direction.degree]).size) - 1, count)
    lo, hi = direction.domain
    m = SAMPLES_PER_SPAN * spans + 1
    return np.linspace(lo, hi, m)[:-1] if direction.mode == "closed" else np.linspace(lo, hi, m)


def _design(count: int, degree: int, closed: bool, u: FloatArray) -> tuple[Direction, FloatArray]:
    """The new direction (uniform knots on [0, 1]) and its basis matrix at ``u`` (dense, the
    wrapped columns of a closed direction folded onto the user's points)."""
    mode = "closed" if closed else "clamped"
    direction = Direction(count, degree, mode, None)
    basis = basis_functions(direction.knots, degree, u).toarray()
    if closed:
        folded = basis[:, :count].copy()
        folded[:, :degree] += basis[:, count:count + degree]
        basis = folded
    return direction, basis


def rebuild_curve(curve: BSplineCurve, count: int, degree: int) -> Rebuilt:
    """``curve`` with ``count`` control points of degree ``degree`` on uniform knots (closed
    stays closed, other modes become clamped with the same end points); see the module docstring."""
    closed = curve.mode == "closed"
    count, degree = _check(count, degree, closed, "")
    t = _samples(curve.direction, count)
    lo, hi = curve.domain
    u = (t - lo) / (hi - lo)
    data = curve.evaluate(t)
    direction, basis = _design(count, degree, closed, u)
    points = np.empty((count, data.shape[1]))
    if closed:
        points[:] = least_squares(sp.csr_matrix(basis), data)
    else:
        points[0], points[-1] = data[0], data[-1]
        rhs = data - np.outer(basis[:, 0], data[0]) - np.outer(basis[:, -1], data[-1])
        points[1:-1] = least_squares(sp.csr_matrix(basis[:, 1:-1]), rhs)
    new = BSplineCurve(points, degree, mode=direction.mode)
    deviation, where = curve_deviation(curve, new, t)
    return Rebuilt(new, deviation, where)


def curve_deviation(original: BSplineCurve, new: BSplineCurve, t: FloatArray) -> tuple[float, float]:
    """The largest distance from the original's points at ``t`` and between them to ``new``
    (closest points), and the original's parameter where it is. The distance to the point of
    ``new`` at the same parameter bounds each one from above, so the points are projected in the
    order of that bound until the bound falls below the largest distance found (the same answer
    as projecting them all, in a few projections)."""
    between = np.sort(np.concatenate([t, 0.5 * (t[1:] + t[:-1])]))
    lo, hi = original.domain
    points = original.evaluate(between)
    nlo, nhi = new.domain
    bound = np.linalg.norm(new.evaluate(nlo + (between - lo) / (hi - lo) * (nhi - nlo)) - points, axis=1)
    best, where = -1.0, float(between[0])
    for k in np.argsort(-bound):
        if bound[k] <= best:
            break
        distance = closest_point_curve(new, points[k])[2]
        if distance > best:
            best, where = float(distance), float(between[k])
    return max(best, 0.0), where


def rebuild_surface(surface: BSplineSurface, count: tuple[int, int], degree: tuple[int, int]) -> Rebuilt:
    """``surface`` with ``count`` = (nu, nv) control points of degrees ``degree`` = (p, q) on
    uniform knots, each direction closed if it was (else clamped); least squares on a grid of
    samples, separable: ``P = A_u^+ Q (A_v^+)^T`` for the same parameters in every row."""
    du, dv = surface.directions
    (nu, p), (nv, q) = (_check(count[0], degree[0], du.mode == "closed", " in u"),
                        _check(count[1], degree[1], dv.mode == "closed", " in v"))
    tu, tv = _samples(du, nu), _samples(dv, nv)
    grid = surface.evaluate(tu, tv)                                   # (mu, mv, 3)
    (u0, u1), (v0, v1) = surface.domain
    new_u, basis_u = _design(nu, p, du.mode == "closed", (tu - u0) / (u1 - u0))
    new_v, basis_v = _design(nv, q, dv.mode == "closed", (tv - v0) / (v1 - v0))
    mu, mv = grid.shape[:2]
    rows = least_squares(sp.csr_matrix(basis_u), grid.reshape(mu, -1)).reshape(nu, mv, 3)
    net = least_squares(sp.csr_matrix(basis_v), rows.transpose(1, 0, 2).reshape(mv, -1))
    net = net.reshape(nv, nu, 3).transpose(1, 0, 2)
    new = BSplineSurface(net, (p, q), mode=(new_u.mode, new_v.mode))
    check_u = np.linspace(u0, u1, 2 * len(tu) + 1)
    check_v = np.linspace(v0, v1, 2 * len(tv) + 1)
    old = surface.evaluate(check_u, check_v)
    fitted = new.evaluate((check_u - u0) / (u1 - u0), (check_v - v0) / (v1 - v0))
    distance = np.linalg.norm(old - fitted, axis=-1)
    i, j = np.unravel_index(int(np.argmax(distance)), distance.shape)
    return Rebuilt(new, float(distance[i, j]), (float(check_u[i]), float(check_v[j])))
