"""Reading STEP and IGES files in a worker process, and the design made of what it read.

OCCT's readers are C++: a hostile file may crash the process or never end. The file is read in a
worker process under a time limit and a memory limit (:mod:`core.exchange.occt_worker`: forked
from an OCP-loaded caller on the single-threaded command line, from a fork server in the editor);
the worker hands back plain data (:class:`core.exchange.occt_document.Reading`, numpy arrays). A
worker that crashes, overruns or fails ends in one :class:`ExchangeError` line, and the editor
stays up.

Every imported object then passes the checks of a design file (:func:`core.design.io.design_from_dict`:
the engine's rules and :mod:`core.design.limits`); an object that fails is listed as skipped with
the file's reason. Faces keep their trim loops (:mod:`core.exchange.trim_import`); a face whose
loops could not be kept comes in as its whole surface, and those faces are named in one note.
"""
from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from typing import Any

from core.design.io import design_from_dict, design_to_dict
from core.design.limits import MAX_OBJECTS
from core.design.model import (
    PALETTE,
    CurveDisplay,
    CurveObject,
    Design,
    DesignObject,
    PointDisplay,
    PointObject,
    SurfaceDisplay,
    SurfaceObject,
)
from core.errors import SplineError

from .common import ExchangeError, ImportResult
from .occt_errors import is_occt_error, overflowing_real, plain_reason
from .occt_knots import CurveData, curve_from_data, surface_from_data
from .occt_worker import run_in_worker

TIME_LIMIT_S = 60.0
MEMORY_LIMIT = 8 * 2**30
FORMATS = {"step": "STEP", "iges": "IGES"}


# ---------------------------------------------------------------------------- child side
def _read_document(path: str, fmt: str) -> tuple[Any, Any]:
    """The XCAF document of the file and (IGES) the predicate of blanked shapes."""
    from OCP.IFSelect import IFSelect_ReturnStatus

    from .occt_document import new_document

    if fmt == "step":
        from OCP.STEPCAFControl import STEPCAFControl_Reader as Reader
    else:
        from OCP.IGESCAFControl import IGESCAFControl_Reader as Reader
    reader = Reader()
    if fmt == "iges":
        from OCP.Interface import Interface_Static

        # OCCT splits IGES B-splines at C0 knots by default (a C0 circle came back as four arcs)
        Interface_Static.SetIVal_s("read.iges.bspline.continuity", 0)
    reader.SetNameMode(True)
    reader.SetColorMode(True)
    if reader.ReadFile(path) != IFSelect_ReturnStatus.IFSelect_RetDone:
        raise ExchangeError(f"not a readable {FORMATS[fmt]} file")
    if reader.NbRootsForTransfer() == 0:
        raise ExchangeError(f"not a readable {FORMATS[fmt]} file (it holds no entity OpenCASCADE can read)")
    doc = new_document()
    try:
        translated = reader.Transfer(doc)
    except Exception as exc:
        if not is_occt_error(exc):
            raise
        translated = False
    if not translated:
        raise ExchangeError(f"not importable: {failing_root(path, fmt)}")
    return doc, (_blank_status(reader) if fmt == "iges" else None)


def _blank_status(reader: Any) -> Any:
    """Whether the IGES entity a shape was read from is blanked (its directory entry's blank
    status 01): OCCT's IGES reader does not carry it into XCAF's visibility."""
    work_session = reader.WS()
    transfer = work_session.TransferReader()

    def blanked(shape: Any) -> bool:
        _ = work_session                      # keep the session (and its transfer reader) alive
        # mode 1: the entity the shape came from (a face's 128 surface); 3: its root (the 144 around it)
        entities = (transfer.EntityFromShapeResult(shape, mode) for mode in (1, 3))
        return any(e is not None and getattr(e, "BlankStatus", lambda: 0)() == 1 for e in entities)
    return blanked


