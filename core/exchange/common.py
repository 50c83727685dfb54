"""What every exchange format shares: reports, errors, object selection, atomic writes and the
Knotwork metadata that lets a design survive a trip through a foreign file unchanged."""
from __future__ import annotations

import contextlib
import contextvars
import json
import os
import tempfile
import threading
from collections.abc import Iterator
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, Callable, TypeVar

import numpy as np

from core.design.io import object_to_dict
from core.design.model import (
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
from core.geometry.curve import BSplineCurve
from core.geometry.knots import generate_knots
from core.geometry.surface import BSplineSurface

METADATA_KEY = "knotwork"


class ExchangeError(SplineError):
    """A file cannot be exported or imported; the message names the file and, where there is
    one, the object."""


class MissingLibraryError(ExchangeError):
    """The optional library a format needs is not installed."""


class Cancelled(ExchangeError):
    """The user cancelled the read or the write (see :func:`cancellable`): nothing changed."""


class ImportCancelled(Cancelled):
    """The user cancelled the read; nothing was imported."""


class CancelToken:
    """A flag another thread sets to stop a read (the editor's Cancel button): a reader in a
    worker process is killed at once, see :func:`cancellable`."""

    def __init__(self) -> None:
        self._event = threading.Event()

    def cancel(self) -> None:
        self._event.set()

    @property
    def cancelled(self) -> bool:
        return self._event.is_set()


_CANCEL: contextvars.ContextVar[CancelToken | None] = contextvars.ContextVar("knotwork_cancel", default=None)


@contextlib.contextmanager
def cancellable(token: CancelToken) -> Iterator[CancelToken]:
    """``with cancellable(token): import_design(path)``: the reads inside stop (ImportCancelled)
    once ``token.cancel()`` is called, from any thread."""
    reset = _CANCEL.set(token)
    try:
        yield token
    finally:
        _CANCEL.reset(reset)


def cancel_requested() -> bool:
    """Whether the read running in this context was cancelled."""
    token = _CANCEL.get()
    return token is not None and token.cancelled


@dataclass(frozen=True)
class ExportReport:
    """What an export wrote: the objects, the ones left out (with the reason) and the tolerance
    of the approximation (``None`` when the format holds the geometry exactly)."""

    path: Path
    format: str
    exported: tuple[str, ...]
    skipped: tuple[tuple[str, str], ...] = ()
    tolerance: float | None = None
    notes: tuple[str, ...] = ()

    def lines(self) -> list[str]:
        exact = "exact" if self.tolerance is None else f"within {self.tolerance:.3g} (chordal)"
        out = [f"wrote {self.path} ({self.format}, {len(self.exported)} object(s), {exact})"]
        out += [f"{self.path}: object {name!r} skipped: {why}" for name, why in self.skipped]
        return out + [f"{self.path}: {note}" for note in self.notes]


class ImportResult(tuple):
    """An imported design and the objects of the file that were not imported (name, reason);
    it unpacks as ``design, skipped``. ``notes`` lists what the import mended or ignored (a name
    shortened or made unique, a domain rescaled, metadata that did not validate, the reader's
    warnings, each said once)."""

    _notes: tuple[str, ...]

    def __new__(cls, design: Design, skipped: tuple[tuple[str, str], ...],
                notes: tuple[str, ...] = ()) -> "ImportResult":
        self = super().__new__(cls, (design, tuple(skipped)))
        self._notes = tuple(notes)
        return self

    @property
    def design(self) -> Design:
        return self[0]

    @property
    def skipped(self) -> tuple[tuple[str, str], ...]:
        return self[1]

    @property
    def notes(self) -> tuple[str, ...]:
        return self._notes


def require(module: str, fmt: str, path: Path | None = None) -> Any:
    """Import an optional library, or say in one line how to get it."""
    try:
        return __import__(module)
    except ImportError as exc:
        where = f"{path}: " if path is not None else ""
        raise MissingLibraryError(f"{where}{fmt} files need the Python package {module}: "
                                  f"pip install 'knotwork[exchange]'") from exc


def select_objects(design: Design, path: Path, object_name: str | None) -> tuple[DesignObject, ...]:
    if object_name is None:
        return design.objects
    chosen = tuple(o for o in design.objects if o.name == object_name)
    if not chosen:
        names = ", ".join(repr(o.name) for o in design.objects) or "none"
        raise ExchangeError(f"{path}: object {object_name!r}: no such object (the design has {names})")
    return chosen


def write_atomically(path: Path, write: Callable[[Path], object]) -> None:
    """Let ``write`` produce the file under a temporary name beside ``path``, then rename it:
    a failed export leaves no half-written file and keeps an older one intact."""
    if not path.parent.is_dir():
        raise ExchangeError(f"{path}: folder {path.parent} does not exist")
    fd, name = tempfile.mkstemp(prefix=".knotwork-", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(name)
    try:
        write(tmp)
        if cancel_requested():                # the editor's Cancel: the older file stays as it was
            raise Cancelled(f"{path}: export cancelled; nothing was written")
        os.chmod(tmp, _file_mode(path))      # mkstemp's 0600 would make the export private
        os.replace(tmp, path)
    except OSError as exc:
        raise ExchangeError(f"{path}: cannot write: {exc.strerror or exc}") from exc
    finally:
        tmp.unlink(missing_ok=True)


def _file_mode(path: Path) -> int:
    """The mode of the file being replaced, else what a new file gets under the umask."""
    if path.exists():
        return path.stat().st_mode & 0o777
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


# ---------------------------------------------------------------------------- metadata
def metadata_of(obj: DesignObject) -> str:
    """JSON of what a foreign format has no field for: the Knotwork name, the dimension of a
    curve, the modes (a 'closed' Knotwork object is stored wrapped) and the display settings."""
    data = object_to_dict(obj)
    if isinstance(obj, PointObject):            # the location is the file's own point
        return json.dumps({"name": obj.name, "type": "point", "display": data["display"]}, separators=(",", ":"))
    keep = {"name": obj.name, "type": data["type"], "mode": data["mode"], "display": data["display"]}
    if "weights" in data:       # homogeneous storage (w x) / w may differ from x in the last bit
        keep["points"] = data["control_points"]
    if isinstance(obj, CurveObject):
        keep["dimension"] = obj.curve.dimension
        keep["outer_knots"] = [float(obj.curve.knots[0]), float(obj.curve.knots[-1])]
        keep["knots_given"] = not obj.curve.knots_generated
    else:
        keep["outer_knots"] = [[float(k[0]), float(k[-1])] for k in obj.surface.knots]
        keep["knots_given"] = [not g for g in obj.surface.knots_generated]
    return json.dumps(keep, separators=(",", ":"))


MODES = ("open", "clamped", "closed")


def _is_mode(value: Any) -> bool:
    return isinstance(value, str) and value in MODES


def _is_outer_pair(value: Any) -> bool:
    return (isinstance(value, list) and len(value) == 2 and all(
        isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x) for x in value)
        and value[0] <= value[1])


def _is_points(value: Any) -> bool:
    try:
        array = np.asarray(value, float)
    except (TypeError, ValueError, OverflowError, RecursionError):
        return False
    return array.ndim in (2, 3) and array.shape[-1] in (2, 3) and bool(np.isfinite(array).all())


#: each metadata field: (the rule, a predicate per object kind)
_FIELDS: dict[str, tuple[str, dict[str, Callable[[Any], bool]]]] = {
    "name": ("must be a non-empty string", {k: lambda v: isinstance(v, str) and bool(v.strip())
                                            for k in ("curve", "surface", "point")}),
    "mode": ("must be a mode (open, clamped, closed), two for a surface",
             {"curve": _is_mode, "surface": lambda v: isinstance(v, list) and len(v) == 2 and all(map(_is_mode, v))}),
    "display": ("must be an object of display settings", {k: lambda v: isinstance(v, dict)
                                                          for k in ("curve", "surface", "point")}),
    "points": ("must be a list of finite points", {k: _is_points for k in ("curve", "surface")}),
    "dimension": ("must be 2 or 3", {"curve": lambda v: type(v) is int and v in (2, 3)}),
    "outer_knots": ("must be two finite knots, a pair per direction for a surface",
                    {"curve": _is_outer_pair,
                     "surface": lambda v: isinstance(v, list) and len(v) == 2 and all(map(_is_outer_pair, v))}),
    "knots_given": ("must be true or false, two for a surface",
                    {"curve": lambda v: isinstance(v, bool),
                     "surface": lambda v: isinstance(v, list) and len(v) == 2 and all(isinstance(x, bool) for x in v)}),
}


def checked_metadata(text: Any, kind: str) -> tuple[dict[str, Any], list[str]]:
    """The metadata written by :func:`metadata_of`, validated like a file: each field that breaks
    its rule is dropped with a note (the geometry is kept); {} when absent, foreign or of another
    kind. Deep nesting, huge numbers and wrong types are notes, never exceptions."""
    if not text or not isinstance(text, str):
        return {}, []
    try:
        data = json.loads(text)
    except RecursionError:
        return {}, [f"Knotwork metadata nested too deeply ({len(text):,} characters); ignored"]
    except ValueError:
        return {}, []
    if not (isinstance(data, dict) and data.get("type") == kind):
        return {}, []
    kept: dict[str, Any] = {"type": kind}
    notes: list[str] = []
    for key, value in data.items():
        if key not in _FIELDS:
            continue
        rule, tests = _FIELDS[key]
        test = tests.get(kind)
        try:
            ok = test is not None and bool(test(value))
        except (TypeError, ValueError, OverflowError, RecursionError):
            ok = False
        if ok:
            kept[key] = value
        elif test is not None:
            notes.append(f"Knotwork metadata field {key!r} ignored: it {rule}, got {_shown(value)}")
    return kept, notes


def _shown(value: Any) -> str:
    from core.design.json_text import shown

    try:
        return shown(value)
    except RecursionError:
        return "a deeply nested value"


def parse_metadata(text: str | None, kind: str) -> dict[str, Any]:
    """The valid fields of the metadata (see :func:`checked_metadata`), without the notes."""
    return checked_metadata(text, kind)[0]


Display = TypeVar("Display", CurveDisplay, SurfaceDisplay, PointDisplay)


def display_from(cls: type[Display], metadata: dict[str, Any], color: str, notes: list[str] | None = None
                 ) -> Display:
    """Display settings from the metadata with the file's colour; a file without them gets the
    defaults. Settings that do not validate fall back to the defaults rather than refusing the
    geometry (the import's admission then checks them against the file format)."""
    names = {f.name for f in fields(cls)}
    display = metadata.get("display")
    try:
        args = {k: v for k, v in dict(display if isinstance(display, dict) else {}).items() if k in names}
        if args.get("radii") is not None:
            args["radii"] = tuple(float(r) for r in args["radii"])
        args["color"] = color
        return cls(**args)
    except (SplineError, TypeError, ValueError, OverflowError, RecursionError) as exc:
        if notes is not None:
            notes.append(f"Knotwork display settings ignored ({_shown(str(exc))}); the defaults are used")
        return cls(color=color)


def curve_object(name: str, curve: BSplineCurve, metadata: dict[str, Any], color: str,
                 notes: list[str] | None = None) -> CurveObject:
    display = display_from(CurveDisplay, metadata, color, notes)
    try:
        return CurveObject(name, curve, display)
    except (SplineError, TypeError):                  # per-point radii of another point count (edited elsewhere)
        return CurveObject(name, curve, CurveDisplay(color=color))


def surface_object(name: str, surface: BSplineSurface, metadata: dict[str, Any], color: str,
                   notes: list[str] | None = None) -> SurfaceObject:
    return SurfaceObject(name, surface, display_from(SurfaceDisplay, metadata, color, notes))


def point_object(name: str, location: Any, metadata: dict[str, Any], color: str,
                 notes: list[str] | None = None) -> PointObject:
    """A point object read from a file (its location, the file's colour, Knotwork's display
    settings where the metadata has them)."""
    x, y, z = (float(c) for c in location)
    return PointObject(name, (x, y, z), display_from(PointDisplay, metadata, color, notes))


def hex_color(rgb: tuple[int, int, int]) -> str:
    return "#{:02x}{:02x}{:02x}".format(*(int(c) for c in rgb))


def rgb_of(color: str) -> tuple[int, int, int]:
    return int(color[1:3], 16), int(color[3:5], 16), int(color[5:7], 16)


# ---------------------------------------------------------------------------- structure
def _is_clamped(full: np.ndarray, p: int) -> bool:
    return bool(np.all(full[:p + 1] == full[0]) and np.all(full[-p - 1:] == full[-1]))


def wraps(points: np.ndarray, p: int, axis: int = 0) -> bool:
    """Whether the last ``p`` rows (along ``axis``) of stored points repeat the first ``p``."""
    count = points.shape[axis]
    first, last = np.take(points, range(p), axis), np.take(points, range(count - p, count), axis)
    return count > 2 * p and np.array_equal(first, last)


def mode_and_count(full: np.ndarray, p: int, count: int, closable: bool, wanted: str | None
                   ) -> tuple[str, int]:
    """Mode and user point count of one direction: closed when the file's object is periodic
    (or was exported closed: OpenNURBS calls no degree-1 object periodic) and its points wrap,
    else the exported mode when there is one, else clamped or open by the end knots."""
    if closable and count > 2 * p:
        return "closed", count - p
    if wanted in ("clamped", "open"):
        return wanted, count
    return ("clamped" if _is_clamped(full, p) else "open"), count


def knots_or_generated(full: np.ndarray, count: int, p: int, mode: str, given: bool = False) -> np.ndarray | None:
    """None where the file's knots are the ones the mode generates (the outer two aside), unless
    the metadata says the Knotwork object had them ``given`` explicitly."""
    if given:
        return full
    stored = count + p if mode == "closed" else count
    generated = generate_knots(stored, p, mode)
    # the outer two never act on the domain; the rest equal means "generated" (kept so in the file)
    if full.shape == generated.shape and np.array_equal(full[1:-1], generated[1:-1]):
        return None
    return full


def curve_from_wrapped(points: np.ndarray, weights: np.ndarray | None, p: int, full: np.ndarray,
                       periodic: bool, metadata: dict[str, Any]) -> BSplineCurve:
    """A Knotwork curve from a file's stored (wrapped, 3-D) points and full knots: a periodic one
    becomes closed (its last p points dropped), a 2-D one loses its zero z again."""
    wanted = metadata.get("mode")
    closable = (periodic or wanted == "closed") and wraps(points, p)
    mode, n = mode_and_count(full, p, points.shape[0], closable, wanted)
    if metadata.get("dimension") == 2 and np.all(points[:, 2] == 0):
        points = points[:, :2]
    try:
        return BSplineCurve(points[:n], p, knots_or_generated(full, n, p, mode, metadata.get("knots_given") is True),
                            None if weights is None else weights[:n], mode)
    except SplineError:
        if mode != "closed":
            raise
        # periodic in the file's sense but not Knotwork's (uneven seam spacing): keep it exact, open
        return BSplineCurve(points, p, full, weights, "open")
