"""Continuity between two surface edges (Rhino's GCon for surfaces): sampled along the common
edge, the G0 gap (the largest distance from a point of the first edge to the second edge) and
the G1 angle (the largest angle between the two surfaces' tangent planes, i.e. between their
normal lines, at corresponding points -- unsigned, since a surface's orientation is its
parameterisation's choice) and the G2 curvature difference: the largest difference of NORMAL
CURVATURE between the two surfaces over every tangent direction at corresponding points (the
spectral norm of the difference of their second fundamental forms written in one orthonormal
frame of the tangent plane: the edge's tangent and the cross-boundary direction; the normals
oriented alike). Two G1 surfaces meet G2 when their normal curvatures agree in every direction
(curvature continuity in the sense of differential geometry -- Euler's formula and Meusnier's
theorem, e.g. do Carmo section 3-2; The NURBS Book has no surface-G2 measure of its own).
Along the edge they agree by G1 alone, so the figure is in practice the cross-boundary
curvature jump (a plane on a cylinder of radius r, tangent along a ruling: 1 / r).
Points where a surface's first fundamental form is singular (a pole on the edge)
have no tangent frame there and are skipped (:attr:`EdgeContinuity.skipped`).

Corresponding points: each sample of ``edge_a`` is projected onto ``edge_b`` (the nearest of
dense samples, then Newton's point inversion, The NURBS Book section 6.1),
so the edges may run either way and be parameterised differently."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.surface import BSplineSurface

FloatArray = NDArray[np.float64]
EDGES = ("u0", "u1", "v0", "v1")


@dataclass(frozen=True)
class EdgeContinuity:
    """``g0`` the largest gap, ``g1`` the largest tangent-plane angle (radians), ``g2`` the
    largest normal-curvature difference (1 / length; NaN when every sample was skipped), over
    the ``samples`` points of the first edge; ``at`` the edge parameter (0..1) of the largest
    gap; ``skipped`` the samples without a G2 figure (a pole of either surface)."""

    g0: float
    g1: float
    g2: float
    samples: int
    at: float
    skipped: int = 0

    def level(self, distance: float = 1e-9, angle: float = 1e-9, curvature: float = 1e-9) -> str:
        """"G2", "G1", "G0" or "none": the highest met within the tolerances."""
        if self.g0 > distance:
            return "none"
        if self.g1 > angle:
            return "G0"
        return "G2" if self.g2 <= curvature else "G1"


def _check_edge(edge: str, name: str) -> str:
    if edge not in EDGES:
        raise SplineError(f"{name}: must be one of {', '.join(EDGES)} (the edge u = 0, u = 1, v = 0 or v = 1), "
                          f"got {edge!r}")
    return edge


def edge_parameters(surface: BSplineSurface, edge: str, t: FloatArray) -> tuple[FloatArray, FloatArray]:
    """(u, v) on ``edge`` at the edge parameters ``t`` in [0, 1]."""
    (u0, u1), (v0, v1) = surface.domain
    fixed = {"u0": u0, "u1": u1, "v0": v0, "v1": v1}[edge]
    if edge[0] == "u":
        return np.full(t.size, fixed), v0 + t * (v1 - v0)
    return u0 + t * (u1 - u0), np.full(t.size, fixed)


def edge_points(surface: BSplineSurface, edge: str, t: FloatArray) -> FloatArray:
    u, v = edge_parameters(surface, edge, t)
    return np.array([surface.evaluate([a], [b])[0, 0] for a, b in zip(u, v)])


def edge_normals(surface: BSplineSurface, edge: str, t: FloatArray) -> FloatArray:
    u, v = edge_parameters(surface, edge, t)
    return np.array([surface.normals([a], [b])[0, 0] for a, b in zip(u, v)])


def _edge_derivatives(surface: BSplineSurface, edge: str, t: float) -> FloatArray:
    """P, P', P'' of the edge curve at edge parameter ``t`` (3, 3)."""
    u, v = edge_parameters(surface, edge, np.array([t]))
    d = surface.derivatives(u, v, 2)[:, :, 0, 0]
    (u0, u1), (v0, v1) = surface.domain
    if edge[0] == "u":
        return np.stack([d[0, 0], d[0, 1] * (v1 - v0), d[0, 2] * (v1 - v0) ** 2])
    return np.stack([d[0, 0], d[1, 0] * (u1 - u0), d[2, 0] * (u1 - u0) ** 2])


def shape_matrix(surface: BSplineSurface, u: float, v: float, tangent: FloatArray,
                 normal: FloatArray) -> FloatArray | None:
    """The second fundamental form at ``(u, v)`` in the orthonormal frame ``(t1, t2 = n x t1)``
    of the tangent plane, ``t1`` the unit ``tangent`` projected into it and ``n`` the unit normal
    turned along ``normal`` (2 x 2: ``kappa_n(t) = t^T B t`` for a unit tangent ``t`` in the frame,
    Euler's formula). None where ``S_u``, ``S_v`` do not span a plane (a pole)."""
    d = surface.derivatives([u], [v], 2)[:, :, 0, 0]
    jacobian = np.stack([d[1, 0], d[0, 1]], axis=1)               # 3 x 2
    s = np.linalg.svd(jacobian, compute_uv=False)
    if not s[1] > 1e-9 * s[0]:
        return None
    n = np.cross(d[1, 0], d[0, 1])
    n /= np.linalg.norm(n)
    if n @ normal < 0:
        n = -n
    t1 = tangent - (tangent @ n) * n
    length = float(np.linalg.norm(t1))
    if not length > 0:
        return None
    t1 /= length
    frame = np.stack([t1, np.cross(n, t1)], axis=1)                # 3 x 2, orthonormal, in the plane
    c = np.linalg.lstsq(jacobian, frame, rcond=None)[0]            # frame = J c
    second = np.array([[d[2, 0] @ n, d[1, 1] @ n], [d[1, 1] @ n, d[0, 2] @ n]])
    out: FloatArray = c.T @ second @ c
    return out


