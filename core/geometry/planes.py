"""Working planes: a plane value, planes through three points or fitted to points, projection,
and ray-plane intersection (a drag on the plane follows the cursor's ray).

A curve is planar exactly when its control points are: ``n . C(t) - c = sum R_i(t) (n . P_i - c)``
vanishes for every t iff every coefficient does, the (rational) basis functions being linearly
independent. So "keep planar" works on the control points (:func:`curve_plane`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import SplineError

from .curve import BSplineCurve
from .points import pad3
from .surface import BSplineSurface

FloatArray = NDArray[np.float64]
_RELATIVE = 1e-12


class PlaneError(SplineError):
    """A plane that cannot be made: collinear points, a zero normal, too few points."""


def _point(value: ArrayLike, name: str) -> FloatArray:
    p = pad3(np.asarray(value, dtype=float))
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise PlaneError(f"{name}: must be a finite 2-D or 3-D point, got {np.asarray(value).tolist()}")
    return p


@dataclass(frozen=True, eq=False)
class Plane:
    """An oriented plane: ``origin``, unit ``normal`` and unit axes ``u_axis``, ``v_axis``
    (right-handed: ``u x v = normal``). Build it with :meth:`through` or the constructors."""

    origin: FloatArray
    normal: FloatArray
    u_axis: FloatArray
    v_axis: FloatArray

    @classmethod
    def through(cls, origin: ArrayLike, normal: ArrayLike, u_hint: ArrayLike | None = None) -> "Plane":
        """The plane through ``origin`` with ``normal``; ``u_axis`` along ``u_hint`` projected
        into the plane (default: the world axis least aligned with the normal)."""
        o, n = _point(origin, "origin"), _point(normal, "normal")
        length = float(np.linalg.norm(n))
        if length == 0.0:
            raise PlaneError("normal: a plane's normal must have non-zero length")
        n = n / length
        hint = np.eye(3)[int(np.argmin(np.abs(n)))] if u_hint is None else _point(u_hint, "u_hint")
        u = hint - (hint @ n) * n
        if np.linalg.norm(u) <= _RELATIVE * max(1.0, float(np.linalg.norm(hint))):
            raise PlaneError("u_hint: must not be parallel to the normal")
        u = u / np.linalg.norm(u)
        return cls(o, n, u, np.cross(n, u))

    @classmethod
    def world(cls, name: str) -> "Plane":
        """``"xy"``, ``"yz"`` or ``"zx"`` through the origin (normals z, x, y)."""
        axes = {"xy": (2, 0), "yz": (0, 1), "zx": (1, 2)}
        if name not in axes:
            raise PlaneError(f"plane: a world plane is one of xy, yz, zx, got {name!r}")
        normal, u = axes[name]
        return cls.through((0, 0, 0), np.eye(3)[normal], np.eye(3)[u])

    def signed_distance(self, points: ArrayLike) -> FloatArray:
        return (pad3(points) - self.origin) @ self.normal

    def project(self, points: ArrayLike) -> FloatArray:
        """The feet of the perpendiculars from ``points`` (..., 3) onto the plane."""
        p = pad3(points)
        return p - self.signed_distance(p)[..., None] * self.normal

    def to_local(self, points: ArrayLike) -> FloatArray:
        """In-plane coordinates (..., 2) along ``u_axis`` and ``v_axis``."""
        d = pad3(points) - self.origin
        return np.stack([d @ self.u_axis, d @ self.v_axis], axis=-1)

    def to_world(self, uv: ArrayLike) -> FloatArray:
        q = np.asarray(uv, dtype=float)
        return self.origin + q[..., :1] * self.u_axis + q[..., 1:2] * self.v_axis

    def intersect_ray(self, origin: ArrayLike, direction: ArrayLike, *,
                      both_ways: bool = True) -> FloatArray | None:
        """Where the ray (a line with ``both_ways``) meets the plane, or None when it is
        parallel to the plane (or, for a one-way ray, points away from it)."""
        o, d = _point(origin, "origin"), _point(direction, "direction")
        denom = float(d @ self.normal)
        if abs(denom) <= _RELATIVE * float(np.linalg.norm(d)):
            return None
        s = float((self.origin - o) @ self.normal) / denom
        if s < 0 and not both_ways:
            return None
        return o + s * d


def plane_from_points(a: ArrayLike, b: ArrayLike, c: ArrayLike) -> Plane:
    """The plane through three points, origin ``a``, ``u_axis`` toward ``b``, normal
    ``(b - a) x (c - a)``; collinear (or coincident) points are refused."""
    pa, pb, pc = _point(a, "a"), _point(b, "b"), _point(c, "c")
    ab, ac = pb - pa, pc - pa
    n = np.cross(ab, ac)
    scale = float(np.linalg.norm(ab) * np.linalg.norm(ac))
    if scale == 0.0 or float(np.linalg.norm(n)) <= _RELATIVE * scale:
        raise PlaneError("points: the three points are collinear (or two coincide), so they fix no plane")
    return Plane.through(pa, n, ab)


def best_fit_plane(points: ArrayLike) -> tuple[Plane, float]:
    """Least-squares plane (total least squares: the centroid and the smallest singular
    direction) and the largest distance of a point from it; refused when the points are all
    on one line (no plane is determined)."""
    p = pad3(np.asarray(points, dtype=float)).reshape(-1, 3)
    if p.shape[0] < 3 or not np.all(np.isfinite(p)):
        raise PlaneError(f"points: need at least 3 finite points, got {p.shape[0]}")
    centre = p.mean(axis=0)
    _, s, vt = np.linalg.svd(p - centre, full_matrices=False)      # (n, 3): U is n x 3, not n x n
    if s[1] <= _RELATIVE * max(float(s[0]), np.finfo(float).tiny):
        raise PlaneError("points: they lie on one line, so they fix no plane")
    plane = Plane.through(centre, vt[2], vt[0])
    return plane, float(np.abs(plane.signed_distance(p)).max())


def is_planar(points: ArrayLike, tolerance: float) -> bool:
    """True when all points lie within ``tolerance`` of one plane (collinear points do)."""
    p = pad3(np.asarray(points, dtype=float)).reshape(-1, 3)
    if p.shape[0] <= 3:
        return True
    try:
        return best_fit_plane(p)[1] <= tolerance
    except PlaneError:
        return True


def curve_plane(geometry: BSplineCurve | BSplineSurface, tolerance: float = 1e-9) -> Plane | None:
    """The plane a curve (or flat surface) lies in, to ``tolerance``, or None when it is not
    planar or is straight (any plane through the line would do). A 2-D curve lies in xy."""
    if isinstance(geometry, BSplineCurve) and geometry.dimension == 2:
        return Plane.world("xy")
    points = geometry.control_points
    try:
        plane, deviation = best_fit_plane(points)
    except PlaneError:
        return None
    return plane if deviation <= tolerance else None
