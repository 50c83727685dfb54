"""Small builders of pyvista meshes shared by the object views."""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from core.analysis.hull import Hull
from core.geometry.points import pad3

from .screen_detail import fitted_line_width, fitted_point_size


def polyline_cells(count: int, closed: bool = False) -> np.ndarray:
    """VTK line cell array of one polyline through ``count`` points."""
    ids = np.arange(count)
    if closed and count > 2:
        ids = np.append(ids, 0)
    return np.concatenate([[ids.size], ids])


def polyline(points: np.ndarray, closed: bool = False) -> pv.PolyData:
    """A polyline mesh: its line cell only. (``pv.PolyData(points)`` also makes a vertex cell of
    every point, which VTK draws as a 5-pixel square: a curve drawn that way had a square bead
    at every sample, in every screenshot.)"""
    return pv.PolyData(pad3(points), lines=polyline_cells(len(points), closed))


def set_polyline(mesh: pv.PolyData, points: np.ndarray, closed: bool = False) -> None:
    """Replace a polyline's geometry in place (same VTK object, so its actor keeps it)."""
    pts = pad3(points)
    cells = polyline_cells(pts.shape[0], closed)
    if mesh.n_points == pts.shape[0] and np.array_equal(mesh.lines, cells):
        mesh.points = pts
        return
    mesh.copy_from(polyline(pts, closed))


def grid_lines(grid: np.ndarray, closed_u: bool, closed_v: bool) -> np.ndarray:
    """Line cells for the rows and columns of a (nu, nv) grid of points (a control net)."""
    nu, nv = grid.shape[:2]
    index = np.arange(nu * nv).reshape(nu, nv)
    cells = []
    for i in range(nu):
        ids = np.append(index[i], index[i, 0]) if closed_v and nv > 2 else index[i]
        cells.append(np.concatenate([[ids.size], ids]))
    for j in range(nv):
        ids = np.append(index[:, j], index[0, j]) if closed_u and nu > 2 else index[:, j]
        cells.append(np.concatenate([[ids.size], ids]))
    return np.concatenate(cells)


def quad_faces(mu: int, mv: int) -> np.ndarray:
    """Face array of the quads of a (mu, mv) sample grid (points numbered row-major)."""
    i, j = np.meshgrid(np.arange(mu - 1), np.arange(mv - 1), indexing="ij")
    a = (i * mv + j).ravel()
    quads = np.column_stack([np.full(a.size, 4), a, a + mv, a + mv + 1, a + 1])
    return quads.ravel()


def grid_normals(values: np.ndarray) -> np.ndarray:
    """Unit normals (mu, mv, 3) of a sampled grid by central differences (cheap shading normals).
    Where the differences give none (a pole, where a whole row of samples is one point), the
    normal is the mean of its neighbours' (3 x 3), so that smooth shading has no dark spots."""
    n = np.cross(np.gradient(values, axis=0), np.gradient(values, axis=1))
    length = np.sqrt(np.einsum("...i,...i->...", n, n))[..., None]
    valid = length > 1e-300
    n = np.where(valid, n / np.where(valid, length, 1.0), 0.0)
    if not valid.all():
        padded = np.pad(n, ((1, 1), (1, 1), (0, 0)))
        mu, mv = n.shape[:2]
        around = sum(padded[i:i + mu, j:j + mv] for i in range(3) for j in range(3))
        size = np.sqrt(np.einsum("...i,...i->...", around, around))[..., None]
        filled = np.where(size > 1e-300, around / np.where(size > 1e-300, size, 1.0), 0.0)
        n = np.where(valid, n, filled)
    return n


def update_grid_normals(normals: np.ndarray, values: np.ndarray, rows: np.ndarray, cols: np.ndarray) -> None:
    """Recompute ``normals`` in place where samples ``rows x cols`` changed (a drag's block).

    Central differences reach one sample out and a missing normal (a pole) one more, so the block
    is widened by two on each side and computed with two more samples of context, giving the same
    values as a full recomputation."""
    if rows.size == 0 or cols.size == 0:
        return
    mu, mv = values.shape[:2]
    r0, r1 = max(int(rows.min()) - 2, 0), min(int(rows.max()) + 3, mu)
    c0, c1 = max(int(cols.min()) - 2, 0), min(int(cols.max()) + 3, mv)
    a0, a1 = max(r0 - 2, 0), min(r1 + 2, mu)
    b0, b1 = max(c0 - 2, 0), min(c1 + 2, mv)
    block = grid_normals(values[a0:a1, b0:b1])
    normals[r0:r1, c0:c1] = block[r0 - a0: r1 - a0, c0 - b0: c1 - b0]


def hull_mesh(hull: Hull) -> pv.PolyData:
    """A hull as a mesh: triangles for a polyhedron or polygon, a line, or a vertex."""
    verts = pad3(hull.vertices)
    if hull.kind in ("polyhedron", "polygon") and len(hull.triangles):
        faces = np.column_stack([np.full(len(hull.triangles), 3), hull.triangles]).ravel()
        return pv.PolyData(verts, faces=faces)
    if hull.kind == "segment":
        return polyline(verts)
    return pv.PolyData(verts)


#: at most this many points drawn as shaded spheres; more are drawn flat, as Rhino draws control
#: points (a sphere costs a fragment shader per pixel: a dense net's spheres were a fifth of its
#: still frame)
SPHERES_UP_TO = 2_000


def shade_points(actor: Any, shown: int, moving: bool, size: float | None = None) -> None:
    """Spheres for up to :data:`SPHERES_UP_TO` shown points, flat beyond; ``size`` pixels when
    given. Only still frames choose: while the user interacts :mod:`.quality` may have made
    every point flat."""
    if not moving:
        actor.GetProperty().SetRenderPointsAsSpheres(shown <= SPHERES_UP_TO)
        if size is not None:
            actor.GetProperty().SetPointSize(size)


def fit_marks(points: Any, lines: Any | None, shown: int, gap: float | None, moving: bool,
              point_base: float, line_base: float) -> None:
    """A point mesh's ``points`` actor shaded and sized, and its polygon's or net's ``lines``
    actor widened, for the ``gap`` between neighbours on the screen
    (:func:`~.screen_detail.neighbour_gap`); still frames only."""
    shade_points(points, shown, moving, fitted_point_size(gap, point_base))
    width = fitted_line_width(gap, line_base)
    if lines is not None and width is not None and not moving:
        lines.GetProperty().SetLineWidth(width)


def show_vertices(mesh: pv.PolyData, indices: np.ndarray | None) -> None:
    """Draw only the points ``indices`` of a point mesh (None: every point) by its vertex cells;
    the points themselves stay, so picking and in-place updates still see all of them."""
    count = mesh.n_points
    if indices is None:
        if mesh.n_verts == count:
            return
        indices = np.arange(count)
    cells = np.empty((len(indices), 2), dtype=np.int64)
    cells[:, 0], cells[:, 1] = 1, indices
    mesh.verts = cells.ravel()
