"""Design files: versioned JSON, validated against ``resources/schema`` and then by the core
constructors and the representable range, written atomically with a backup.

Loading is all or nothing: :func:`load_design` either returns a complete :class:`Design` that
can be drawn or raises :class:`DesignFileError`, whose ``errors`` list names each place, e.g.
``objects[2].weights[5]: must be > 0, got -1.0``, in natural order, at most ``MAX_ERRORS``. A file
of a newer version is refused; an older version is migrated (see :data:`MIGRATIONS`).

The pipeline: read a regular file with the size cap enforced while reading
(:func:`read_design_bytes`) -> text to a JSON tree (:mod:`core.design.json_text`: BOM, duplicate keys,
syntax with line and column) -> migrate -> numeric arrays with numpy (:mod:`core.design.arrays`)
and the rest against the schema (:mod:`core.design.schema`) -> core constructors -> the
representable range (:mod:`core.design.limits`).

Format (version 4 adds point objects, ``{"type": "point", "name": ..., "location": [x, y, z],
"display": {"color": ..., "visible": ...}}``, see :mod:`core.design.point_io`; in version 3 a
surface may carry ``"trim": {"outer": [pcurve, ...], "inner": [[pcurve, ...], ...]}``, each pcurve a 2-D curve's
degree, mode, control_points, weights?, knots?; see :mod:`core.design.trim_io`)::

    {"format": "knotwork-design", "version": 2, "description": "..."?, "knot_convention": "...",
     "camera": {...} | null,
     "objects": [{"type": "curve", "name": ..., "degree": 3, "mode": "clamped",
                  "control_points": [[x, y, z], ...], "weights": [...]?, "knots": [...]?,
                  "display": {...}}, ...]}

Floats are written with ``repr`` (shortest round-trip form), so save -> load -> save is
byte-identical.
"""
from __future__ import annotations

import hashlib
import json
import math
import os
import stat
from dataclasses import asdict, fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from core.errors import DesignFileError, DesignSaveError, RadiusError, ReadOnlyTargetError, SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .arrays import object_arrays
from .atomic_save import write_atomically
from .json_text import cut, parse_json, shown
from .limits import MAX_COORDINATE, MAX_OBJECTS, camera_errors, object_limit_errors
from .migrations import FORMAT as FORMAT
from .migrations import MIGRATIONS as MIGRATIONS
from .migrations import VERSION as VERSION
from .migrations import migrate
from .model import (
    Camera,
    CurveDisplay,
    CurveObject,
    Design,
    DesignObject,
    DisplayError,
    PointObject,
    SurfaceDisplay,
    SurfaceObject,
    TrimmedSurfaceObject,
)
from .schema import MAX_ERRORS, SCHEMA_PATH, path_text, schema_errors, sorted_errors

__all__ = ["DesignFileError", "DesignSaveError", "ReadOnlyTargetError", "SCHEMA_PATH", "MAX_ERRORS",
           "design_to_dict", "dumps", "save_design", "saveable", "parse_json", "loads", "load_design",
           "validate_file", "design_from_dict", "path_text"]

MAX_BYTES = 64 * 1024 * 1024
KNOT_CONVENTION = ("full NURBS Book knot vectors: n + p + 1 knots per direction for n stored control "
                   "points; a closed direction stores its n user points and n + 2p + 1 knots")


# ---------------------------------------------------------------------------- writing
def design_to_dict(design: Design) -> dict[str, Any]:
    description = {"description": design.description} if design.description else {}
    return {
        "format": FORMAT,
        "version": written_version(design),
        **description,
        "knot_convention": KNOT_CONVENTION,
        "camera": None if design.camera is None else {
            "position": list(map(float, design.camera.position)),
            "focal_point": list(map(float, design.camera.focal_point)),
            "view_up": list(map(float, design.camera.view_up))},
        "objects": [object_to_dict(o) for o in design.objects],
    }


def written_version(design: Design) -> int:
    """The oldest format version that holds the design, so that earlier Knotwork reads what it
    can: 4 with a point object, else 3 with a trimmed surface, else 2."""
    if any(isinstance(o, PointObject) for o in design.objects):
        return 4
    return 3 if any(isinstance(o, TrimmedSurfaceObject) for o in design.objects) else 2


