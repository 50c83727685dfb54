"""Curves through points: global interpolation (The NURBS Book A9.1).

Chord-length parameters (eq. 9.5) and knots by averaging (eq. 9.8) give a clamped curve of
degree p through every data point; the banded system is solved with scipy's sparse LU.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike

from .basis import basis_functions
from .curve import BSplineCurve
from .errors import PointCountError
from .knots import check_degree
from .validation import check_points


def chord_length_parameters(points: np.ndarray) -> np.ndarray:
    """Parameters in [0, 1] proportional to the accumulated chord length (uniform if all equal)."""
    steps = np.linalg.norm(np.diff(points, axis=0), axis=1)
    total = steps.sum()
    if total == 0:
        return np.linspace(0, 1, points.shape[0])
    return np.concatenate([[0.0], np.cumsum(steps) / total])


def interpolate(points: ArrayLike, degree: int = 3) -> BSplineCurve:
    """Clamped B-spline of ``degree`` through ``points`` (n >= degree + 1), Algorithm A9.1."""
    q = check_points(points, ndim=2, name="points")
    p = check_degree(degree)
    n = q.shape[0]
    if n < p + 1:
        raise PointCountError(f"points: degree {p} interpolation needs at least {p + 1} points, got {n}")
    u = chord_length_parameters(q)
    inner = np.array([u[j: j + p].mean() for j in range(1, n - p)])
    knots = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    matrix = basis_functions(knots, p, u).tocsc()
    ctrl = spla.splu(matrix).solve(np.ascontiguousarray(q))
    return BSplineCurve(ctrl, p, knots=knots)
