"""Export and import by file extension, for File › Export… / Import… and ``knotwork export``.

Exact formats (.3dm, .dxf, .svg) are written by :mod:`core.exchange`, PDF by
:mod:`app.exchange.pdf_export` (Qt), meshes (.stl, .obj, .ply, .gltf) by :mod:`app.scene.mesh_export`
(VTK). Importing is :func:`core.exchange.import_design`: it returns a new design and the skipped
objects, so the open document changes only when the caller adopts the result.
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Callable

from core.design.model import Design
from core.exchange import EXPORT_SUFFIXES, IMPORT_SUFFIXES, ExchangeError, ExportReport, SvgOptions, import_design
from core.exchange import export_design as export_exact

MESH_SUFFIXES = (".stl", ".obj", ".ply", ".gltf")
ALL_EXPORT_SUFFIXES = EXPORT_SUFFIXES + (".pdf",) + MESH_SUFFIXES

#: (name, suffixes, is a mesh) of every format File › Export… writes, in the dialog's order; the
#: dialog's filter and the action's tip (shown in Help › Mouse and Keys) are both made from it
EXPORT_FORMATS: tuple[tuple[str, tuple[str, ...], bool], ...] = (
    ("Rhino 3dm", (".3dm",), False), ("DXF", (".dxf",), False), ("STEP", (".step", ".stp"), False),
    ("IGES", (".igs", ".iges"), False), ("SVG", (".svg",), False), ("PDF", (".pdf",), False),
    ("STL", (".stl",), True), ("OBJ", (".obj",), True), ("PLY", (".ply",), True), ("glTF", (".gltf",), True))
#: the same for File › Import…
IMPORT_FORMATS: tuple[tuple[str, tuple[str, ...], bool], ...] = EXPORT_FORMATS[:4]


def _patterns(suffixes: tuple[str, ...]) -> str:
    return " ".join("*" + suffix for suffix in suffixes)


def _names(names: list[str]) -> str:
    """"A, B or C"."""
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]


def format_list(formats: tuple[tuple[str, tuple[str, ...], bool], ...]) -> str:
    """The formats as a sentence names them: "Rhino 3dm, DXF, STEP, IGES, SVG, PDF or a mesh
    (STL, OBJ, PLY, glTF)"."""
    exact = [name for name, _, mesh in formats if not mesh]
    meshes = [name for name, _, mesh in formats if mesh]
    return _names(exact + ([f"a mesh ({', '.join(meshes)})"] if meshes else []))


# QFileDialog name filters
EXPORT_FILTER = ";;".join(f"{name}{' mesh' if mesh else ''} ({_patterns(suffixes)})"
                          for name, suffixes, mesh in EXPORT_FORMATS)
IMPORT_FILTER = ";;".join(
    [f"{format_list(IMPORT_FORMATS)} ({_patterns(tuple(s for _, sx, _ in IMPORT_FORMATS for s in sx))})"]
    + [f"{name} ({_patterns(suffixes)})" for name, suffixes, _ in IMPORT_FORMATS])

__all__ = ["ALL_EXPORT_SUFFIXES", "EXPORT_FILTER", "EXPORT_FORMATS", "IMPORT_FILTER", "IMPORT_FORMATS",
           "IMPORT_SUFFIXES", "export_design", "format_list", "import_design"]


def export_design(design: Design, path: str | os.PathLike[str], object_name: str | None = None,
                  tolerance: float | None = None, svg: SvgOptions | None = None,
                  progress: Callable[[float], bool] | None = None) -> ExportReport:
    """Write ``design`` (or its object ``object_name``) in the format of ``path``'s extension.
    ``tolerance``: chordal tolerance of meshes; ``svg``: view and overlays of SVG and PDF;
    ``progress(fraction) -> keep going`` is called during mesh exports (the only slow ones)."""
    target = Path(path)
    suffix = target.suffix.lower()
    if suffix in MESH_SUFFIXES:
        from app.scene.mesh_export import export_mesh

        return export_mesh(design, target, object_name, tolerance, progress)
    if suffix == ".pdf":
        from .pdf_export import export_pdf

        return export_pdf(design, target, object_name, svg)
    if suffix not in EXPORT_SUFFIXES:
        raise ExchangeError(f"{target}: cannot export to {suffix or 'files without an extension'}; "
                            f"known: {', '.join(ALL_EXPORT_SUFFIXES)}")
    return export_exact(design, target, object_name, svg)
