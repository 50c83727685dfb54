"""The trim loops in 3-D: each pcurve ``c(t)`` carried onto the surface as ``S(c(t))``.

:func:`loop_edges` gives the sampled edges (what the scene draws and closest points start
from); :func:`edge_curve` a 3-D B-spline within a tolerance of one edge (Duplicate Edge,
Project onto Surface): a cubic interpolant (A9.1) of points of ``S(c(t))``, the sample count
doubled until the curve is within the tolerance of the edge at the midpoints of all samples.
(The exact composition is a NURBS of degree ``q (p_u + p_v)``; a cubic within a tolerance is
what Rhino's DupEdge hands back for such edges too.)
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve

from .model import TrimLoop, TrimmedSurface
from .pointwise import point_derivatives
from .sampling import curve_parameters

FloatArray = NDArray[np.float64]
MAX_DOUBLINGS = 12


@dataclass(frozen=True)
class Edge:
    """One pcurve's edge sampled: loop index (0 the outer), curve index, (u, v) and 3-D points."""

    loop: int
    curve: int
    uv: FloatArray
    points: FloatArray


def on_surface(trimmed: TrimmedSurface, uv: FloatArray) -> FloatArray:
    """``S(u, v)`` at (K, 2) pairs."""
    return point_derivatives(trimmed.surface, uv[:, 0], uv[:, 1])[0]


def loop_edges(trimmed: TrimmedSurface, tolerance: float | None = None, samples: int | None = None) -> list[Edge]:
    """Every edge of every loop, sampled within ``tolerance`` in (u, v) (default: 1e-4 of the
    domain) or at ``samples`` even parameters per pcurve."""
    tol = 1e-4 * trimmed.domain_size if tolerance is None else tolerance
    edges = []
    for i, loop in enumerate(trimmed.loops):
        for k, curve in enumerate(loop.curves):
            t = np.linspace(*curve.domain, samples) if samples else curve_parameters(curve, tol)
            uv = curve.evaluate(t)
            edges.append(Edge(i, k, uv, on_surface(trimmed, uv)))
    return edges


def _loop(trimmed: TrimmedSurface, index: int) -> TrimLoop:
    if not 0 <= index < len(trimmed.loops):
        raise SplineError(f"loop: no loop {index}; the surface has {len(trimmed.loops)} (0 the outer)")
    return trimmed.loops[index]


def edge_curve(trimmed: TrimmedSurface, loop: int, curve: int, tolerance: float) -> BSplineCurve:
    """A 3-D cubic within ``tolerance`` of the edge ``S(c(t))`` of one pcurve."""
    pcurves = _loop(trimmed, loop).curves
    if not 0 <= curve < len(pcurves):
        raise SplineError(f"curve: loop {loop} has {len(pcurves)} curves, got {curve}")
    return pcurve_on_surface(trimmed, pcurves[curve], tolerance)


def pcurve_on_surface(trimmed: TrimmedSurface, pcurve: BSplineCurve, tolerance: float) -> BSplineCurve:
    """A 3-D cubic within ``tolerance`` of ``S(pcurve(t))`` (Curve > Project onto Surface's 3-D curve)."""
    if not (np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be finite and > 0, got {tolerance}")
    from core.construct.fitting import interpolate  # scipy's solvers: loaded when first used

    lo, hi = pcurve.domain
    count = 4 * max(pcurve.stored_count, 4)
    for _ in range(MAX_DOUBLINGS):
        t = np.linspace(lo, hi, count + 1)
        points = on_surface(trimmed, pcurve.evaluate(t))
        fit = interpolate(points, degree=min(3, count))
        u = _fit_params(points)
        mid_t, mid_u = 0.5 * (t[:-1] + t[1:]), 0.5 * (u[:-1] + u[1:])
        exact = on_surface(trimmed, pcurve.evaluate(mid_t))
        deviation = float(np.max(np.linalg.norm(fit.evaluate(mid_u) - exact, axis=1)))
        if deviation <= tolerance:
            return fit
        count *= 2
    raise SplineError(f"tolerance: the edge could not be fitted within {tolerance:g} "
                      f"({deviation:.3g} with {count // 2} spans)")


def _fit_params(points: FloatArray) -> FloatArray:
    """The chord-length parameters :func:`interpolate` gives the points (A9.1, eq. 9.5)."""
    chords = np.linalg.norm(np.diff(points, axis=0), axis=1)
    total = chords.sum()
    return np.concatenate([[0.0], np.cumsum(chords) / total]) if total > 0 else np.linspace(0, 1, points.shape[0])


def loop_curves(trimmed: TrimmedSurface, loop: int, tolerance: float) -> list[BSplineCurve]:
    """Duplicate Edge of a whole loop: one 3-D curve per pcurve, each within ``tolerance``."""
    return [pcurve_on_surface(trimmed, c, tolerance) for c in _loop(trimmed, loop).curves]
