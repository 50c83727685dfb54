"""Sweep surfaces (The NURBS Book section 10.4): a profile moved along a rail.

* ``frame="translation"``: the translational sweep ``S(u, v) = P(u) + R(v) - R(v_0)``, exact
  (eq. 10.23: the tensor product of the two control polygons, weights multiplied).
* Otherwise the general sweep by skinning (section 10.4's second method): copies of the profile
  placed in the rail's moving frame at section parameters ``t_k`` are lofted with v = the rail
  parameter (mapped onto [0, 1]). The frame is the rotation-minimizing one (double reflection,
  Wang, Jüttler, Zheng and Liu 2008), the Frenet frame, or the projection-normal frame
  (Siltanen and Woodward, as in P&T: ``N_k = B_{k-1} x T_k``). The sections are doubled until the
  measured deviation from the exactly placed profile -- at the midpoints between sections,
  where the skin is furthest from its data -- is within ``tolerance``; it is returned. It is a
  sampled maximum (an estimate, not a bound on the deviation between the samples).

The profile is taken where it lies, as placed at the rail's start ``R(t_0)``.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import breakpoint_parameters, span_samples
from core.geometry.surface import BSplineSurface
from core.ops.errors import FrameError, RailCuspError, ToleranceError

from .compatible import as_3d, check_curve
from .surface_fitting import loft

FloatArray = NDArray[np.float64]
FRAMES = ("rotation_minimizing", "frenet", "projection", "translation")
MAX_SECTIONS = 2049
#: profile control points at most (the skin holds MAX_SECTIONS copies of them at worst)
MAX_PROFILE_POINTS = 10000


def _unit(v: FloatArray) -> FloatArray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def check_rail(rail: BSplineCurve) -> None:
    """Refuse a rail whose tangent vanishes (a cusp) or jumps (a kink at a C0 knot)."""
    t = span_samples(rail.direction, 64)
    d = rail.derivatives(t, 1)[1]
    speed = np.linalg.norm(d, axis=1)
    if speed.min() <= 1e-9 * speed.max():
        at = float(t[int(np.argmin(speed))])
        raise RailCuspError(f"rail: the tangent vanishes at t = {at:.6g} (a cusp); no sweep frame exists there")
    tangent = d / speed[:, None]
    turn = np.einsum("ij,ij->i", tangent[1:], tangent[:-1])
    if turn.min() < np.cos(0.5):
        at = float(t[int(np.argmin(turn)) + 1])
        raise RailCuspError(f"rail: the tangent turns abruptly at t = {at:.6g} (a cusp or kink); "
                            f"split the rail there and sweep the pieces")


def _start_normal(tangent: FloatArray) -> FloatArray:
    axis = np.eye(3)[int(np.argmin(np.abs(tangent)))]
    return _unit(axis - (axis @ tangent) * tangent)


def frames(rail: BSplineCurve, t: FloatArray, kind: str) -> FloatArray:
    """Orthonormal frames (m, 3, 3) -- rows tangent, normal, binormal -- at the sorted rail
    parameters ``t``; the marching frames are computed on ``t`` merged with 64 steps a span."""
    if kind == "frenet":
        d = rail.derivatives(t, 2)
        tangent = _unit(d[1])
        bin_raw = np.cross(d[1], d[2])
        size = np.linalg.norm(bin_raw, axis=1)
        if size.min() <= 1e-9 * np.linalg.norm(d[1], axis=1).max() ** 2:
            at = float(t[int(np.argmin(size))])
            raise FrameError(f"rail: the curvature vanishes at t = {at:.6g}, so the Frenet frame is undefined "
                             f"there; use frame='rotation_minimizing'")
        binormal = bin_raw / size[:, None]
        return np.stack([tangent, np.cross(binormal, tangent), binormal], axis=1)
    grid = np.union1d(span_samples(rail.direction, 64), t)
    d = rail.derivatives(grid, 1)
    x, tangent = d[0], _unit(d[1])
    normal = np.empty_like(tangent)
    normal[0] = _start_normal(tangent[0])
    for i in range(grid.size - 1):
        if kind == "projection":
            n = np.cross(np.cross(tangent[i + 1], normal[i]), tangent[i + 1])
            normal[i + 1] = n / np.linalg.norm(n)
            continue
        v1 = x[i + 1] - x[i]                                   # double reflection
        c1 = v1 @ v1
        if c1 > 0:
            r_l = normal[i] - (2.0 / c1) * (v1 @ normal[i]) * v1
            t_l = tangent[i] - (2.0 / c1) * (v1 @ tangent[i]) * v1
        else:                  # two grid parameters an ulp apart (a knot merged with its sample): no step
            r_l, t_l = normal[i], tangent[i]
        v2 = tangent[i + 1] - t_l
        c2 = v2 @ v2
        n = r_l - (2.0 / c2) * (v2 @ r_l) * v2 if c2 > 0 else r_l
        normal[i + 1] = _unit(n - (n @ tangent[i + 1]) * tangent[i + 1])
    pick = np.searchsorted(grid, t)
    tan, nor = tangent[pick], normal[pick]
    return np.stack([tan, nor, np.cross(tan, nor)], axis=1)


def _placed(points: FloatArray, origin: FloatArray, at: FloatArray, frame: FloatArray,
            frame0: FloatArray) -> FloatArray:
    """``at_k + F_k^T F_0 (points - origin)`` for every k (frames as rows): (k, n, 3) -- the
    points' coordinates in the start frame, carried into frame k."""
    rotation = np.einsum("kji,jl->kil", frame, frame0)
    return at[:, None, :] + np.einsum("kil,nl->kni", rotation, points - origin)


