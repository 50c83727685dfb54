"""A curve's tube radii (``CurveDisplay.radii``): resampled for a new point count, blended along
the curve by its own basis functions."""
from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from core.geometry.curve import BSplineCurve

if TYPE_CHECKING:
    from .model import CurveObject


def resample_radii(radii: tuple[float, ...], count: int) -> tuple[float, ...]:
    """Radii for a new point count, interpolated along the old ones."""
    old = np.asarray(radii, float)
    return tuple(np.interp(np.linspace(0, 1, count), np.linspace(0, 1, old.size), old).tolist())


def tube_radii(obj: "CurveObject", params: np.ndarray) -> np.ndarray:
    """Tube radius at each parameter: the per-point radii blended by the curve's own (rational)
    basis functions, or the constant radius."""
    if obj.display.radii is None:
        return np.full(np.asarray(params).shape[0], obj.display.tube_radius)
    c = obj.curve
    carrier = BSplineCurve(np.column_stack([obj.display.radii, np.zeros(len(obj.display.radii))]),
                           c.degree, knots=None if c.knots_generated else c.knots,
                           weights=c.weights, mode=c.mode)
    return carrier.evaluate(params)[:, 0]
