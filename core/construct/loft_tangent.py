"""The loft end condition "tangent to a surface": the first (or last) section lies on a given
surface -- on it, or one of its edges -- and the loft leaves it tangentially, as FreeCAD's and
Onshape's lofts offer ("tangent to the adjacent face").

Method (end derivatives per control point, The NURBS Book section 9.2.2, eqs. 9.21-9.22, row by
row as in :mod:`.loft_ends`): each row ``i`` of corresponding control points gets the end
derivative ``D_i = lambda_i t_i``, ``t_i`` the unit projection of the row's chord (to the next
section) into the surface's tangent plane at the section's point ``C(xi_i)`` -- ``xi_i`` the
control point's Greville abscissa (eq. 9.8's average of ``p`` knots), its foot on the surface
found by point inversion (section 6.1, eqs. 6.6-6.7) -- and ``lambda_i`` the row's chord over the
parameter step, times ``magnitude``. That alone is tangent only where the plane is the same
over a control point's support, so the ``D_i`` are then changed as little as possible (the
minimal-norm correction, as in Fowler & Bartels' constrained edits) to make
``S_v(u_k) . n(u_k) = 0`` exactly at ``2n - 1`` (closed: ``2n``) points of the section (the Greville abscissae and
the points halfway between). ``S_v(u, v_0) = sum_i N_i(u) w_i D_i / w(u)`` (the weight's derivative
0 when rational) then lies in the tangent plane exactly along a plane or a circle about a
surface of revolution's axis, and elsewhere to third order in the control spacing (measured on
a bicubic: a sine of 1.6e-3 with 5 control points, 1.9e-4 with 9, 1.6e-5 with 20).
:func:`end_tangency` measures what is met: the largest sine of the angle between ``S_v`` and
the tangent plane along the section.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import NDArray

from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3
from core.geometry.surface import BSplineSurface
from core.ops.intersection import closest_point_surface

from .loft_ends import EndConditionError

FloatArray = NDArray[np.float64]
#: how far (relative to the section's size) a section's point may be from the surface it lies on
ON_SURFACE = 1e-7


def greville(curve: BSplineCurve) -> FloatArray:
    """The Greville abscissae ``(t_{i+1} + ... + t_{i+p}) / p`` of the control points (of a
    closed curve's user points, wrapped into its domain)."""
    t, p, n = curve.knots, curve.degree, curve.control_points.shape[0]
    xi = np.array([t[i + 1:i + p + 1].mean() for i in range(n)])
    if curve.mode == "closed":
        low, high = curve.domain
        xi = low + np.mod(xi - low, high - low)
    return xi


def _samples(curve: BSplineCurve, xi: FloatArray) -> FloatArray:
    """The Greville abscissae and the points halfway between them (around the seam when closed)."""
    ordered = np.sort(xi)
    between = 0.5 * (ordered[1:] + ordered[:-1])
    if curve.mode == "closed":
        low, high = curve.domain
        seam = 0.5 * (ordered[-1] + ordered[0] + high - low)
        between = np.append(between, seam - (high - low) if seam >= high else seam)
    return np.concatenate([xi, between])


def _newton_foot(surface: BSplineSurface, q: FloatArray, u: float, v: float) -> tuple[float, float, float]:
    """Point inversion from a nearby start (P&T eqs. 6.6-6.7, the step kept in the domain):
    ``(u, v, distance)``."""
    (ul, uh), (vl, vh) = surface.domain
    for _ in range(12):
        d = surface.derivatives([u], [v], 2)[:, :, 0, 0]
        r, su, sv = d[0, 0] - q, d[1, 0], d[0, 1]
        g = np.array([r @ su, r @ sv])
        h = np.array([[su @ su + r @ d[2, 0], su @ sv + r @ d[1, 1]], [su @ sv + r @ d[1, 1], sv @ sv + r @ d[0, 2]]])
        try:
            step = np.linalg.solve(h, -g)
        except np.linalg.LinAlgError:
            break
        nu, nv = min(max(u + step[0], ul), uh), min(max(v + step[1], vl), vh)
        if abs(nu - u) <= 1e-15 * max(1.0, abs(u)) and abs(nv - v) <= 1e-15 * max(1.0, abs(v)):
            u, v = nu, nv
            break
        u, v = nu, nv
    return u, v, float(np.linalg.norm(surface.evaluate([u], [v])[0, 0] - q))


def feet(surface: BSplineSurface, points: FloatArray, size: float) -> FloatArray:
    """``(u, v, distance)`` of each point's foot on ``surface``: the first by the full point
    inversion (:func:`core.ops.intersection.closest_point_surface`), the next ones by Newton from
    the previous foot (the points run along a curve), restarted in full when that does not land."""
    out = np.empty((len(points), 3))
    u = v = float("nan")
    for k, q in enumerate(points):
        if k:
            u, v, distance = _newton_foot(surface, q, u, v)
        if k == 0 or distance > ON_SURFACE * size:
            (u, v), _, distance = closest_point_surface(surface, q)
        out[k] = u, v, distance
    return out


def surface_under(section: BSplineCurve, surfaces: Sequence[BSplineSurface], which: str) -> BSplineSurface:
    """The surface of ``surfaces`` that ``section`` lies on (the nearest, by the largest of the
    :func:`feet` distances of seven of its points, within :data:`ON_SURFACE` of its size): what a
    loft's "tangent" end leaves; :class:`EndConditionError` when none does (``which`` names the
    end: "start" or "end")."""
    points = pad3(section.evaluate(np.linspace(*section.domain, 7)))
    size = float(np.linalg.norm(np.ptp(points, axis=0))) or 1.0
    best: tuple[float, BSplineSurface] | None = None
    for surface in surfaces:
        gap = float(feet(surface, points, size)[:, 2].max())
        if gap <= ON_SURFACE * size and (best is None or gap < best[0]):
            best = (gap, surface)
    if best is None:
        raise EndConditionError(f"{which.capitalize()}: 'tangent' needs a surface in the design that the "
                                f"{'first' if which == 'start' else 'last'} section lies on; none of the "
                                f"{len(surfaces)} surfaces does")
    return best[1]


def _foot_normals(surface: BSplineSurface, points: FloatArray, name: str, size: float) -> FloatArray:
    found = feet(surface, points, size)
    k = int(np.argmax(found[:, 2]))
    if found[k, 2] > ON_SURFACE * size:
        raise EndConditionError(f"{name}: the section must lie on the surface it leaves tangentially, but its point "
                                f"{np.round(points[k], 6).tolist()} is {found[k, 2]:.3g} from it")
    normals = np.array([surface.normals([a], [b])[0, 0] for a, b, _ in found])
    bad = ~np.all(np.isfinite(normals), axis=1)
    if np.any(bad):
        raise EndConditionError(f"{name}: the surface has no tangent plane at "
                                f"{np.round(points[int(np.argmax(bad))], 6).tolist()}")
    return normals


def tangent_rows(surface: BSplineSurface, section: BSplineCurve, pts: FloatArray, weights: FloatArray,
                 v: FloatArray, end: str, magnitude: float, rational: bool) -> FloatArray:
    """Every row's end derivative ``lambda_i t_i`` (homogeneous ``(lambda_i w_i t_i, 0)`` when
    rational) for a loft leaving ``section`` (its control points ``pts[:, k]``) tangent to
    ``surface``; :class:`EndConditionError` naming the end when the section is off the surface
    or a row's chord runs along the surface's normal (no tangent direction is left)."""
    k = (0, 1) if end == "start" else (-1, -2)
    xi = greville(section)
    size = float(np.linalg.norm(np.ptp(section.control_points, axis=0))) or 1.0
    check = np.concatenate([xi, 0.5 * (xi[1:] + xi[:-1])])       # the points between them too
    order = np.argsort(check)                                      # feet found in order along the section
    all_normals = np.empty((check.size, 3))
    all_normals[order] = _foot_normals(surface, section.evaluate(check[order]), end, size)
    normals = all_normals[: xi.size]
    chord = (pts[:, k[1]] - pts[:, k[0]]) * (1 if end == "start" else -1)    # along increasing v
    along = chord - np.sum(chord * normals, axis=1)[:, None] * normals
    length = np.linalg.norm(chord, axis=1)
    kept = np.linalg.norm(along, axis=1)
    if not np.all(kept > 1e-9 * np.maximum(length, 1e-300)):
        i = int(np.argmin(kept / np.maximum(length, 1e-300)))
        raise EndConditionError(f"{end}: row {i} runs along the surface's normal to the next section, so leaving the "
                                f"surface tangentially gives it no direction; move the next section sideways")
    lam = magnitude * length / abs(v[k[1]] - v[k[0]])
    d = lam[:, None] * along / kept[:, None]
    d = _tangent_correction(section, check, all_normals, d)
    if not rational:
        return d
    return np.concatenate([d * weights[:, k[0], None], np.zeros((d.shape[0], 1))], axis=1)


def _tangent_correction(section: BSplineCurve, at: FloatArray, normals: FloatArray, d: FloatArray) -> FloatArray:
    """The smallest change of the rows' derivatives ``d`` (in the least-squares sense, as
    Fowler & Bartels' constrained edits) that makes ``S_v(u_k) . n_k = 0`` at the ``2n - 1``
    points ``u_k`` (the Greville abscissae and the points between them): ``S_v`` is
    ``sum_i N_i(u) w_i D_i / w(u)``, so each point gives one linear condition on the ``3n``
    values, and the minimal-norm correction meets all of them (fewer conditions than values)."""
    n = d.shape[0]
    wrapped = basis_functions(section.knots, section.degree, at).toarray()      # a closed curve's wrapped points
    basis = np.zeros((at.size, n))
    for j in range(wrapped.shape[1]):                                           # fold onto the user points
        basis[:, j % n] += wrapped[:, j]
    basis *= section.weights[None, :]                                           # (K, n)
    a = (basis[:, :, None] * normals[:, None, :]).reshape(at.size, 3 * n)
    residual = a @ d.ravel()
    delta = np.linalg.lstsq(a, -residual, rcond=None)[0]
    return d + delta.reshape(n, 3)


def end_tangency(loft_surface: BSplineSurface, end: str, surface: BSplineSurface, samples: int = 65) -> float:
    """The largest ``|S_v . n| / |S_v|`` (sine of the angle between the loft's cross derivative
    and ``surface``'s tangent plane) at ``samples`` points of the loft's ``end`` section."""
    (u0, u1), (v0, v1) = loft_surface.domain
    u = np.linspace(u0, u1, samples)
    at = v0 if end == "start" else v1
    d = loft_surface.derivatives(u, [at], 1)
    points, sv = d[0, 0][:, 0], d[0, 1][:, 0]
    size = float(np.linalg.norm(np.ptp(points, axis=0))) or 1.0
    normals = np.array([surface.normals([a], [b])[0, 0] for a, b, _ in feet(surface, points, size)])
    return float(np.max(np.abs(np.sum(sv * normals, axis=1)) / np.linalg.norm(sv, axis=1)))
