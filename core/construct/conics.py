"""Exact rational constructions (conics and quadrics as NURBS) from rational quadratic arcs:
circle, circular arcs of any sweep (A7.1), ellipses, cylinder, sphere, torus.

A circular arc of angle ``theta <= 90 degrees`` is a rational quadratic Bézier with the middle
weight ``cos(theta / 2)`` (The NURBS Book, section 7.3); the full circle joins four such quarters
with double knots (9 control points, weights 1, sqrt(2)/2, ...). Surfaces of revolution are the
tensor product of the profile with that circle (section 8.5).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from core.errors import ControlPointError, ParameterError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

SQRT_HALF = float(np.sqrt(0.5))
CIRCLE_KNOTS = (0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1)
CIRCLE_UNIT = np.array([[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]],
                       dtype=float)
CIRCLE_WEIGHTS = np.array([1, SQRT_HALF] * 4 + [1])
HALF_KNOTS = (0, 0, 0, 0.5, 0.5, 1, 1, 1)


def circle(radius: float = 1.0, centre: ArrayLike = (0.0, 0.0)) -> BSplineCurve:
    """Exact circle as a rational quadratic B-spline of 9 control points (2-D)."""
    return BSplineCurve(CIRCLE_UNIT * radius + np.asarray(centre, float), 2,
                        knots=CIRCLE_KNOTS, weights=CIRCLE_WEIGHTS)


def circular_arc(radius: float = 1.0, start: float = 0.0, end: float = np.pi / 2,
                 centre: ArrayLike = (0.0, 0.0)) -> BSplineCurve:
    """Exact arc of a circle from angle ``start`` to ``end`` (radians, any sweep up to a full
    turn, either direction) as a rational quadratic (The NURBS Book A7.1): the sweep is cut into
    ``ceil(|sweep| / 90 degrees)`` equal pieces, each a rational quadratic Bézier whose middle
    point is the tangents' intersection with weight ``cos(piece / 2)``; double knots join them."""
    r, a, b = float(radius), float(start), float(end)
    if not (np.isfinite(r) and r > 0):
        raise ControlPointError(f"radius: must be finite and > 0, got {radius!r}")
    sweep = b - a
    if not np.isfinite(sweep) or sweep == 0 or abs(sweep) > 2 * np.pi + 1e-12:
        raise ParameterError(f"end: the sweep end - start must be non-zero and at most a full turn, got {sweep!r}")
    pieces = max(1, int(np.ceil(abs(sweep) / (np.pi / 2) - 1e-12)))
    step = sweep / pieces
    angles = a + step * np.arange(2 * pieces + 1) / 2
    reach = np.where(np.arange(2 * pieces + 1) % 2, 1 / np.cos(step / 2), 1.0)
    points = r * reach[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])
    weights = np.where(np.arange(2 * pieces + 1) % 2, np.cos(step / 2), 1.0)
    joints = np.arange(1, pieces) / pieces
    knots = np.concatenate([[0.0] * 3, np.repeat(joints, 2), [1.0] * 3])
    return BSplineCurve(points + np.asarray(centre, float), 2, knots=knots, weights=weights)


def ellipse(semi_axes: tuple[float, float] = (2.0, 1.0), centre: ArrayLike = (0.0, 0.0),
            rotation: float = 0.0, start: float = 0.0, end: float = 2 * np.pi) -> BSplineCurve:
    """Exact ellipse (or elliptic arc between the eccentric angles ``start`` and ``end``): the
    unit circle's arc scaled by the semi-axes and rotated -- NURBS are invariant under affine
    maps of their control points, weights kept."""
    a, b = (float(x) for x in semi_axes)
    if not (np.isfinite(a) and np.isfinite(b) and a > 0 and b > 0):
        raise ControlPointError(f"semi_axes: must be two finite numbers > 0, got {semi_axes!r}")
    unit = circular_arc(1.0, start, end)
    c, s = np.cos(rotation), np.sin(rotation)
    affine = np.array([[c, -s], [s, c]]) @ np.diag([a, b])
    return unit.with_control_points(unit.control_points @ affine.T + np.asarray(centre, float))


def quarter_cylinder(radius: float = 1.0, height: float = 2.0) -> BSplineSurface:
    """The seeds' right-angle cylindrical tube: a quarter circle (u, degree 2, rational) swept
    along z (v, degree 1)."""
    arc = np.array([[1, 0], [1, 1], [0, 1]], float) * radius
    net = np.stack([np.column_stack([arc, np.full(3, z)]) for z in (0.0, height)], axis=1)
    weights = np.array([[1, 1], [SQRT_HALF, SQRT_HALF], [1, 1]])
    return BSplineSurface(net, (2, 1), weights=weights)