def object_to_dict(obj: DesignObject) -> dict[str, Any]:
    if isinstance(obj, PointObject):
        from .point_io import point_to_dict

        return point_to_dict(obj)
    if isinstance(obj, CurveObject):
        g: Any = obj.curve
        out: dict[str, Any] = {"type": "curve", "name": obj.name, "degree": g.degree, "mode": g.mode,
                               "control_points": g.control_points.tolist()}
        if np.any(g.weights != 1):
            out["weights"] = g.weights.tolist()
        if not g.knots_generated:
            out["knots"] = g.knots.tolist()
    else:
        g = obj.surface
        out = {"type": "surface", "name": obj.name, "degree": list(g.degree), "mode": list(g.mode),
               "control_points": g.control_net.tolist()}
        if np.any(g.weights != 1):
            out["weights"] = g.weights.tolist()
        if not all(g.knots_generated):
            out["knots"] = [None if gen else k.tolist() for gen, k in zip(g.knots_generated, g.knots)]
        if isinstance(obj, TrimmedSurfaceObject):
            from .trim_io import trim_to_dict

            out["trim"] = trim_to_dict(obj)
    display = asdict(obj.display)
    if display.get("radii") is None:
        display.pop("radii", None)
    else:
        display["radii"] = [float(r) for r in display["radii"]]
    for key in ("tube_radius", "opacity"):
        if key in display:
            display[key] = float(display[key])
    out["display"] = display
    return out


