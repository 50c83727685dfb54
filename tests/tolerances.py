"""Tolerances derived from the numbers, for tests that run on any processor.

A float64 result differs between machines only where the order of its operations does: BLAS and
LAPACK kernels (matrix products, solves, SVDs), numpy's SIMD reductions (``sum``, ``mean``) and
its SIMD transcendental functions. Elementwise ``+ - * / sqrt`` are correctly rounded everywhere.
So a bound is a count of roundings times the unit roundoff times the size of what is rounded
(Higham, *Accuracy and Stability of Numerical Algorithms*, 3.1-3.5), never a constant that held on
one CPU. Every helper states the count it assumes.
"""
from __future__ import annotations

import numpy as np

EPS = float(np.finfo(float).eps)          # 2^-52: twice the unit roundoff u


def gamma(n: int) -> float:
    """Higham's ``gamma_n = n u / (1 - n u)``: the relative error bound of ``n`` roundings."""
    u = EPS / 2
    return n * u / (1 - n * u)


def dot_bound(n: int, scale: float) -> float:
    """A length-``n`` dot product or sum of terms no larger than ``scale`` in magnitude, in any
    order (any BLAS kernel, with or without FMA): ``gamma_n * n * scale``."""
    return gamma(n) * n * scale


def orthonormal_bound(dimension: int, normalisations: int = 2) -> float:
    """How far ``F @ F.T`` of a computed orthonormal frame may be from the identity: the product's
    own dot products (``dot_bound(dimension, 1)``) plus, for each of the frame's ``normalisations``
    (a cross product and a division by a norm, each a few roundings of unit vectors), ``gamma(4)``
    per entry, counted twice (both factors carry it)."""
    return dot_bound(dimension, 1.0) + 2 * normalisations * gamma(4 + dimension)


def mean_bound(n: int, scale: float) -> float:
    """The mean of ``n`` numbers no larger than ``scale``: the sum's rounding plus the division."""
    return (gamma(n) + gamma(1)) * scale