def failing_root(path: str, fmt: str) -> str:
    """Which entity OCCT cannot translate, in words: each root read again on its own, the first
    that fails named (IGES by its directory entry number, STEP by its #label)."""
    if fmt == "step":
        from OCP.STEPControl import STEPControl_Reader as Plain
    else:
        from OCP.IGESControl import IGESControl_Reader as Plain
    reader = Plain()
    reader.ReadFile(path)
    for index in range(1, reader.NbRootsForTransfer() + 1):
        try:
            if reader.TransferOneRoot(index):
                continue
            reason = "OpenCASCADE could not translate it"
        except Exception as exc:
            if not is_occt_error(exc):
                raise
            reason = plain_reason(exc)
        entity = reader.RootForTransfer(index)
        kind = entity.DynamicType().Name()
        model = reader.Model()
        if hasattr(model, "DNum"):
            return f"entity DE {model.DNum(entity)} ({kind.removeprefix('IGESGeom_').lower()}): {reason}"
        return f"entity {index} ({kind.removeprefix('Step')}): {reason}"
    return "OpenCASCADE could not translate the file's entities"


def read_file(path: str, fmt: str) -> Any:
    """Worker side: the Reading of ``path`` (or one ExchangeError line)."""
    from .occt_geometry import ocp

    ocp(FORMATS[fmt])                       # a broken install: the line that names the package
    from .occt_document import EMPTY_SHAPE, items_of_document

    try:
        doc, blanked = _read_document(path, fmt)
        reading = items_of_document(doc, blanked=blanked)
        if fmt == "iges":
            reading.skipped += dropped_iges_roots(path, doc)
    except Exception as exc:                # OCP's exceptions derive from Exception, not Standard_Failure
        if not is_occt_error(exc):
            raise
        raise ExchangeError(f"not importable: {plain_reason(exc)}") from None
    if not reading.items and all(why == EMPTY_SHAPE for _, why in reading.skipped):
        # OCCT drops an entity it cannot build (a decreasing knot vector, say) without a message
        raise ExchangeError(f"OpenCASCADE translated none of the {FORMATS[fmt]} file's shapes")
    return reading


def dropped_iges_roots(path: str, doc: Any) -> list[tuple[str, str]]:
    """The IGES entities OCCT dropped without a word (a B-spline with decreasing knots, say):
    fewer top-level shapes than root entities, each root read again on its own, those that
    give no shape named by their directory entry number."""
    from OCP.collections import Sequence_TDF_Label
    from OCP.IGESControl import IGESControl_Reader
    from OCP.XCAFDoc import XCAFDoc_DocumentTool

    labels = Sequence_TDF_Label()
    XCAFDoc_DocumentTool.ShapeTool_s(doc.Main()).GetFreeShapes(labels)
    reader = IGESControl_Reader()
    reader.ReadFile(path)
    roots = reader.NbRootsForTransfer()
    if labels.Length() >= roots:
        return []
    model, dropped = reader.Model(), []
    for index in range(1, roots + 1):
        before = reader.NbShapes()
        try:
            reader.TransferOneRoot(index)
        except Exception as exc:
            if not is_occt_error(exc):
                raise
        if reader.NbShapes() == before:
            entity = reader.RootForTransfer(index)
            kind = entity.DynamicType().Name().removeprefix("IGESGeom_").lower()
            dropped.append((f"entity DE {model.DNum(entity)} ({kind})",
                            "OpenCASCADE could not build its geometry from the file (nothing of it came through)"))
    return dropped


# ---------------------------------------------------------------------------- parent side
def read_in_worker(path: Path, fmt: str, time_limit: float = TIME_LIMIT_S, method: str | None = None) -> Any:
    """The worker's Reading of ``path``, or one ExchangeError line naming the file."""
    try:
        # absolute: the worker's working directory is not the caller's
        return run_in_worker(read_file, (os.path.abspath(path), fmt), time_limit, MEMORY_LIMIT, FORMATS[fmt], method)
    except ExchangeError as exc:
        raise type(exc)(f"{path}: {exc}") from None