def _format(value: Any, depth: int = 0) -> str:
    pad, inner = "  " * depth, "  " * (depth + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {_format(v, depth + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (list, dict)) for v in value):
            return "[" + ", ".join(json.dumps(v, allow_nan=False) for v in value) + "]"
        return "[\n" + ",\n".join(inner + _format(v, depth + 1) for v in value) + "\n" + pad + "]"
    return json.dumps(value, allow_nan=False)


def dumps(design: Design) -> str:
    """The file text of a design (deterministic; floats in shortest round-trip form)."""
    return _format(design_to_dict(design)) + "\n"


def saveable(design: Design) -> tuple[Design, list[str]]:
    """The design as it can be written, and notes on what had to change: a camera that is not
    finite or cannot draw (a view can produce one) is dropped, so nothing the view does makes a
    design unsaveable; the view is fitted when the file is opened."""
    cam = design.camera
    if cam is None:
        return design, []
    problems = camera_errors({"position": list(cam.position), "focal_point": list(cam.focal_point),
                              "view_up": list(cam.view_up)})
    if not problems:
        return design, []
    return replace(design, camera=None), [f"{problems[0]}; the camera was not saved (the view is fitted on open)"]


def save_design(design: Design, path: str | os.PathLike[str], backup: bool = True,
                overwrite_read_only: bool = False) -> list[str]:
    """Write ``design`` atomically (:func:`core.design.atomic_save.write_atomically`): a temporary file
    renamed over the target, the previous file kept as ``<name>.bak`` (also by a rename), the
    old file's mode kept, a symbolic link followed to its target.

    Returns notes on what could not be saved as it was (a non-finite camera). Raises
    :class:`ReadOnlyTargetError` for a read-only file unless ``overwrite_read_only`` (ask the
    user, then retry with it), and :class:`DesignSaveError` for every other failure; both are
    ``OSError`` subclasses.
    """
    design, notes = saveable(design)
    try:
        data = dumps(design).encode("utf-8")
    except (ValueError, TypeError, RecursionError) as exc:
        raise DesignSaveError(path, f"the design cannot be written as JSON: {exc}") from exc
    write_atomically(path, data, backup=backup, overwrite_read_only=overwrite_read_only)
    return notes


# ---------------------------------------------------------------------------- reading
def _file_field(message: str) -> str:
    """Core messages name constructor arguments; map them to the file's field names."""
    for core_name, file_name in (("[u]", "[0]"), ("[v]", "[1]"), ("control_net", "control_points")):
        head, sep, tail = message.partition(":")
        message = head.replace(core_name, file_name) + sep + tail
    return message


def object_from_dict(data: dict[str, Any], arrays: dict[str, Any] | None = None) -> DesignObject:
    """Build one object; ``arrays`` holds its numeric fields already converted (design_arrays)."""
    arrays = arrays or {}
    if data["type"] == "point":
        from .point_io import point_from_dict

        return point_from_dict(data)
    points = arrays.get("control_points", data["control_points"])
    weights = arrays.get("weights", data.get("weights"))
    if data["type"] == "curve":
        curve = BSplineCurve(points, data["degree"], knots=arrays.get("knots", data.get("knots")),
                             weights=weights, mode=data["mode"])
        display_data = dict(data.get("display", {}))
        if "display.radii" in arrays:
            display_data["radii"] = arrays["display.radii"]
        display = CurveDisplay(**_display_args(CurveDisplay, display_data))
        return CurveObject(data["name"], curve, display)
    knots = data.get("knots")
    if knots is not None:
        knots = tuple(arrays.get(f"knots[{i}]", k) for i, k in enumerate(knots))
    surface = BSplineSurface(points, tuple(data["degree"]), knots=knots, weights=weights, mode=tuple(data["mode"]))
    display_s = SurfaceDisplay(**_display_args(SurfaceDisplay, data.get("display", {})))
    if "trim" in data:
        from .trim_io import trimmed_from_dict

        return trimmed_from_dict(data["name"], surface, display_s, data["trim"])
    return SurfaceObject(data["name"], surface, display_s)


def _display_args(cls: type, data: dict[str, Any]) -> dict[str, Any]:
    """Display fields as the dataclass wants them: JSON's 32.0 is the integer 32, radii a tuple,
    other numbers finite floats in range."""
    names = {f.name for f in fields(cls)}
    args = {k: v for k, v in data.items() if k in names}
    if isinstance(args.get("samples_per_span"), float):
        args["samples_per_span"] = int(args["samples_per_span"])         # the schema checked it is integral
    if "radii" in args and args["radii"] is not None:
        args["radii"] = tuple(np.asarray(args["radii"], float).tolist())
    for key in ("tube_radius", "opacity"):
        if key in args:
            try:
                value = float(args[key])
            except OverflowError:
                value = math.inf
            if not (math.isfinite(value) and abs(value) <= MAX_COORDINATE):
                error = RadiusError if key == "tube_radius" else DisplayError
                raise error(f"display.{key}: must be a finite number of at most {MAX_COORDINATE:g}, "
                            f"got {shown(args[key])}")
            args[key] = value
    return args


def _array_errors(data: dict[str, Any]) -> tuple[list[dict[str, Any]], list[str]]:
    objects = data.get("objects")
    if not isinstance(objects, list):
        return [], []
    converted, errors = [], []
    for i, item in enumerate(objects):
        arrays, problems = object_arrays(item, f"objects[{i}]") if isinstance(item, dict) else ({}, [])
        converted.append(arrays)
        errors += problems
        if len(errors) >= MAX_ERRORS:
            break
    return converted, errors


def _build_objects(data: dict[str, Any], arrays: list[dict[str, Any]]) -> tuple[list[DesignObject], list[str]]:
    objects: list[DesignObject] = []
    problems: list[str] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(data["objects"]):
        try:
            obj = object_from_dict(item, arrays[i])
        except SplineError as exc:
            problems.append(f"objects[{i}].{_file_field(str(exc))}")
            continue
        if obj.name in seen:
            problems.append(f"objects[{i}].name: {cut(repr(obj.name))} is already used by objects[{seen[obj.name]}]")
        seen[obj.name] = i
        problems += object_limit_errors(obj, f"objects[{i}]")
        objects.append(obj)
    return objects, problems


def design_from_dict(data: Any, schema: bool = True) -> Design:
    """Validate and build a design from parsed JSON; raises DesignFileError listing problems.
    ``schema=False`` leaves out the JSON schema's check (see :func:`load_shipped`); the numbers,
    names and camera are checked all the same."""
    data = migrate(data)
    count = len(data["objects"]) if isinstance(data.get("objects"), list) else 0
    if count > MAX_OBJECTS:                  # refused before validating each of them
        raise DesignFileError([f"objects: must have at most {MAX_OBJECTS} entries, got {count:,}"])
    arrays, problems = _array_errors(data)
    if schema:
        problems += schema_errors(data)
    cam = data.get("camera")
    if isinstance(cam, dict) and not any(p.startswith("camera") for p in problems):
        problems += camera_errors(cam)
    if problems:
        raise DesignFileError(sorted_errors(problems))
    objects, problems = _build_objects(data, arrays)
    if problems:
        raise DesignFileError(sorted_errors(problems))
    camera = None if cam is None else Camera(*(tuple(float(x) for x in cam[k])  # type: ignore[arg-type]
                                              for k in ("position", "focal_point", "view_up")))
    return Design(tuple(objects), camera, data.get("description", ""))


def loads(text: str | bytes) -> Design:
    """A design from file text. Errors of the text say their line and column; errors found in
    the tree name their field instead (``objects[0].control_points[3][1]: ...``)."""
    return design_from_dict(parse_json(text))


def read_design_bytes(path: str | os.PathLike[str], limit: int = MAX_BYTES) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes. The limit holds while reading (a
    device such as /dev/zero reports size 0), and a FIFO is refused without waiting for a writer."""
    p = Path(path)
    try:
        fd = os.open(p, os.O_RDONLY | os.O_NONBLOCK)
    except FileNotFoundError:
        raise DesignFileError([f"file: {p} does not exist"]) from None
    except IsADirectoryError:
        raise DesignFileError([f"file: {p} is a folder, not a design file"]) from None
    except OSError as exc:
        raise DesignFileError([f"file: cannot read {p}: {exc.strerror}"]) from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        what = "a folder, not a design file" if stat.S_ISDIR(mode) else "not a regular file (a device, FIFO or socket)"
        raise DesignFileError([f"file: {p} is {what}"])
    with os.fdopen(fd, "rb") as handle:
        try:
            raw = handle.read(limit + 1)
        except OSError as exc:
            raise DesignFileError([f"file: cannot read {p}: {exc.strerror}"]) from None
    if len(raw) > limit:
        raise DesignFileError([f"file: larger than the {limit // 2**20} MB a design may have"])
    return raw


def load_design(path: str | os.PathLike[str]) -> Design:
    """Read a design file (all or nothing)."""
    return loads(read_design_bytes(path))


def load_shipped(path: str | os.PathLike[str]) -> Design:
    """A design Knotwork ships (its examples). A file whose bytes are as shipped (their SHA-256
    is in the examples' ``SHA256SUMS``, which ``python -m core.design.examples`` writes with them)
    is read without the JSON schema's check: jsonschema's import is some 50 ms of the editor's
    start, and the test suite checks every listed file against the published schema.
    Its numbers, names and camera are checked all the same. Any other file (one edited where it
    is installed) is read as :func:`load_design` reads it, with the same errors."""
    raw = read_design_bytes(path)
    if hashlib.sha256(raw).hexdigest() in shipped_digests(Path(path).parent):
        return design_from_dict(parse_json(raw), schema=False)
    return loads(raw)


SHIPPED_DIGESTS = "SHA256SUMS"


def shipped_digests(folder: Path) -> frozenset[str]:
    """The digests listed in ``folder``'s ``SHA256SUMS`` (``sha256sum``'s format), none if absent."""
    try:
        lines = (folder / SHIPPED_DIGESTS).read_text(encoding="ascii").splitlines()
    except (OSError, UnicodeDecodeError):
        return frozenset()
    return frozenset(line.split()[0] for line in lines if line.strip())


def write_shipped_digests(folder: Path) -> Path:
    """Write ``folder``'s ``SHA256SUMS`` for its ``*.json`` files (``sha256sum -c`` reads it)."""
    lines = [f"{hashlib.sha256(p.read_bytes()).hexdigest()}  {p.name}\n" for p in sorted(folder.glob("*.json"))]
    target = folder / SHIPPED_DIGESTS
    target.write_text("".join(lines), encoding="ascii")
    return target


def validate_file(path: str | os.PathLike[str]) -> list[str]:
    """Every problem of a file (empty when it loads)."""
    try:
        load_design(path)
    except DesignFileError as exc:
        return exc.errors
    return []
