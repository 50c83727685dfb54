"""Continuity between two surface edges (Rhino's GCon for surfaces): sampled along the common
edge, the G0 gap (the largest distance from a point of the first edge to the second edge) and
the G1 angle (the largest angle between the two surfaces' tangent planes, i.e. between their
normal lines, at corresponding points -- unsigned, since a surface's orientation is its
parameterisation's choice).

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
    """``g0`` the largest gap, ``g1`` the largest tangent-plane angle (radians), over the
    ``samples`` points of the first edge; ``at`` the edge parameter (0..1) of the largest gap."""

    g0: float
    g1: float
    samples: int
    at: float

    def level(self, distance: float = 1e-9, angle: float = 1e-9) -> str:
        """"G1", "G0" or "none": the highest met within the tolerances."""
        return "none" if self.g0 > distance else ("G0" if self.g1 > angle else "G1")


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
    """G0 gap and G1 angle between ``edge_a`` of ``surface_a`` and ``edge_b`` of ``surface_b``,
    sampled at ``samples`` points evenly spaced in the parameter of ``edge_a``."""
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
    return EdgeContinuity(float(gaps.max()), float(np.nanmax(angles)), int(samples), float(t[worst]))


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
