"""Exact NURBS reference for the precision tests: homogeneous de Boor in rational arithmetic.

Every float is converted to a :class:`fractions.Fraction` (exactly), the homogeneous curve and its
derivatives are evaluated by the de Boor triangle (seed 001, The NURBS Book A3.1) on the
differenced control points of each derivative (A3.2's ``Q_i = p (P_{i+1} - P_i) / (t_{i+p+1} -
t_{i+1})``), and the quotient rule (A4.2) is applied exactly. Only the final result is rounded, so
it is correct to the last bit and independent of the engine under test. Slow: a few parameters.
"""
from __future__ import annotations

from bisect import bisect_right
from fractions import Fraction
from math import comb

import numpy as np

Vector = list[Fraction]


def _span(knots: list[Fraction], p: int, n: int, u: Fraction) -> int:
    """Right limit at interior knots, the last non-empty span at the domain end."""
    if u >= knots[n]:
        return max(i for i in range(p, n) if knots[i] < knots[i + 1])
    return bisect_right(knots, u) - 1


def _de_boor(knots: list[Fraction], points: list[Vector], p: int, u: Fraction) -> Vector:
    k = _span(knots, p, len(points), u)
    d = [list(points[j + k - p]) for j in range(p + 1)]
    for r in range(1, p + 1):
        for j in range(p, r - 1, -1):
            i = j + k - p
            alpha = (u - knots[i]) / (knots[i + p + 1 - r] - knots[i])
            d[j] = [(1 - alpha) * a + alpha * b for a, b in zip(d[j - 1], d[j])]
    return d[p]


def _differentiate(knots: list[Fraction], points: list[Vector], p: int) -> list[Vector]:
    out = []
    for i in range(len(points) - 1):
        gap = knots[i + p + 1] - knots[i + 1]
        factor = p / gap if gap else Fraction(0)
        out.append([factor * (b - a) for a, b in zip(points[i], points[i + 1])])
    return out


def exact_derivatives(control_points: np.ndarray, weights: np.ndarray, knots: np.ndarray,
                      degree: int, params: np.ndarray, order: int) -> np.ndarray:
    """``(order+1, m, d)`` derivatives of the NURBS curve, correctly rounded."""
    t = [Fraction(float(x)) for x in knots]
    homogeneous = [[Fraction(float(x)) * Fraction(float(w)) for x in row] + [Fraction(float(w))]
                   for row, w in zip(control_points, weights)]
    levels = [(t, homogeneous, degree)]
    for _ in range(order):
        kt, pts, p = levels[-1]
        levels.append((kt[1:-1], _differentiate(kt, pts, p) if p > 0 else [], p - 1))
    dim = control_points.shape[1]
    out = np.empty((order + 1, len(params), dim))
    for m, u in enumerate(params):
        uf = Fraction(float(u))
        raw = [_de_boor(kt, pts, p, uf) if p >= 0 and pts else [Fraction(0)] * (dim + 1)
               for kt, pts, p in levels]
        values: list[Vector] = []
        for k in range(order + 1):
            a = list(raw[k][:dim])
            for i in range(1, k + 1):
                a = [x - comb(k, i) * raw[i][dim] * c for x, c in zip(a, values[k - i])]
            values.append([x / raw[0][dim] for x in a])
            out[k, m] = [float(x) for x in values[k]]
    return out
