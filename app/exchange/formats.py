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
# QFileDialog name filters
EXPORT_FILTER = ("Rhino 3dm (*.3dm);;DXF (*.dxf);;STEP (*.step *.stp);;IGES (*.igs *.iges);;"
                 "SVG (*.svg);;PDF (*.pdf);;STL mesh (*.stl);;"
                 "OBJ mesh (*.obj);;PLY mesh (*.ply);;glTF mesh (*.gltf)")
IMPORT_FILTER = ("Rhino 3dm, DXF, STEP or IGES (*.3dm *.dxf *.step *.stp *.igs *.iges);;Rhino 3dm (*.3dm);;"
                 "DXF (*.dxf);;STEP (*.step *.stp);;IGES (*.igs *.iges)")

__all__ = ["ALL_EXPORT_SUFFIXES", "EXPORT_FILTER", "IMPORT_FILTER", "IMPORT_SUFFIXES", "export_design",
           "import_design"]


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
