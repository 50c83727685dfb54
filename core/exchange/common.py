"""What every exchange format shares: reports, errors, object selection, atomic writes and the
Knotwork metadata that lets a design survive a trip through a foreign file unchanged."""
from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any, Callable, NamedTuple, TypeVar

import numpy as np

from core.geometry.curve import BSplineCurve
from core.design.model import CurveDisplay, CurveObject, Design, DesignObject, SurfaceDisplay, SurfaceObject
from core.errors import SplineError
from core.design.io import object_to_dict
from core.geometry.knots import generate_knots
from core.geometry.surface import BSplineSurface

METADATA_KEY = "knotwork"


class ExchangeError(SplineError):
    """A file cannot be exported or imported; the message names the file and, where there is
    one, the object."""


class MissingLibraryError(ExchangeError):
    """The optional library a format needs is not installed."""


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


class ImportResult(NamedTuple):
    """An imported design and the objects of the file that were not imported (name, reason)."""

    design: Design
    skipped: tuple[tuple[str, str], ...]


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


def parse_metadata(text: str | None, kind: str) -> dict[str, Any]:
    """The metadata written by :func:`metadata_of`, or {} when absent, foreign or of another kind."""
    if not text:
        return {}
    try:
        data = json.loads(text)
    except ValueError:
        return {}
    return data if isinstance(data, dict) and data.get("type") == kind else {}


Display = TypeVar("Display", CurveDisplay, SurfaceDisplay)


def display_from(cls: type[Display], metadata: dict[str, Any], color: str) -> Display:
    """Display settings from the metadata with the file's colour; a file without them gets the
    defaults. Settings that do not validate fall back to the defaults rather than refusing the
    geometry."""
    names = {f.name for f in fields(cls)}
    args = {k: v for k, v in dict(metadata.get("display") or {}).items() if k in names}
    if args.get("radii") is not None:
        args["radii"] = tuple(args["radii"])
    args["color"] = color
    try:
        return cls(**args)
    except (SplineError, TypeError, ValueError):
        return cls(color=color)


def curve_object(name: str, curve: BSplineCurve, metadata: dict[str, Any], color: str) -> CurveObject:
    display = display_from(CurveDisplay, metadata, color)
    try:
        return CurveObject(name, curve, display)
    except SplineError:                  # per-point radii of another point count (edited elsewhere)
        return CurveObject(name, curve, CurveDisplay(color=color))


def surface_object(name: str, surface: BSplineSurface, metadata: dict[str, Any], color: str) -> SurfaceObject:
    return SurfaceObject(name, surface, display_from(SurfaceDisplay, metadata, color))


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
