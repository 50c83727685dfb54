"""What the "curve through points" tool fits and how (no Qt): the user's settings and the fit
of the data points under them — interpolation (The NURBS Book A9.1, periodic when closed) or
least-squares approximation with N control points (A9.7), both from :mod:`core.construct.fitting`."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core import BSplineCurve
from core.construct.fitting import approximate, interpolate

MAX_DEGREE = 10


@dataclass(frozen=True)
class FitSettings:
    """The user's choice; ``n_control=None`` interpolates. A degree or a control-point count the
    data cannot carry yet (too few points) is lowered to what they can, not forgotten."""
    degree: int = 3
    parameterization: str = "chord_length"
    closed: bool = False
    n_control: int | None = None


@dataclass(frozen=True)
class Fit:
    curve: BSplineCurve
    max_residual: float | None      # None for an interpolant (it passes through every point)


def usable_degree(settings: FitSettings, count: int) -> int:
    """The requested degree, at most ``count - 1`` (and at least 1)."""
    return max(1, min(settings.degree, MAX_DEGREE, count - 1))


def usable_control_count(settings: FitSettings, count: int) -> int | None:
    if settings.n_control is None:
        return None
    return int(np.clip(settings.n_control, usable_degree(settings, count) + 1, count))


def data_for_curve(points: np.ndarray) -> np.ndarray:
    """Points all in z = 0 make a 2-D curve (it then stays in its plane when dragged)."""
    if points.shape[1] == 3 and not np.any(points[:, 2]):
        return points[:, :2]
    return points


def fit_points(points: np.ndarray, settings: FitSettings) -> Fit:
    """The curve of ``settings`` for the (m >= 2) points; raises the core's ``SplineError``
    (repeated consecutive points, a singular system) unchanged. Approximation is open: a
    closed request applies to interpolation only."""
    data = data_for_curve(np.asarray(points, dtype=float))
    count = data.shape[0]
    degree = usable_degree(settings, count)
    n_control = usable_control_count(settings, count)
    if n_control is not None and n_control < count:     # as many control points as data: interpolation
        curve, residual = approximate(data, n_control, degree, settings.parameterization)
        return Fit(curve, residual)
    return Fit(interpolate(data, degree, settings.parameterization, settings.closed), None)
