"""A short demonstration of the spline engine (``python -m core.demo``).

Prints points of the seeds' examples: the clamped cubic through seven control points and the
same points with weight 5 on the middle one, and checks the exact rational circle.
"""
from __future__ import annotations

import numpy as np

from core.analysis.differential import curvature
from core.geometry.curve import BSplineCurve

SEVEN = [[0, 0], [1, 2], [2, -1], [3, 2], [4, -1], [5, 2], [6, 0]]


def circle() -> BSplineCurve:
    """Unit circle as a rational quadratic with nine control points (weights 1, sqrt(2)/2)."""
    pts = [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]]
    w = [1, np.sqrt(0.5)] * 4 + [1]
    knots = [0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1]
    return BSplineCurve(pts, 2, knots=knots, weights=w)


def main() -> None:
    params = np.linspace(0, 1, 7)
    plain = BSplineCurve(SEVEN, degree=3)
    heavy = plain.with_weights([1, 1, 1, 5, 1, 1, 1])
    print("Cubic B-spline through seven control points (clamped, knots", plain.knots.tolist(), ")")
    for u, a, b in zip(params, plain.evaluate(params), heavy.evaluate(params)):
        print(f"  u={u:.3f}  C(u)=({a[0]:+.4f}, {a[1]:+.4f})   weight-5 middle: ({b[0]:+.4f}, {b[1]:+.4f})")
    c = circle()
    u = np.linspace(0, 1, 10001)
    radius = np.linalg.norm(c.evaluate(u), axis=1)
    print(f"Rational quadratic circle: max |r - 1| = {np.abs(radius - 1).max():.2e}, "
          f"curvature in [{curvature(c, u).min():.12f}, {curvature(c, u).max():.12f}]")


if __name__ == "__main__":
    main()