def cylinder(radius: float = 1.0, height: float = 2.0) -> BSplineSurface:
    """Full exact cylinder: the 9-point circle in u, a line in v."""
    ring = CIRCLE_UNIT * radius
    net = np.stack([np.column_stack([ring, np.full(9, z)]) for z in (0.0, height)], axis=1)
    weights = np.column_stack([CIRCLE_WEIGHTS, CIRCLE_WEIGHTS])
    return BSplineSurface(net, (2, 1), knots=(CIRCLE_KNOTS, None), weights=weights)


def revolve(profile_xz: ArrayLike, profile_weights: ArrayLike, degree: int,
            knots: ArrayLike) -> BSplineSurface:
    """Surface of revolution about z of a rational profile in the xz-plane (u = profile,
    v = the 9-point circle)."""
    prof = np.asarray(profile_xz, float)
    pw = np.asarray(profile_weights, float)
    net = np.empty((prof.shape[0], 9, 3))
    net[..., 0] = prof[:, :1] * CIRCLE_UNIT[None, :, 0]
    net[..., 1] = prof[:, :1] * CIRCLE_UNIT[None, :, 1]
    net[..., 2] = prof[:, 1:2]
    weights = pw[:, None] * CIRCLE_WEIGHTS[None, :]
    return BSplineSurface(net, (degree, 2), knots=(knots, CIRCLE_KNOTS), weights=weights)


def rational_sphere(radius: float = 1.0) -> BSplineSurface:
    """Exact sphere: a half circle from the south to the north pole revolved about z."""
    half = np.array([[0, -1], [1, -1], [1, 0], [1, 1], [0, 1]], float) * radius
    return revolve(half, [1, SQRT_HALF, 1, SQRT_HALF, 1], 2, HALF_KNOTS)


def rational_torus(major: float = 2.0, minor: float = 0.5) -> BSplineSurface:
    """Exact torus: a circle of radius ``minor`` at distance ``major`` revolved about z."""
    tube = CIRCLE_UNIT * minor + np.array([major, 0.0])
    return revolve(tube, CIRCLE_WEIGHTS, 2, CIRCLE_KNOTS)


def flat_grid(nu: int = 6, nv: int = 6, degree: tuple[int, int] = (3, 3), size: float = 4.0) -> BSplineSurface:
    """A flat clamped net of nu x nv points over a size x size square in z = 0."""
    u, v = np.meshgrid(np.linspace(0, size, nu), np.linspace(0, size, nv), indexing="ij")
    return BSplineSurface(np.stack([u, v, np.zeros_like(u)], axis=2), degree)


def bezier_patch(size: float = 3.0) -> BSplineSurface:
    """A bicubic Bézier patch (4 x 4 net, knots 0^4 1^4 in both directions) with a raised middle."""
    u, v = np.meshgrid(np.linspace(0, size, 4), np.linspace(0, size, 4), indexing="ij")
    z = np.array([[0, 0.5, 0.5, 0], [0.5, 2, 2, 0.5], [0.5, 2, 2, 0.5], [0, 0.5, 0.5, 0]], float)
    return BSplineSurface(np.stack([u, v, z], axis=2), 3)


def closed_torus(major: float = 3.0, minor: float = 1.0, nu: int = 8, nv: int = 6) -> BSplineSurface:
    """A smooth torus as a closed x closed bicubic B-spline on a ring-shaped net (not exact:
    the exact torus is :func:`rational_torus`, which is clamped at its seams)."""
    a = np.arange(nu) * 2 * np.pi / nu
    b = np.arange(nv) * 2 * np.pi / nv
    # scale the net outwards so the uniform cubic passes near the circles (factor 3/(2 + cos(2pi/n)))
    ku, kv = 3 / (2 + np.cos(2 * np.pi / nu)), 3 / (2 + np.cos(2 * np.pi / nv))
    r = major * ku + minor * kv * np.cos(b)[None, :]
    x, y = r * np.cos(a)[:, None], r * np.sin(a)[:, None]
    net = np.stack([x, y, np.broadcast_to(minor * kv * np.sin(b)[None, :], x.shape)], axis=2)
    return BSplineSurface(net, 3, mode=("closed", "closed"))
