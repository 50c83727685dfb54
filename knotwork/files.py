"""Reading the current design and moving it in and out of files: ``open``, ``new``, ``save``,
``export``; ``undo`` / ``redo`` / ``step`` on its history."""
from __future__ import annotations

import os
from contextlib import contextmanager
from typing import Any, Iterator

from core import BSplineCurve, BSplineSurface
from core.design.io import load_design, object_to_dict, save_design
from core.design.model import Design, DesignObject
from core.errors import SplineError

from .objects import ObjectRef, find
from .session import MemorySession, current


def design() -> Design:
    """The current design (an immutable value)."""
    return current().design()


def names() -> list[str]:
    """The objects' names, in design order."""
    return current().design().names()


def get(obj: ObjectRef) -> DesignObject:
    """The object (name, geometry, display) as an immutable value."""
    return find(current(), obj)[1]


def curve(obj: ObjectRef) -> BSplineCurve:
    """The object's :class:`~core.BSplineCurve` (evaluate it, measure it, …)."""
    value = get(obj)
    if len(value.directions) != 1:
        raise SplineError(f"object: {value.name} is a {value.kind}, not a curve")
    return value.geometry


def surface(obj: ObjectRef) -> BSplineSurface:
    """The object's :class:`~core.BSplineSurface`."""
    value = get(obj)
    if len(value.directions) != 2:
        raise SplineError(f"object: {value.name} is a {value.kind}, not a surface")
    return value.geometry


def data(obj: ObjectRef) -> dict[str, Any]:
    """The object in its design-file form (plain lists and numbers), as ``add_object`` takes it."""
    return object_to_dict(get(obj))


def open(path: str | os.PathLike[str]) -> None:
    """Make the design in ``path`` the current one (outside the editor: its history starts anew)."""
    s = current()
    if not isinstance(s, MemorySession):
        raise SplineError("open: in the editor, use File › Open (the console edits the open design)")
    s.load(load_design(path))


def new() -> None:
    """Start an empty design (outside the editor)."""
    s = current()
    if not isinstance(s, MemorySession):
        raise SplineError("new: in the editor, use File › New")
    s.load(Design())


def save(path: str | os.PathLike[str]) -> None:
    """Write the current design as a design file (atomically, the old file kept as .bak)."""
    save_design(current().design(), path)


def export(path: str | os.PathLike[str], object: str | None = None, tolerance: float | None = None) -> list[str]:
    """Write the design (or one object) as .step, .igs, .3dm, .dxf, .svg, .pdf, .stl, .obj, .ply or
    .gltf, by the extension (as ``knotwork export``); returns the export report's lines."""
    from app.exchange.formats import export_design  # meshes and PDF need VTK / Qt: load on use

    report = export_design(current().design(), path, object, tolerance)
    return list(report.lines())


def undo(times: int = 1) -> None:
    """Undo the last ``times`` steps (as Edit › Undo)."""
    current().undo(times)


def mark(text: str = "") -> None:
    """An undo step that changes nothing: the echo writes it for an editor command that left the
    design as it was, so the undos after it count the same steps."""
    current().mark(text)


def redo(times: int = 1) -> None:
    """Redo ``times`` undone steps."""
    current().redo(times)


@contextmanager
def step(text: str = "Script") -> Iterator[None]:
    """Everything done inside the ``with`` block is one undo step (undone whole on an error).

    >>> with knotwork.step("Two knots"):
    ...     knotwork.insert_knot("seed cubic", 0.3)
    ...     knotwork.insert_knot("seed cubic", 0.6)
    """
    with current().step(text):
        yield


def set_tolerance(value: float) -> None:
    """The largest deviation a knot removal or degree reduction may cause (Curve › Set Tolerance…)."""
    number = float(value)
    if not number >= 0:
        raise SplineError(f"tolerance: must be a number >= 0, got {value!r}")
    current().tolerance = number

