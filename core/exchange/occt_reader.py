"""Reading STEP and IGES files in a worker process, and the design made of what it read.

OCCT's readers are C++: a hostile file may crash the process or never end. The file is read in a
child Python (``python -c``, no fork of the editor) under a time limit and a memory limit; the
child writes the plain data (:class:`core.exchange.occt_document.Reading`, numpy arrays) to a
temporary pickle file. A child that crashes, overruns or fails ends in one :class:`ExchangeError`
line, and the editor stays up.

Every imported object then passes the checks of a design file (:func:`core.design.io.design_from_dict`:
the engine's rules and :mod:`core.design.limits`); an object that fails is listed as skipped with
the file's reason. Faces come in as their whole underlying surface; each dropped trimming is
listed too, as ``"<name> (trimming)"`` beside the skipped objects.
"""
from __future__ import annotations

import os
import pickle
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from core.design.io import design_from_dict, design_to_dict
from core.design.limits import MAX_OBJECTS
from core.design.model import PALETTE, CurveDisplay, CurveObject, Design, DesignObject, SurfaceDisplay, SurfaceObject
from core.errors import SplineError
from .common import ExchangeError, ImportResult
from .occt_knots import CurveData, curve_from_data, surface_from_data

TIME_LIMIT_S = 60.0
MEMORY_LIMIT = 8 * 2**30
FORMATS = {"step": "STEP", "iges": "IGES"}

_CHILD = ("import sys; from core.exchange.occt_reader import child_main; "
          "sys.exit(child_main(sys.argv[1], sys.argv[2], sys.argv[3]))")


# ---------------------------------------------------------------------------- child side
def _read_document(path: str, fmt: str) -> Any:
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
    doc = new_document()
    if not reader.Transfer(doc):
        raise ExchangeError(f"OpenCASCADE could not translate the {FORMATS[fmt]} file's shapes")
    return doc


def child_main(path: str, fmt: str, out: str) -> int:
    """Worker entry: read ``path`` and pickle a Reading (or an error line) to ``out``."""
    try:
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    except (ImportError, ValueError, OSError):
        pass
    try:
        from OCP.Standard import Standard_Failure

        from .occt_document import items_of_document

        try:
            result: Any = items_of_document(_read_document(path, fmt))
        except Standard_Failure as exc:
            result = ExchangeError(f"OpenCASCADE failed: {exc}")
    except (ExchangeError, MemoryError) as exc:
        result = ExchangeError(str(exc) or "out of memory")
    with open(out, "wb") as handle:
        pickle.dump(result, handle)
    return 0


# ---------------------------------------------------------------------------- parent side
def read_in_worker(path: Path, fmt: str, time_limit: float = TIME_LIMIT_S) -> Any:
    """The child's Reading of ``path``, or one ExchangeError line."""
    fd, name = tempfile.mkstemp(prefix="knotwork-occt-", suffix=".pickle")
    os.close(fd)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    try:
        try:
            proc = subprocess.run([sys.executable, "-c", _CHILD, str(path), fmt, name], env=env,
                                  stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                  timeout=time_limit)
        except subprocess.TimeoutExpired as exc:
            raise ExchangeError(f"{path}: reading the {FORMATS[fmt]} file took longer than {time_limit:g} s; "
                                f"stopped") from exc
        if proc.returncode != 0 or os.path.getsize(name) == 0:
            tail = proc.stderr.decode("utf-8", "replace").strip().splitlines()
            why = f"exit status {proc.returncode}" + (f": {tail[-1][:200]}" if tail else "")
            raise ExchangeError(f"{path}: the {FORMATS[fmt]} reader stopped ({why})")
        with open(name, "rb") as handle:
            result = pickle.load(handle)
    finally:
        os.unlink(name)
    if isinstance(result, ExchangeError):
        raise ExchangeError(f"{path}: {result}")
    return result


def _unique(name: str, used: set[str]) -> str:
    candidate, k = name, 2
    while candidate in used:
        candidate, k = f"{name} ({k})", k + 1
    used.add(candidate)
    return candidate


def _object(name: str, color: str, data: Any) -> DesignObject:
    if isinstance(data, CurveData):
        return CurveObject(name, curve_from_data(data), CurveDisplay(color=color))
    return SurfaceObject(name, surface_from_data(data), SurfaceDisplay(color=color))


def design_of_reading(reading: Any) -> ImportResult:
    """The design of a Reading: each object validated as a design file's, the rest skipped."""
    objects: list[DesignObject] = []
    skipped = list(reading.skipped)
    used: set[str] = set()
    for index, item in enumerate(reading.items):
        if len(objects) == MAX_OBJECTS:
            skipped.append((item.name, f"the file has more objects than the {MAX_OBJECTS} a design may hold"))
            break
        name = _unique(item.name.strip() or f"object {index + 1}", used)
        try:
            obj = _object(name, item.color or PALETTE[index % len(PALETTE)], item.data)
            design_from_dict(design_to_dict(Design((obj,))))      # the design file's rules and limits
        except (SplineError, ValueError) as exc:
            skipped.append((item.name, str(exc)))
            continue
        objects.append(obj)
    skipped += [(f"{name} (trimming)", why) for name, why in reading.dropped]
    return ImportResult(Design(tuple(objects)), tuple(skipped))


def import_occt(path: Path, fmt: str, time_limit: float = TIME_LIMIT_S) -> ImportResult:
    """Import a STEP (``fmt`` 'step') or IGES ('iges') file."""
    from .occt_geometry import ocp

    ocp(FORMATS[fmt], path)
    if not path.is_file():
        raise ExchangeError(f"{path}: no such file")
    return design_of_reading(read_in_worker(path, fmt, time_limit))
