"""Triangle meshes of surfaces and tubes for STL, OBJ, PLY and glTF, through VTK's writers.

The density comes from a chordal tolerance (:mod:`core.exchange.tessellation`); vertex normals
are the surfaces' exact unit normals (tubes: the tube filter's radial ones). All objects of the
selection are merged into one mesh. Curves are meshed only when shown as tubes.

:func:`app.exchange.formats.export_design` is the entry point that picks this module for mesh suffixes.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np
import pyvista as pv

from core.design.model import CurveObject, Design, DesignObject, SurfaceObject, tube_radii
from core.exchange import ExchangeError, ExportReport
from core.exchange.common import select_objects, write_atomically
from core.exchange.tessellation import circle_sides, surface_parameters
from core.geometry.sampling import sample_parameters

from .meshes import polyline, quad_faces

RELATIVE_TOLERANCE = 1e-3
ROWS_PER_BLOCK = 64          # a fine surface is evaluated in blocks of u rows, reporting progress
Progress = Callable[[float], bool]      # fraction done in [0, 1] -> False to cancel


class ExportCancelled(ExchangeError):
    """The export was cancelled through its progress callback; nothing was written."""


def surface_mesh(obj: SurfaceObject, tolerance: float, done: Callable[[float], None] | None = None
                 ) -> pv.PolyData:
    """Triangles of a surface within ``tolerance``; ``done(fraction)`` after each block of rows."""
    s = obj.surface
    u, v = surface_parameters(s, tolerance)
    points, normals = [], []
    for start in range(0, u.size, ROWS_PER_BLOCK):
        rows = u[start:start + ROWS_PER_BLOCK]
        points.append(s.evaluate(rows, v).reshape(-1, 3))
        normals.append(s.normals(rows, v).reshape(-1, 3))
        if done is not None:
            done(min(start + ROWS_PER_BLOCK, u.size) / u.size)
    mesh = pv.PolyData(np.concatenate(points), faces=quad_faces(u.size, v.size))
    mesh.point_data["Normals"] = np.concatenate(normals)
    mesh = mesh.triangulate()
    mesh.point_data.active_normals_name = "Normals"      # the writers save the active normals
    return mesh


def tube_mesh(obj: CurveObject, tolerance: float) -> pv.PolyData:
    params = sample_parameters(obj.curve, tolerance=tolerance)
    radii = tube_radii(obj, params)
    line = polyline(obj.curve.evaluate(params))
    line.point_data["radius"] = radii
    tube = line.tube(scalars="radius", absolute=True, n_sides=circle_sides(float(radii.max()), tolerance),
                     capping=True)
    tube = tube.triangulate()
    tube.point_data["Normals"] = tube.point_data.pop("TubeNormals")     # the filter's radial normals
    tube.point_data.pop("radius", None)
    tube.point_data.active_normals_name = "Normals"
    return tube


def object_mesh(obj: DesignObject, tolerance: float, done: Callable[[float], None] | None = None
                ) -> pv.PolyData | None:
    if not obj.directions:                          # a point object has no mesh
        return None
    if len(obj.directions) == 2:
        return surface_mesh(obj, tolerance, done)
    if obj.display.tube_radius > 0 or obj.display.radii is not None:
        return tube_mesh(obj, tolerance)
    return None


def design_size(objects: tuple[DesignObject, ...]) -> float:
    pts3 = np.concatenate([o.points3d() for o in objects])
    return float(np.linalg.norm(pts3.max(axis=0) - pts3.min(axis=0))) or 1.0


def _write_gltf(meshes: list[pv.PolyData], path: Path) -> None:
    """One glTF mesh per object. VTK's writer wants a multiblock of multiblocks (a flat one
    crashes it), so each object's mesh goes in a block of its own."""
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    from vtkmodules.vtkIOGeometry import vtkGLTFWriter

    scene = vtkMultiBlockDataSet()
    scene.SetNumberOfBlocks(len(meshes))
    for index, mesh in enumerate(meshes):
        block = vtkMultiBlockDataSet()
        block.SetNumberOfBlocks(1)
        block.SetBlock(0, mesh)
        scene.SetBlock(index, block)
    writer = vtkGLTFWriter()
    writer.SetFileName(str(path))
    writer.SetInlineData(True)          # one self-contained file, buffers base64 inside
    writer.SetSaveNormal(True)
    writer.SetInputData(scene)
    writer.Write()


def export_mesh(design: Design, path: Path, object_name: str | None = None,
                tolerance: float | None = None, progress: Progress | None = None) -> ExportReport:
    """Write the surfaces and tubes of ``design`` as one triangle mesh within ``tolerance``
    (default 1e-3 of the selection's size). ``progress(fraction)`` is called as the work goes
    on (for a progress dialog); when it returns False the export stops with
    :class:`ExportCancelled` and writes nothing."""
    objects = select_objects(design, path, object_name)
    if not objects:
        raise ExchangeError(f"{path}: nothing to export: the design has no objects")
    tol = tolerance if tolerance is not None else RELATIVE_TOLERANCE * design_size(objects)
    meshes, exported, skipped = [], [], []
    for index, obj in enumerate(objects):
        def done(fraction: float, index: int = index) -> None:
            if progress is not None and not progress((index + fraction) / len(objects)):
                raise ExportCancelled(f"{path}: export cancelled; nothing was written")

        try:
            mesh = object_mesh(obj, tol, done)
        except ExportCancelled:
            raise
        except ValueError as exc:               # SplineError included: a tolerance out of range
            raise ExchangeError(f"{path}: object {obj.name!r}: {exc}") from exc
        done(1.0)
        if mesh is None:
            skipped.append((obj.name, "a curve without a tube radius has no surface to mesh"))
            continue
        meshes.append(mesh)
        exported.append(obj.name)
    if not meshes:
        raise ExchangeError(f"{path}: nothing to export: no surface or tube in the selection")
    merged = pv.merge(meshes, merge_points=False) if len(meshes) > 1 else meshes[0]
    if path.suffix.lower() == ".gltf":
        write_atomically(path, lambda tmp: _write_gltf(meshes, tmp))
    else:
        write_atomically(path, lambda tmp: merged.save(str(tmp), binary=path.suffix.lower() != ".obj"))
    note = f"{merged.n_cells} triangles, {merged.n_points} vertices"
    return ExportReport(path, path.suffix.lower()[1:].upper() + " mesh", tuple(exported), tuple(skipped), tol, (note,))
