"""Planar offset curves with their sampled error (the offset of a NURBS curve is not
a NURBS curve in general, so it is approximated; Piegl and Tiller, 'Computing offsets of NURBS
curves and surfaces', CAD 31, 1999, fit it by interpolation the same way).

The exact offset is ``O(u) = C(u) + d N(u)`` with ``N = n x T`` (the unit normal in the plane,
to the left of the direction of travel when seen from ``n``). It is interpolated by a cubic
through ``O`` at parameters on every span of the curve (so the parameterisation follows the
curve's), and the number of samples doubled until the largest distance between the fit and the
exact offset, measured between the nodes (8 points an interval), is within ``tolerance``: the
distance of ``fit(u)`` from the exact offset curve, to second order -- its component across
``O`` at ``O(u)`` plus ``kappa_O / 2`` times the square of its component along (a slide along the
offset is a change of parameter, not an error of shape). The error returned is that sampled
maximum: an estimate of the true maximum, not a bound on it.
Where ``d`` exceeds the radius of curvature on the offset side the exact offset has a cusp and
crosses itself: that is refused with :class:`OffsetSelfIntersectionError`.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import span_samples

from .errors import OffsetSelfIntersectionError, ToleranceError

FloatArray = NDArray[np.float64]
MAX_NODES = 20000


def _plane_normal(curve: BSplineCurve, normal: ArrayLike | None) -> FloatArray:
    if normal is not None:
        n = np.asarray(normal, float).ravel()
        if n.size != 3 or not np.linalg.norm(n) > 0:
            raise SplineError(f"normal: must be a non-zero 3-D vector, got {normal!r}")
        return n / np.linalg.norm(n)
    if curve.dimension == 2:
        return np.array([0.0, 0.0, 1.0])
    pts = curve.control_points - curve.control_points.mean(axis=0)
    # the 3 x 3 triangle of a QR has the points' singular values and directions: linear memory
    # (the full SVD of 10^6 points built a 10^6 x 10^6 U, 7.3 TiB)
    _, s, vt = np.linalg.svd(np.linalg.qr(pts, mode="r"))
    if s[-1] > 1e-9 * max(s[0], 1e-300):
        raise SplineError("curve: the curve is not planar; give the plane's normal, or offset a planar curve")
    return vt[-1]


def _exact(curve: BSplineCurve, u: FloatArray, n: FloatArray, distance: float,
           frame: bool = False) -> tuple[FloatArray, ...]:
    d = curve.derivatives(u, 2)
    d3 = d if d.shape[2] == 3 else np.concatenate([d, np.zeros(d.shape[:2] + (1,))], axis=2)
    speed = np.linalg.norm(d3[1], axis=1)
    normal = np.cross(n, d3[1]) / speed[:, None]
    kappa = (np.cross(d3[1], d3[2]) @ n) / speed ** 3          # signed: > 0 turning towards N
    points = (d3[0] + distance * normal)[:, : curve.dimension]
    if frame:
        return points, kappa, normal[:, : curve.dimension], (d3[1] / speed[:, None])[:, : curve.dimension]
    return points, kappa


def offset(curve: BSplineCurve, distance: float, normal: ArrayLike | None = None,
           tolerance: float = 1e-6) -> tuple[BSplineCurve, float]:
    """The planar offset of ``curve`` by ``distance`` (> 0 to the left) and its *sampled* error:
    the largest distance from the exact offset found at 8 points per interval between the nodes
    (see the module docstring). It is an estimate, not a bound: between the samples the true
    maximum was found up to 10 % above it (still within ``tolerance`` in every case measured).
    A clamped cubic on [0, 1]."""
    from core.construct.compatible import check_curve, clamped_form
    from core.construct.surface_fitting import interpolate_along

    if not (isinstance(distance, (int, float)) and np.isfinite(distance) and distance != 0):
        raise SplineError(f"distance: must be a finite non-zero number, got {distance!r}")
    if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be a finite number > 0, got {tolerance!r}")
    c = clamped_form(check_curve(curve, "curve"))
    knots = c.knots
    spans = int(np.count_nonzero(np.diff(knots[c.degree:knots.size - c.degree]) > 0))
    if 4 * spans + 1 > MAX_NODES:
        raise SplineError(f"curve: offset fits at least 4 nodes per span, at most {MAX_NODES} in all, so a curve "
                          f"of at most {(MAX_NODES - 1) // 4} spans; this one has {spans}")
    n = _plane_normal(c, normal)
    dense = span_samples(c.direction, 64 * (c.degree + 1))
    _, kappa = _exact(c, dense, n, float(distance))
    folding = kappa * distance
    if folding.max() >= 1.0 - 1e-12:
        k = int(np.argmax(folding))
        radius = 1.0 / abs(kappa[k])
        raise OffsetSelfIntersectionError(
            f"distance: {abs(distance):.6g} exceeds the radius of curvature {radius:.6g} at u = {dense[k]:.6g}; "
            f"the offset would cross itself there", radius, float(dense[k]))
    per_span = 4
    while True:
        u = span_samples(c.direction, per_span)
        points, _ = _exact(c, u, n, float(distance))
        net, knots = interpolate_along(points, 0, 3, u)
        fit = BSplineCurve(net, 3, knots=knots)
        check = span_samples(fit.direction, 8)
        exact, kappa_c, nrm, tan = _exact(c, check, n, float(distance), frame=True)
        diff = fit.evaluate(check) - exact
        across = np.abs(np.einsum("ij,ij->i", diff, nrm))
        along = np.einsum("ij,ij->i", diff, tan)
        error = float((across + 0.5 * along ** 2 * np.abs(kappa_c / (1 - kappa_c * distance))).max())
        if error <= tolerance:
            return fit, error
        if u.size * 2 > MAX_NODES:
            raise ToleranceError(f"tolerance: {u.size} nodes still miss the exact offset by {error:.3g}",
                                 error, tolerance)
        per_span *= 2
