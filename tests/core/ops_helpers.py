"""Shared checks for the operation tests: the same shape sampled densely, scaled tolerances."""
from __future__ import annotations

import numpy as np

from core import BSplineCurve, BSplineSurface


def scale_of(geometry: BSplineCurve | BSplineSurface) -> float:
    points = geometry.control_points if isinstance(geometry, BSplineCurve) else geometry.control_net
    return max(1.0, float(np.abs(points).max()))


def dense(low: float, high: float, count: int = 2001) -> np.ndarray:
    return np.linspace(low, high, count)


def assert_same_curve(a: BSplineCurve, b: BSplineCurve, rtol: float = 1e-12,
                      domain: tuple[float, float] | None = None) -> None:
    """``a`` and ``b`` agree on ``domain`` (default ``a``'s) within ``rtol`` times the size."""
    u = dense(*(domain or a.domain))
    np.testing.assert_allclose(b.evaluate(u), a.evaluate(u), rtol=0, atol=rtol * scale_of(a))


def assert_same_surface(a: BSplineSurface, b: BSplineSurface, rtol: float = 1e-12) -> None:
    (u0, u1), (v0, v1) = a.domain
    u, v = dense(u0, u1, 97), dense(v0, v1, 89)
    np.testing.assert_allclose(b.evaluate(u, v), a.evaluate(u, v), rtol=0, atol=rtol * scale_of(a))


def interior_value(curve: BSplineCurve, where: float) -> float:
    low, high = curve.domain
    return low + where * (high - low)
