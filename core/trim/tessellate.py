"""Triangles of a trimmed surface for drawing: the holes open, the boundary exact to a tolerance.

The (u, v) grid the untrimmed surface is drawn on is kept: cells wholly inside the trim are two
triangles each on the grid's own points; cells the trim cuts are clipped against the trimmed
region (the loops sampled adaptively to ``tolerance`` in (u, v), :mod:`.sampling`) and the
pieces triangulated with GEOS's constrained Delaunay triangulation, through shapely
(``shapely.intersection``, ``shapely.constrained_delaunay_triangles``): no polygon clipping or
ear cutting written here. Cells wholly outside are dropped.

The result keeps the (u, v) of every vertex, so a control point edit moves the mesh by
re-evaluating the surface at the same parameters (:class:`TrimMeshEvaluator`: sparse basis
matrices, built once per tessellation); the trim never has to be cut again while its surface's
points move.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from core.geometry.surface import BSplineSurface

from .model import TrimmedSurface

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class TrimTessellation:
    """Triangles in (u, v): vertex parameters (N, 2) and triangles (M, 3) indexing them."""

    uv: FloatArray
    triangles: IntArray
    cut_cells: int                  # how many grid cells the trim cut (for the record and benchmarks)


def _region(trimmed: TrimmedSurface, tolerance: float) -> Any:
    import shapely

    rings = trimmed.rings(tolerance)
    region = shapely.Polygon(rings[0], holes=list(rings[1:]))
    shapely.prepare(region)
    return region


def tessellate(trimmed: TrimmedSurface, u: FloatArray, v: FloatArray, tolerance: float) -> TrimTessellation:
    """Triangles of the trimmed part of the grid ``u x v`` (increasing parameters covering the
    domain), the loops within ``tolerance`` in (u, v)."""

    u, v = np.asarray(u, float), np.asarray(v, float)
    nu, nv = u.size, v.size
    region = _region(trimmed, tolerance)
    ii, jj = np.meshgrid(np.arange(nu - 1), np.arange(nv - 1), indexing="ij")
    i, j = ii.ravel(), jj.ravel()
    inside, touched = _cells(trimmed, region, u, v, tolerance)
    # whole cells: two triangles on the grid's points (vertex k = a * nv + b)
    a, b = i[inside], j[inside]
    c00, c10, c01, c11 = a * nv + b, (a + 1) * nv + b, a * nv + b + 1, (a + 1) * nv + b + 1
    whole = np.concatenate([np.column_stack([c00, c10, c11]), np.column_stack([c00, c11, c01])])
    grid_uv = np.column_stack([np.repeat(u, nv), np.tile(v, nu)])
    cut_uv, cut_triangles = _cut_cells(_clipped(region, u, v, i[touched], j[touched]))
    uv = np.vstack([grid_uv, cut_uv])
    triangles = np.vstack([whole, cut_triangles + grid_uv.shape[0]]).astype(np.int64)
    return TrimTessellation(uv, triangles, int(touched.sum()))


def _cells(trimmed: TrimmedSurface, region: Any, u: FloatArray, v: FloatArray,
           tolerance: float) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """Which grid cells are wholly inside the trim and which the boundary cuts (flattened, u
    index first). A cell is cut when its corners are not all on one side or a point of the
    boundary, sampled finer than a quarter cell, falls in it; points on the domain's own edges
    cut nothing (an outer loop along them leaves the cells whole)."""
    import shapely

    nu, nv = u.size, v.size
    gu, gv = np.meshgrid(u, v, indexing="ij")
    corner = shapely.intersects_xy(region, gu.ravel(), gv.ravel()).reshape(nu, nv)
    corners = np.stack([corner[:-1, :-1], corner[1:, :-1], corner[:-1, 1:], corner[1:, 1:]]).reshape(4, -1)
    step = 0.25 * min(float(np.min(np.diff(u))), float(np.min(np.diff(v))))
    ring = np.vstack([shapely.get_coordinates(shapely.segmentize(shapely.linearrings(r), step))
                      for r in trimmed.rings(tolerance)])
    (u0, u1), (v0, v1) = trimmed.surface.domain
    edge = tolerance
    free = ~((np.abs(ring[:, 0] - u0) <= edge) | (np.abs(ring[:, 0] - u1) <= edge) |
             (np.abs(ring[:, 1] - v0) <= edge) | (np.abs(ring[:, 1] - v1) <= edge))
    ci = np.clip(np.searchsorted(u, ring[free, 0], "right") - 1, 0, nu - 2)
    cj = np.clip(np.searchsorted(v, ring[free, 1], "right") - 1, 0, nv - 2)
    crossed = np.zeros((nu - 1) * (nv - 1), bool)
    crossed[ci * (nv - 1) + cj] = True
    mixed = corners.any(axis=0) & ~corners.all(axis=0)
    touched = crossed | mixed
    return corners.all(axis=0) & ~touched, touched


def _clipped(region: Any, u: FloatArray, v: FloatArray, i: IntArray, j: IntArray) -> NDArray[np.object_]:
    """The region clipped to each cut cell (GEOS's rectangle clipping, far cheaper per cell than a
    general overlay: 2 ms against 35 ms for the three-hole plate's 116 cut cells), all cells in
    one call of the ufunc (shapely's wrapper takes one rectangle a call)."""
    import shapely

    try:
        from shapely import lib

        return np.asarray(lib.clip_by_rect(region, u[i], v[j], u[i + 1], v[j + 1]), dtype=object)
    except (ImportError, AttributeError, TypeError, ValueError):        # another shapely: one call a cell
        out = np.empty(i.size, dtype=object)
        for k, (a, b) in enumerate(zip(i.tolist(), j.tolist())):
            out[k] = shapely.clip_by_rect(region, u[a], v[b], u[a + 1], v[b + 1])
        return out


def _cut_cells(pieces: NDArray[np.object_]) -> tuple[FloatArray, IntArray]:
    """The triangles of the clipped cells (constrained Delaunay), a vertex shared by the
    triangles that meet there (GEOS gives each triangle its own copy of the same coordinates)."""
    import shapely

    pieces = pieces[~shapely.is_empty(pieces)]
    if pieces.size == 0:
        return np.zeros((0, 2)), np.zeros((0, 3), np.int64)
    triangles = shapely.get_parts(shapely.constrained_delaunay_triangles(pieces))
    triangles = triangles[shapely.get_type_id(triangles) == 3]
    # a triangle has no holes: its coordinates are its exterior ring's, closed
    coords = shapely.get_coordinates(triangles).reshape(-1, 4, 2)[:, :3]      # drop each ring's closing point
    # counter-clockwise in (u, v), as the whole cells are: the normals agree
    e1, e2 = coords[:, 1] - coords[:, 0], coords[:, 2] - coords[:, 0]
    flip = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] < 0
    coords[flip] = coords[flip][:, ::-1]
    flat = coords.reshape(-1, 2)
    # equal (u, v) pairs found as equal complex numbers (a 1-D sort: ten times np.unique(axis=0))
    _, first, index = np.unique(flat[:, 0] + 1j * flat[:, 1], return_index=True, return_inverse=True)
    return flat[first], index.reshape(-1, 3).astype(np.int64)


class TrimMeshEvaluator:
    """Points and normals of a tessellation's vertices on a surface, through sparse basis
    matrices made once (A2.2 / A2.3 at each vertex's (u, v)): a moved control point costs one
    sparse product, not a new tessellation."""

    def __init__(self, surface: BSplineSurface, uv: FloatArray) -> None:
        self._shape = surface.homogeneous_net().shape
        self._matrix = _basis_matrix(surface, uv)
        self._count = uv.shape[0]
        self.rational = surface.is_rational

    def matches(self, surface: BSplineSurface) -> bool:
        return surface.homogeneous_net().shape == self._shape and surface.is_rational == self.rational

    def evaluate(self, surface: BSplineSurface) -> tuple[FloatArray, FloatArray]:
        """The vertices (N, 3) and unit normals (N, 3; NaN where the surface has none)."""
        net = surface.homogeneous_net().reshape(-1, self._shape[2])
        n = self._count
        stacked = self._matrix @ net                           # one sparse product: S, S_u, S_v stacked
        a, au, av = stacked[:n], stacked[n:2 * n], stacked[2 * n:]
        if self.rational:
            w = a[:, 3:]
            s = a[:, :3] / w
            su, sv = (au[:, :3] - au[:, 3:] * s) / w, (av[:, :3] - av[:, 3:] * s) / w
        else:
            s, su, sv = a, au, av
        n = np.cross(su, sv)
        length = np.linalg.norm(n, axis=1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            normals = np.where(length > 0, n / length, np.nan)
        return s, normals


def _basis_matrix(surface: BSplineSurface, uv: FloatArray) -> Any:
    """One sparse (3 N, nu * nv) matrix: the rows of ``N_i(u) N_j(v)``, then ``N_i'(u) N_j(v)``,
    then ``N_i(u) N_j'(v)`` (one matrix built and multiplied, not three)."""
    import scipy.sparse as sp

    from core.geometry.basis import local_basis_derivatives

    du, dv = surface.directions
    (u0, u1), (v0, v1) = surface.domain
    # the basis at each distinct parameter once (the grid's vertices share a row or column)
    uu, iu = np.unique(np.clip(uv[:, 0], u0, u1), return_inverse=True)
    vv, iv = np.unique(np.clip(uv[:, 1], v0, v1), return_inverse=True)
    su, sv = du.spans(uu), dv.spans(vv)
    bu = local_basis_derivatives(du.knots, du.degree, su, uu, 1)[:, iu]      # (2, N, p+1)
    bv = local_basis_derivatives(dv.knots, dv.degree, sv, vv, 1)[:, iv]
    su, sv = su[iu], sv[iv]
    p, q = du.degree, dv.degree
    nv = dv.stored_count
    rows = (su[:, None] - p + np.arange(p + 1))[:, :, None]                  # (N, p+1, 1)
    cols = (sv[:, None] - q + np.arange(q + 1))[:, None, :]                  # (N, 1, q+1)
    index = (rows * nv + cols).reshape(-1)
    per = (p + 1) * (q + 1)
    count = uv.shape[0]
    values = np.empty((3, count, p + 1, q + 1))
    for k, (ku, kv) in enumerate(((0, 0), (1, 0), (0, 1))):
        np.multiply(bu[ku][:, :, None], bv[kv][:, None, :], out=values[k])
    indptr = np.arange(0, 3 * count * per + 1, per)
    indices = np.broadcast_to(index, (3, index.size)).reshape(-1)
    return sp.csr_matrix((values.reshape(-1), indices, indptr), shape=(3 * count, du.stored_count * nv))
