"""Surfaces from curves, exact (The NURBS Book chapters 8 and 10): extrusion (section 8.3, the
general cylinder), the ruled surface between two curves (section 8.4), the surface of
revolution (section 8.5, Algorithm A8.1). The loft (skinning, section 10.3) lives in
:mod:`core.construct.surface_fitting`, the sweep in :mod:`.surfaces_sweep`, Coons and Gordon
surfaces in :mod:`.surfaces_network`.

Conventions: u runs along the given curve(s); v is the new direction on [0, 1].
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import ControlPointError, ParameterError
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import span_samples
from core.geometry.surface import BSplineSurface
from core.ops.errors import AxisCrossingError

from .compatible import as_3d, check_curve, make_compatible

FloatArray = NDArray[np.float64]


def _vector(value: ArrayLike, name: str) -> FloatArray:
    v = np.asarray(value, dtype=float).ravel()
    if v.size == 2:
        v = np.append(v, 0.0)
    if v.size != 3 or not np.all(np.isfinite(v)):
        raise ControlPointError(f"{name}: must be a finite 3-D vector, got {value!r}")
    return v


def _surface(net: FloatArray, weights: FloatArray, degree: tuple[int, int], curve: BSplineCurve,
             v_knots: ArrayLike | None) -> BSplineSurface:
    rational = bool(np.any(weights != weights.flat[0]))
    u_knots = None if curve.knots_generated else curve.knots
    return BSplineSurface(net, degree, knots=(u_knots, v_knots), weights=weights if rational else None,
                          mode=(curve.mode, "clamped"))


def extrude(curve: BSplineCurve, vector: ArrayLike) -> BSplineSurface:
    """The general cylinder ``S(u, v) = C(u) + v W`` (section 8.3): degree 1 in v, exact."""
    w = _vector(vector, "vector")
    if not np.linalg.norm(w) > 0:
        raise ControlPointError("vector: the extrusion vector must not be zero")
    c = as_3d(check_curve(curve, "curve"))
    net = np.stack([c.control_points, c.control_points + w], axis=1)
    weights = np.stack([c.weights, c.weights], axis=1)
    return _surface(net, weights, (c.degree, 1), c, None)


def ruled(curve_a: BSplineCurve, curve_b: BSplineCurve) -> BSplineSurface:
    """The ruled surface ``S(u, v) = (1 - v) C_a(u) + v C_b(u)`` (section 8.4; homogeneous when
    rational): the curves are made compatible (degree elevation, then knot merging; exact), so
    ``S(u, 0)`` is ``curve_a`` and ``S(u, 1)`` is ``curve_b`` on their common [0, 1]."""
    check_curve(curve_a, "curve_a")
    check_curve(curve_b, "curve_b")
    a, b = (as_3d(c) for c in make_compatible([curve_a, curve_b], "curves"))
    net = np.stack([a.control_points, b.control_points], axis=1)
    weights = np.stack([a.weights, b.weights], axis=1)
    return _surface(net, weights, (a.degree, 1), a, None)


def _arc_layout(angle: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """A8.1's arc data: cos / sin of the 2 narcs + 1 column angles, the column's reach
    (1 at the arc ends, 1 / cos(dtheta / 2) at the middle points), weights and knots."""
    narcs = max(1, int(np.ceil(abs(angle) / (np.pi / 2) - 1e-12)))
    step = angle / narcs
    k = np.arange(2 * narcs + 1)
    theta = step * k / 2
    middle = k % 2 == 1
    reach = np.where(middle, 1.0 / np.cos(step / 2), 1.0)
    weights = np.where(middle, np.cos(step / 2), 1.0)
    joints = np.arange(1, narcs) / narcs
    knots = np.concatenate([[0.0] * 3, np.repeat(joints, 2), [1.0] * 3])
    return np.cos(theta) * reach, np.sin(theta) * reach, weights, knots


def _axis_frame(profile: BSplineCurve, origin: FloatArray, axis: FloatArray) -> FloatArray:
    """Distances of dense profile samples from the axis, refusing a profile that crosses it:
    samples on both sides of the axis in the plane through the axis and the profile."""
    u = span_samples(profile.direction, 32 * (profile.degree + 1))
    rel = profile.evaluate(u) - origin
    radial = rel - np.outer(rel @ axis, axis)
    r = np.linalg.norm(radial, axis=1)
    scale = max(1.0, float(np.abs(rel).max()))
    far = int(np.argmax(r))
    if r[far] <= 1e-12 * scale:
        raise AxisCrossingError("curve: the profile lies on the axis; its revolution would be a line")
    side = radial @ (radial[far] / r[far])
    off_plane = np.linalg.norm(radial - np.outer(side, radial[far] / r[far]), axis=1)
    planar = bool(np.all(off_plane <= 1e-9 * scale))
    tol = 1e-10 * scale
    if planar and np.any(side < -tol) and np.any(side > tol):
        at = float(u[int(np.argmin(np.abs(side[1:-1]))) + 1]) if u.size > 2 else float(u[0])
        raise AxisCrossingError(f"curve: the profile crosses the axis of revolution (near u = {at:.6g}); "
                                f"the surface would intersect itself. Split the profile at the axis")
    inner = r[1:-1]
    if not planar and inner.size and inner.min() <= tol:
        at = float(u[int(np.argmin(inner)) + 1])
        raise AxisCrossingError(f"curve: the profile meets the axis of revolution at u = {at:.6g} inside "
                                f"its domain; split it there")
    return r


def revolve(curve: BSplineCurve, axis_point: ArrayLike = (0.0, 0.0, 0.0),
            axis_direction: ArrayLike = (0.0, 0.0, 1.0), angle: float = 2 * np.pi) -> BSplineSurface:
    """The exact rational surface of revolution (The NURBS Book A8.1): every control point of the
    profile is swept about the axis by a rational quadratic arc of ``angle`` (radians, either
    sign, at most a full turn; ``ceil(|angle| / 90 degrees)`` arcs with double knots).

    u runs along the profile, v from 0 to 1 around the axis (right-handed about
    ``axis_direction``); ``S(u, 0)`` is the profile and every point of ``S(u, .)`` lies at the
    profile's distance from the axis. A profile that crosses the axis raises
    :class:`AxisCrossingError`; touching it at an end (a pole) is fine.
    """
    c = as_3d(check_curve(curve, "curve"))
    origin = _vector(axis_point, "axis_point")
    axis = _vector(axis_direction, "axis_direction")
    length = float(np.linalg.norm(axis))
    if not length > 0:
        raise ControlPointError("axis_direction: must not be the zero vector")
    axis = axis / length
    theta = float(angle)
    if not np.isfinite(theta) or theta == 0 or abs(theta) > 2 * np.pi * (1 + 1e-12):
        raise ParameterError(f"angle: must be non-zero and at most a full turn (2 pi) in size, got {angle!r}")
    _axis_frame(c, origin, axis)
    cos_k, sin_k, arc_w, v_knots = _arc_layout(theta)
    if abs(abs(theta) - 2 * np.pi) <= 1e-12:
        cos_k[-1], sin_k[-1] = 1.0, 0.0                          # the seam is the profile itself
    rel = c.control_points - origin
    height = rel @ axis
    centre = origin + np.outer(height, axis)                     # O_j: the point's foot on the axis
    x = c.control_points - centre                                # X_j = r_j x-hat
    y = np.cross(axis, x)                                        # Y_j = r_j y-hat
    net = centre[:, None, :] + cos_k[None, :, None] * x[:, None, :] + sin_k[None, :, None] * y[:, None, :]
    weights = c.weights[:, None] * arc_w[None, :]
    u_knots = None if c.knots_generated else c.knots
    return BSplineSurface(net, (c.degree, 2), knots=(u_knots, v_knots), weights=weights, mode=(c.mode, "clamped"))
