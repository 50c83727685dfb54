"""Exchange with other programs, chosen by the file's extension (pure Python: no Qt or VTK).

* ``.3dm``  Rhino / OpenNURBS through rhino3dm: curves and surfaces, exact, both ways
* ``.dxf``  DXF SPLINE entities through ezdxf: curves, exact, both ways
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

EXPORT_SUFFIXES = (".3dm", ".dxf", ".svg")
IMPORT_SUFFIXES = (".3dm", ".dxf")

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
    from .svg import export_svg

    return export_svg(design, target, object_name, svg or SvgOptions())


def import_design(path: str | os.PathLike[str]) -> ImportResult:
    """A new design from a .3dm or .dxf file, and the file's objects that were skipped (name, why)."""
    source = Path(path)
    suffix = _suffix(source, IMPORT_SUFFIXES, "import")
    if suffix == ".3dm":
        from .rhino import import_3dm

        return import_3dm(source)
    from .dxf import import_dxf

    return import_dxf(source)