def _unique(name: str, used: set[str]) -> str:
    candidate, k = name, 2
    while candidate in used:
        candidate, k = f"{name} ({k})", k + 1
    used.add(candidate)
    return candidate


def _object(name: str, color: str, data: Any, trim: Any = None, visible: bool = True
            ) -> tuple[DesignObject, str | None]:
    """The design object of one item and, for a face whose loops break a rule, why its trim was
    not kept (the whole surface is imported then)."""
    from .occt_document import PointData

    if isinstance(data, CurveData):
        return CurveObject(name, curve_from_data(data), CurveDisplay(color=color, visible=visible)), None
    if isinstance(data, PointData):
        return PointObject(name, data.location, PointDisplay(color=color, visible=visible)), None
    plain = SurfaceObject(name, surface_from_data(data), SurfaceDisplay(color=color, visible=visible))
    if trim is None:
        return plain, None
    from .trim_import import trimmed_of_data

    try:
        return trimmed_of_data(plain, trim), None
    except SplineError as exc:
        return plain, str(exc)


def design_of_reading(reading: Any) -> ImportResult:
    """The design of a Reading: each object validated as a design file's, the rest skipped."""
    objects: list[DesignObject] = []
    skipped = list(reading.skipped)
    dropped = list(reading.dropped)
    used: set[str] = set()
    for index, item in enumerate(reading.items):
        if len(objects) == MAX_OBJECTS:
            skipped.append((item.name, f"the file has more objects than the {MAX_OBJECTS} a design may hold"))
            break
        name = _unique(item.name.strip() or f"object {index + 1}", used)
        try:
            obj, untrimmed = _object(name, item.color or PALETTE[index % len(PALETTE)], item.data,
                                     getattr(item, "trim", None), getattr(item, "visible", True))
            design_from_dict(design_to_dict(Design((obj,))))      # the design file's rules and limits
        except (SplineError, ValueError) as exc:
            skipped.append((item.name, str(exc)))
            continue
        objects.append(obj)
        if untrimmed:
            dropped.append((name, untrimmed))
    from .trim_import import trims_not_kept

    notes = trims_not_kept(dropped)
    return ImportResult(Design(tuple(objects)), tuple(skipped), notes)


def check_ocp(fmt: str, path: Path) -> None:
    """A MissingLibraryError line where OCP is not installed, without importing it here (~1.6 s
    the caller need not spend: the worker imports it). Where it is loaded already, import it."""
    from .occt_geometry import ocp

    if "OCP" in sys.modules:
        ocp(fmt, path)
        return
    try:
        found = importlib.util.find_spec("OCP") is not None
    except (ImportError, ValueError):
        found = False
    if not found:
        ocp(fmt, path)


def precheck(path: Path, fmt: str) -> None:
    """Refuse at once, in words, what OCCT cannot read: an empty file, and a real beyond the
    largest double (OCCT reads it as infinity, then loops for ever on an IGES line or makes NaN
    points of a STEP knot)."""
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ExchangeError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if not data.strip():
        raise ExchangeError(f"{path}: not a readable {FORMATS[fmt]} file (it is empty)")
    where = overflowing_real(data.decode("latin-1"), fmt)
    if where is not None:
        raise ExchangeError(f"{path}: not importable: {where}")


def import_occt(path: Path, fmt: str, time_limit: float = TIME_LIMIT_S, method: str | None = None) -> ImportResult:
    """Import a STEP (``fmt`` 'step') or IGES ('iges') file; ``method`` starts the worker
    (:func:`core.exchange.occt_worker.start_method` by default)."""
    check_ocp(FORMATS[fmt], path)
    if not path.is_file():
        raise ExchangeError(f"{path}: no such file")
    precheck(path, fmt)
    return design_of_reading(read_in_worker(path, fmt, time_limit, method))