def translational_sweep(profile: BSplineCurve, rail: BSplineCurve) -> BSplineSurface:
    """``S(u, v) = P(u) + R(v) - R(v_0)`` exactly (eq. 10.23); v is the rail's parameter."""
    start = rail.evaluate([rail.domain[0]])[0]
    net = profile.control_points[:, None, :] + (rail.control_points - start)[None, :, :]
    weights = profile.weights[:, None] * rail.weights[None, :]
    rational = profile.is_rational or rail.is_rational
    knots = (None if profile.knots_generated else profile.knots, None if rail.knots_generated else rail.knots)
    return BSplineSurface(net, (profile.degree, rail.degree), knots=knots, weights=weights if rational else None,
                          mode=(profile.mode, rail.mode))


def _section_parameters(rail: BSplineCurve, pieces: int) -> FloatArray:
    breaks = breakpoint_parameters(rail.direction)
    steps = np.arange(pieces) / pieces
    inner = (breaks[:-1, None] + steps[None, :] * np.diff(breaks)[:, None]).ravel()
    return np.append(inner, breaks[-1])


def sweep(profile: BSplineCurve, rail: BSplineCurve, frame: str = "rotation_minimizing",
          tolerance: float = 1e-4) -> tuple[BSplineSurface, float]:
    """The profile swept along the rail and its *sampled* deviation from the exact sweep: the
    largest distance found at the midpoints between sections, 8 points per profile span (0 for
    ``frame="translation"``, which is exact); see the module docstring. It is an estimate, not a
    bound: elsewhere the true deviation was found up to 10 % above it. u runs along the
    profile, v along the rail. Raises :class:`RailCuspError` for a rail with a cusp,
    :class:`FrameError` where the Frenet frame is undefined, :class:`ToleranceError` when even
    ``MAX_SECTIONS`` sections miss the tolerance."""
    if frame not in FRAMES:
        raise SplineError(f"frame: must be one of {', '.join(FRAMES)}, got {frame!r}")
    if not (isinstance(tolerance, (int, float)) and np.isfinite(tolerance) and tolerance > 0):
        raise SplineError(f"tolerance: must be a finite number > 0, got {tolerance!r}")
    p = as_3d(check_curve(profile, "profile"))
    r = as_3d(check_curve(rail, "rail"))
    if frame == "translation":
        return translational_sweep(p, r), 0.0
    knots = r.knots
    spans = int(np.count_nonzero(np.diff(knots[r.degree:knots.size - r.degree]) > 0))
    if spans + 1 > MAX_SECTIONS:
        raise SplineError(f"rail: a sweep places a section at every breakpoint of the rail, at most {MAX_SECTIONS}, "
                          f"so a rail of at most {MAX_SECTIONS - 1} spans; this one has {spans}")
    if p.control_points.shape[0] > MAX_PROFILE_POINTS:
        raise SplineError(f"profile: a sweep places the profile at up to {MAX_SECTIONS} sections, so a profile of at "
                          f"most {MAX_PROFILE_POINTS} control points; this one has {p.control_points.shape[0]}")
    check_rail(r)
    low, high = r.domain
    u = span_samples(p.direction, 8)
    profile_points = p.evaluate(u)
    start = r.evaluate([low])[0]
    pieces, error = 1, np.inf
    while True:
        t = _section_parameters(r, pieces)
        if t.size < 4:
            pieces *= 2
            continue
        mid = 0.5 * (t[:-1] + t[1:])
        every = np.union1d(t, mid)
        f = frames(r, every, frame)
        at = r.evaluate(every)
        placed = _placed(p.control_points, start, at, f, f[0])
        ks = np.searchsorted(every, t)
        sections = [p.with_control_points(placed[k]) for k in ks]
        surface = loft(sections, 3, parameterization=(t - low) / (high - low))
        assert isinstance(surface, BSplineSurface)
        km = np.searchsorted(every, mid)
        exact = _placed(profile_points, start, at[km], f[km], f[0])           # (k, m, 3)
        got = surface.evaluate(u, (mid - low) / (high - low)).transpose(1, 0, 2)
        error = float(np.linalg.norm(got - exact, axis=2).max())
        if error <= tolerance:
            return surface, error
        if t.size * 2 > MAX_SECTIONS:
            raise ToleranceError(f"tolerance: {t.size} sections still deviate by {error:.3g} from the exact "
                                 f"sweep, more than {tolerance:.3g}", error, tolerance)
        pieces *= 2
