"""The blending matrix of a uniform cubic B-spline span (seed 001, "B-spline basis matrix").

On a span [t_i, t_{i+1}) whose six knots t_{i-2} .. t_{i+3} are equally spaced, the four basis
functions that do not vanish are, in the local parameter u = (t - t_i) / (t_{i+1} - t_i),

    [N_{i-3}, N_{i-2}, N_{i-1}, N_i](u) = [u^3, u^2, u, 1] · M / 6,
    M = [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 0, 3, 0], [1, 4, 1, 0]],

so C(t) = [u^3 u^2 u 1] · M / 6 · [P_{i-3} .. P_i]^T (for a rational curve, of the homogeneous
points (w P, w), then divided by the weight). On any other span the matrix does not apply.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.geometry.curve import BSplineCurve

FloatArray = NDArray[np.float64]

UNIFORM_CUBIC_MATRIX: FloatArray = np.array([[-1.0, 3.0, -3.0, 1.0],
                                             [3.0, -6.0, 3.0, 0.0],
                                             [-3.0, 0.0, 3.0, 0.0],
                                             [1.0, 4.0, 1.0, 0.0]])
UNIFORM_CUBIC_MATRIX.flags.writeable = False


@dataclass(frozen=True, eq=False)       # arrays inside: no element-wise ==
class UniformCubicSpan:
    """One span's blending: its knot index ``span``, local parameter ``u``, the monomials
    [u^3, u^2, u, 1], the four blending values (the basis functions there), the stored indices
    of the four control points they weight and the point C(t) they blend."""

    span: int
    u: float
    monomials: FloatArray
    blending: FloatArray
    point_indices: NDArray[np.intp]
    point: FloatArray


def is_uniform_cubic_span(knots: FloatArray, span: int) -> bool:
    """Whether the knots t_{span-2} .. t_{span+3} exist and are equally spaced (and increasing)."""
    if span < 2 or span + 3 >= knots.size:
        return False
    gaps = np.diff(knots[span - 2: span + 4])
    return bool(gaps[0] > 0 and np.allclose(gaps, gaps[0], rtol=1e-12, atol=0.0))


def uniform_cubic_span(curve: BSplineCurve, t: float) -> UniformCubicSpan | None:
    """The blending of the span holding ``t``, or None when the curve is not cubic or that span
    is not uniform (clamped ends are not: their knots repeat)."""
    if curve.degree != 3:
        return None
    u_param = curve.parameters([t])
    span = int(curve.direction.spans(u_param)[0])
    knots = curve.knots
    if not is_uniform_cubic_span(knots, span):
        return None
    u = float((u_param[0] - knots[span]) / (knots[span + 1] - knots[span]))
    monomials = np.array([u**3, u**2, u, 1.0])
    blending = monomials @ UNIFORM_CUBIC_MATRIX / 6.0
    indices = np.arange(span - 3, span + 1)
    homogeneous = curve.homogeneous_points()[indices]
    blended = blending @ homogeneous
    return UniformCubicSpan(span, u, monomials, blending, indices, blended[:-1] / blended[-1])
