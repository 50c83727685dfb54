"""Tessellation density from a chordal tolerance, for mesh export of surfaces and tubes.

The chord of a parameter segment of length ``h`` deviates from the curve by at most
``max|C''| h^2 / 8``, so a span of width ``w`` needs ``ceil(w sqrt(max|C''| / (8 tol)))``
segments. A surface takes this per direction with the largest ``|S_uu|`` (``|S_vv|``) over a
probe grid of the span row (column); the mixed term is ignored, as for the display sampling.
A circle of radius ``r`` (the cross-section of a tube) needs ``pi / acos(1 - tol / r)`` sides.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.direction import Direction
from core.geometry.sampling import breakpoint_parameters, span_samples
from core.geometry.surface import BSplineSurface

FloatArray = NDArray[np.float64]
PROBES_PER_SPAN = 8


def check_tolerance(tolerance: float) -> float:
    if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be finite and > 0, got {tolerance!r}")
    return float(tolerance)


def parameters_for(direction: Direction, second: FloatArray, tolerance: float, max_per_span: int) -> FloatArray:
    """Sorted parameters of one direction given ``|second derivative|`` at its probe samples."""
    breaks = breakpoint_parameters(direction)
    # both ends of each span count: the largest |C''| is often at a knot or the domain's end
    starts = np.arange(0, second.size - 1, PROBES_PER_SPAN)
    per_span = np.maximum(np.maximum.reduceat(second[:-1], starts), second[starts + PROBES_PER_SPAN])
    widths = np.diff(breaks)
    counts = np.clip(np.ceil(widths * np.sqrt(per_span / (8.0 * tolerance))), 1, max_per_span).astype(int)
    pieces = [b + np.arange(c) / c * w for b, c, w in zip(breaks[:-1], counts, widths)]
    return np.append(np.concatenate(pieces), breaks[-1])


def surface_parameters(surface: BSplineSurface, tolerance: float, max_per_span: int = 256
                       ) -> tuple[FloatArray, FloatArray]:
    """(u, v) sample parameters whose grid of flat quads is within ``tolerance`` of the surface."""
    tol = check_tolerance(tolerance)
    du, dv = surface.directions
    pu, pv = span_samples(du, PROBES_PER_SPAN), span_samples(dv, PROBES_PER_SPAN)
    ders = surface.derivatives(pu, pv, 2)
    suu = np.linalg.norm(ders[2, 0], axis=-1).max(axis=1)
    svv = np.linalg.norm(ders[0, 2], axis=-1).max(axis=0)
    return parameters_for(du, suu, tol, max_per_span), parameters_for(dv, svv, tol, max_per_span)


def circle_sides(radius: float, tolerance: float, low: int = 8, high: int = 256) -> int:
    """Sides of a regular polygon inscribed in a circle of ``radius`` within ``tolerance``."""
    tol = check_tolerance(tolerance)
    if tol >= radius:
        return low
    return int(np.clip(np.ceil(np.pi / np.arccos(1.0 - tol / radius)), low, high))
