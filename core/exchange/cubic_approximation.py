"""Piecewise cubic Bézier approximation of any curve (higher degree, rational) to a tolerance.

Each piece is the cubic Hermite interpolant of the curve on a parameter interval ``[a, b]``:
end points ``C(a), C(b)`` and end tangents ``C'(a), C'(b)`` (exact for NURBS, Algorithm A4.2),
so consecutive pieces join with the curve's own tangent (G1, C1 in the curve's parameter).
A piece is accepted when, at ``CHECKS`` parameters inside it, the distance between the curve and
the cubic at the same parameter is within the tolerance: the parametric distance is an upper
bound of the geometric one there. Rejected pieces are halved; all pieces of a round are
evaluated at once.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import breakpoint_parameters

FloatArray = NDArray[np.float64]
CHECKS = 17
MAX_ROUNDS = 40


class ApproximationError(SplineError):
    """The tolerance cannot be reached (too small for the curve's floating-point size)."""


def hermite_beziers(curve: BSplineCurve, a: FloatArray, b: FloatArray) -> FloatArray:
    """Cubic Bézier control points (k, 4, d) of the Hermite interpolants on ``[a_k, b_k]``."""
    ders = curve.derivatives(np.concatenate([a, b]), 1)
    k = a.size
    p0, p3 = ders[0, :k], ders[0, k:]
    scale = ((b - a) / 3.0)[:, None]
    return np.stack([p0, p0 + scale * ders[1, :k], p3 - scale * ders[1, k:], p3], axis=1)


def cubic_points(beziers: FloatArray, s: FloatArray) -> FloatArray:
    """Points (k, m, d) of each cubic at the local parameters ``s`` in [0, 1] (Bernstein form)."""
    t = s[:, None]
    basis = np.concatenate([(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t ** 2 * (1 - t), t ** 3], axis=1)
    return np.einsum("mj,kjd->kmd", basis, beziers)


def piece_errors(curve: BSplineCurve, beziers: FloatArray, a: FloatArray, b: FloatArray) -> FloatArray:
    s = np.linspace(0.0, 1.0, CHECKS + 2)[1:-1]
    params = (a[:, None] + s[None, :] * (b - a)[:, None]).ravel()
    exact = curve.evaluate(params).reshape(a.size, s.size, -1)
    return np.sqrt(((exact - cubic_points(beziers, s)) ** 2).sum(axis=2)).max(axis=1)


def approximate_by_cubics(curve: BSplineCurve, tolerance: float) -> tuple[FloatArray, float]:
    """Cubic Béziers (k, 4, d) in parameter order following ``curve`` within ``tolerance``, and
    the largest deviation measured. Pieces never cross a knot, where the curve may have a corner."""
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be finite and > 0, got {tolerance!r}")
    breaks = breakpoint_parameters(curve.direction)
    a, b = breaks[:-1], breaks[1:]
    done_a: list[FloatArray] = []
    done_z: list[FloatArray] = []
    worst = 0.0
    for _ in range(MAX_ROUNDS):
        beziers = hermite_beziers(curve, a, b)
        errors = piece_errors(curve, beziers, a, b)
        ok = errors <= tolerance
        done_a.append(a[ok])
        done_z.append(beziers[ok])
        worst = max(worst, float(errors[ok].max(initial=0.0)))
        if ok.all():
            break
        mid = 0.5 * (a[~ok] + b[~ok])
        a, b = np.concatenate([a[~ok], mid]), np.concatenate([mid, b[~ok]])
    else:
        raise ApproximationError(f"tolerance: {tolerance:g} not reached in {MAX_ROUNDS} halvings")
    starts = np.concatenate(done_a)
    order = np.argsort(starts, kind="stable")
    return np.concatenate(done_z)[order], worst
