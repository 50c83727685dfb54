"""Exchange with other programs, chosen by the file's extension (pure Python: no Qt or VTK).

* ``.3dm``  Rhino / OpenNURBS through rhino3dm: curves and surfaces, exact, both ways
* ``.dxf``  DXF SPLINE entities through ezdxf: curves, exact, both ways
* ``.step`` / ``.stp``  STEP AP214 through OpenCASCADE (``OCP``): curves and surfaces, exact, both ways
* ``.igs`` / ``.iges``  IGES 5.3 (entities 126, 128) through OpenCASCADE: exact, both ways
* ``.svg``  curves in an orthographic view: exact for non-rational degree <= 3, else cubic
  Béziers within a stated tolerance (export only)

Meshes (STL, OBJ, PLY, glTF) need VTK and live in :mod:`app.scene.mesh_export`, whose
``export_design`` also handles every format here.

>>> report = export_design(design, "out.3dm")          # doctest: +SKIP
>>> design, skipped = import_design("drawing.dxf")     # doctest: +SKIP

Errors are :class:`ExchangeError` (a :class:`~core.errors.SplineError`) with one line naming the
file and the object; nothing is written unless the whole export succeeded, and an import
returns a new design, so the open one never changes.
"""
from __future__ import annotations

import os
from pathlib import Path

from core.design.model import Design

from .common import ExchangeError, ExportReport, ImportResult, MissingLibraryError
from .svg import SvgOptions

STEP_SUFFIXES = (".step", ".stp")
IGES_SUFFIXES = (".igs", ".iges")
EXPORT_SUFFIXES = (".3dm", ".dxf") + STEP_SUFFIXES + IGES_SUFFIXES + (".svg",)
IMPORT_SUFFIXES = (".3dm", ".dxf") + STEP_SUFFIXES + IGES_SUFFIXES

__all__ = ["EXPORT_SUFFIXES", "IMPORT_SUFFIXES", "ExchangeError", "ExportReport", "ImportResult",
           "MissingLibraryError", "SvgOptions", "export_design", "import_design"]


def _suffix(path: Path, allowed: tuple[str, ...], verb: str) -> str:
    suffix = path.suffix.lower()
    if suffix not in allowed:
        raise ExchangeError(f"{path}: cannot {verb} {suffix or 'files without an extension'}; "
                            f"known: {', '.join(allowed)}")
    return suffix


def export_design(design: Design, path: str | os.PathLike[str], object_name: str | None = None,
                  svg: SvgOptions | None = None) -> ExportReport:
    """Write ``design`` (or only its object ``object_name``) in the format of ``path``'s extension."""
    target = Path(path)
    suffix = _suffix(target, EXPORT_SUFFIXES, "export to")
    if suffix == ".3dm":
        from .rhino import export_3dm

        return export_3dm(design, target, object_name)
    if suffix == ".dxf":
        from .dxf import export_dxf

        return export_dxf(design, target, object_name)
    if suffix in STEP_SUFFIXES:
        from .step import export_step

        return export_step(design, target, object_name)
    if suffix in IGES_SUFFIXES:
        from .iges import export_iges

        return export_iges(design, target, object_name)
    from .svg import export_svg

    return export_svg(design, target, object_name, svg or SvgOptions())


def import_design(path: str | os.PathLike[str]) -> ImportResult:
    """A new design from a .3dm, .dxf, STEP or IGES file, and the file's objects that were skipped
    (name, why); for STEP and IGES also each face whose trimming was dropped."""
    source = Path(path)
    suffix = _suffix(source, IMPORT_SUFFIXES, "import")
    if suffix == ".3dm":
        from .rhino import import_3dm

        return import_3dm(source)
    if suffix in STEP_SUFFIXES:
        from .step import import_step

        return import_step(source)
    if suffix in IGES_SUFFIXES:
        from .iges import import_iges

        return import_iges(source)
    from .dxf import import_dxf

    return import_dxf(source)
