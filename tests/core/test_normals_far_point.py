"""Surface normals beside a control point with one coordinate of 1e16 (``../shared/repro/
design-1e16-*.json``: a unit quarter-tube with one corner moved to y = 1e16). Both partials are
then dominated by the same huge coordinate and nearly parallel in length, but their other
coordinates come from terms of size 1 and are accurate, so the normal is well defined: every
one of the 81 normals used to be NaN.

Reference: the exact normal, ``S_u x S_v`` of the rational Bezier patch in rational arithmetic
(fractions). Tolerance: the componentwise condition number of the cross product,
``| |S_u| x |S_v| | / |S_u x S_v|`` (exact), times the rounding of the partials'
``(p + 1)(q + 1)`` terms, ``8 (p + 1)(q + 1) eps``.
"""
from __future__ import annotations

from fractions import Fraction
from math import comb

import numpy as np

from core import BSplineSurface

EPS = np.finfo(float).eps
NET = [[[1.0, 0.0, 0.0], [1.0, 0.0, 2.0]], [[1.0, 1.0, 0.0], [1.0, 1.0, 2.0]], [[0.0, 1.0, 0.0], [0.0, 1e16, 2.0]]]
WEIGHTS = [[1.0, 1.0], [0.7071067811865476, 0.7071067811865476], [1.0, 1.0]]


def _bernstein(n: int, i: int, t: Fraction, order: int) -> Fraction:
    if order == 0:
        return comb(n, i) * t ** i * (1 - t) ** (n - i) if 0 <= i <= n else Fraction(0)
    return n * (_bernstein(n - 1, i - 1, t, order - 1) - _bernstein(n - 1, i, t, order - 1))


def exact_normal(u: Fraction, v: Fraction) -> tuple[np.ndarray, float]:
    def sums(ku: int, kv: int) -> list[Fraction]:
        out = [Fraction(0)] * 4
        for i in range(3):
            for j in range(2):
                b = _bernstein(2, i, u, ku) * _bernstein(1, j, v, kv)
                w = Fraction(WEIGHTS[i][j])
                for k in range(3):
                    out[k] += b * w * Fraction(NET[i][j][k])
                out[3] += b * w
        return out
    a, au, av = sums(0, 0), sums(1, 0), sums(0, 1)
    s = [x / a[3] for x in a[:3]]
    su = [(au[k] - au[3] * s[k]) / a[3] for k in range(3)]
    sv = [(av[k] - av[3] * s[k]) / a[3] for k in range(3)]
    n = [su[1] * sv[2] - su[2] * sv[1], su[2] * sv[0] - su[0] * sv[2], su[0] * sv[1] - su[1] * sv[0]]
    size = [abs(su[1] * sv[2]) + abs(su[2] * sv[1]), abs(su[2] * sv[0]) + abs(su[0] * sv[2]),
            abs(su[0] * sv[1]) + abs(su[1] * sv[0])]
    length = float(np.sqrt(float(sum(x * x for x in n) / max(abs(x) for x in n) ** 2))) * float(max(abs(x) for x in n))
    normal = np.array([float(x) for x in n]) / length
    condition = float(np.linalg.norm([float(x) for x in size])) / length
    return normal, condition


def test_normals_beside_a_1e16_control_point_are_the_exact_ones() -> None:
    surface = BSplineSurface(NET, (2, 1), weights=WEIGHTS)
    ts = [Fraction(k, 8) for k in range(9)]
    normals = surface.normals([float(t) for t in ts], [float(t) for t in ts])
    assert np.all(np.isfinite(normals))
    for a, u in enumerate(ts):
        for b, v in enumerate(ts):
            expected, condition = exact_normal(u, v)
            tol = 8 * 3 * 2 * EPS * max(condition, 1.0)
            assert np.linalg.norm(normals[a, b] - expected) <= tol, (u, v)