def _curvature_difference(surface_a: BSplineSurface, edge_a: str, ta: FloatArray, na: FloatArray,
                          surface_b: BSplineSurface, edge_b: str, tb: FloatArray) -> tuple[float, int]:
    """The largest spectral norm of ``B_a - B_b`` over the samples (both forms in A's frame,
    both normals along A's), and how many samples had no frame."""
    ua, va = edge_parameters(surface_a, edge_a, ta)
    ub, vb = edge_parameters(surface_b, edge_b, tb)
    worst, skipped = -np.inf, 0
    for k in range(ta.size):
        tangent = _edge_derivatives(surface_a, edge_a, float(ta[k]))[1]
        ba = shape_matrix(surface_a, float(ua[k]), float(va[k]), tangent, na[k])
        bb = shape_matrix(surface_b, float(ub[k]), float(vb[k]), tangent, na[k])
        if ba is None or bb is None or not np.all(np.isfinite(na[k])):
            skipped += 1
            continue
        worst = max(worst, float(np.linalg.norm(ba - bb, 2)))
    return (worst if skipped < ta.size else float("nan")), skipped


def _project(surface: BSplineSurface, edge: str, point: FloatArray, grid: FloatArray, dense: FloatArray) -> float:
    """Edge parameter of the point of ``edge`` nearest ``point``: the nearest dense sample, then
    Newton's iteration on ``(P(t) - q) . P'(t) = 0`` (P&T eq. 6.3), kept in [0, 1]."""
    k = int(np.argmin(np.linalg.norm(dense - point, axis=1)))
    t = float(grid[k])
    for _ in range(30):
        p, d1, d2 = _edge_derivatives(surface, edge, t)
        f, df = float((p - point) @ d1), float(d1 @ d1 + (p - point) @ d2)
        if not df > 0:
            break
        step = f / df
        t_new = min(1.0, max(0.0, t - step))
        if abs(t_new - t) <= 1e-15:
            t = t_new
            break
        t = t_new
    return t


def surface_continuity(surface_a: BSplineSurface, edge_a: str, surface_b: BSplineSurface, edge_b: str,
                       samples: int = 33) -> EdgeContinuity:
    """G0 gap, G1 angle and G2 normal-curvature difference between ``edge_a`` of ``surface_a``
    and ``edge_b`` of ``surface_b``, sampled at ``samples`` points evenly spaced in the parameter
    of ``edge_a`` (each matched to its nearest point of ``edge_b``)."""
    _check_edge(edge_a, "edge_a")
    _check_edge(edge_b, "edge_b")
    if not 2 <= int(samples) <= 10000:
        raise SplineError(f"samples: must be 2 to 10000, got {samples!r}")
    t = np.linspace(0.0, 1.0, int(samples))
    pa, na = edge_points(surface_a, edge_a, t), edge_normals(surface_a, edge_a, t)
    grid = np.linspace(0.0, 1.0, 401)
    dense = edge_points(surface_b, edge_b, grid)
    tb = np.array([_project(surface_b, edge_b, p, grid, dense) for p in pa])
    pb, nb = edge_points(surface_b, edge_b, tb), edge_normals(surface_b, edge_b, tb)
    gaps = np.linalg.norm(pa - pb, axis=1)
    angles = np.arctan2(np.linalg.norm(np.cross(na, nb), axis=1), np.abs(np.sum(na * nb, axis=1)))
    worst = int(np.argmax(gaps))
    g2, skipped = _curvature_difference(surface_a, edge_a, t, na, surface_b, edge_b, tb)
    return EdgeContinuity(float(gaps.max()), float(np.nanmax(angles)), g2, int(samples), float(t[worst]), skipped)


def nearest_edges(surface_a: BSplineSurface, surface_b: BSplineSurface) -> tuple[str, str]:
    """The pair of edges that lie nearest each other (their midpoints and ends, summed)."""
    t = np.array([0.0, 0.5, 1.0])
    best: tuple[float, str, str] | None = None
    for ea in EDGES:
        pa = edge_points(surface_a, ea, t)
        for eb in EDGES:
            pb = edge_points(surface_b, eb, t)
            d = float(np.linalg.norm(pa[1] - pb[1]) + min(np.linalg.norm(pa[[0, 2]] - pb[[0, 2]], axis=1).sum(),
                                                          np.linalg.norm(pa[[0, 2]] - pb[[2, 0]], axis=1).sum()))
            if best is None or d < best[0]:
                best = (d, ea, eb)
    assert best is not None
    return best[1], best[2]
