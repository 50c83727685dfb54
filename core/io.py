"""Design files: versioned JSON, validated against ``resources/schema`` and then by the core
constructors, written atomically with a backup.

Loading is all or nothing: :func:`load_design` either returns a complete :class:`Design` or raises
:class:`DesignFileError`, whose ``errors`` list names each place, e.g.
``objects[2].weights[5]: must be > 0, got -1.0``. A file of a newer version is refused; an older
version is migrated (see :data:`MIGRATIONS`).

Format (version 2)::

    {"format": "knotwork-design", "version": 2, "knot_convention": "...", "camera": {...} | null,
     "objects": [{"type": "curve", "name": ..., "degree": 3, "mode": "clamped",
                  "control_points": [[x, y, z], ...], "weights": [...]?, "knots": [...]?,
                  "display": {...}}, ...]}

Floats are written with ``repr`` (shortest round-trip form), so save -> load -> save is
byte-identical.
"""
from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from dataclasses import asdict, fields
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .curve import BSplineCurve
from .design import Camera, CurveDisplay, CurveObject, Design, DesignObject, SurfaceDisplay, SurfaceObject
from .errors import SplineError
from .resources import resource
from .surface import BSplineSurface

FORMAT = "knotwork-design"
VERSION = 2
MAX_BYTES = 64 * 1024 * 1024
MAX_ERRORS = 20
KNOT_CONVENTION = ("full NURBS Book knot vectors: n + p + 1 knots per direction for n stored control "
                   "points; a closed direction stores its n user points and n + 2p + 1 knots")
SCHEMA_PATH = resource("schema", "knotwork-design.schema.json")


class DesignFileError(SplineError):
    """A design file or document that cannot be loaded; ``errors`` lists every problem found."""

    def __init__(self, errors: list[str]) -> None:
        self.errors = errors
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        super().__init__(errors[0] + more)


# ---------------------------------------------------------------------------- writing
def design_to_dict(design: Design) -> dict[str, Any]:
    return {
        "format": FORMAT,
        "version": VERSION,
        "knot_convention": KNOT_CONVENTION,
        "camera": None if design.camera is None else {
            "position": list(map(float, design.camera.position)),
            "focal_point": list(map(float, design.camera.focal_point)),
            "view_up": list(map(float, design.camera.view_up))},
        "objects": [object_to_dict(o) for o in design.objects],
    }


def object_to_dict(obj: DesignObject) -> dict[str, Any]:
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


def save_design(design: Design, path: str | os.PathLike[str], backup: bool = True) -> None:
    """Write atomically: a temporary file in the same folder, flushed and fsynced, renamed over
    the target. The previous file, if any, is kept as ``<name>.bak``."""
    target = Path(path)
    text = dumps(design).encode("utf-8")
    folder = target.parent if str(target.parent) else Path(".")
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())
        if backup and target.exists():
            shutil.copy2(target, target.with_name(target.name + ".bak"))
        os.replace(tmp, target)
    except BaseException:
        try:
            os.unlink(tmp)
        except FileNotFoundError:
            pass
        raise
    try:
        dir_fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(dir_fd)
    except OSError:
        pass
    finally:
        os.close(dir_fd)


# ---------------------------------------------------------------------------- reading
def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not a number JSON allows (numbers must be finite)")


def _parse_float(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"number {text[:40]} is too large (numbers must be finite)")
    return value


def parse_json(text: str | bytes) -> Any:
    """JSON with NaN / Infinity / overflowing numbers refused; errors as DesignFileError."""
    if isinstance(text, bytes):
        try:
            text = text.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise DesignFileError([f"file: not UTF-8 text (byte {exc.start})"]) from None
    try:
        return json.loads(text, parse_constant=_reject_constant, parse_float=_parse_float)
    except json.JSONDecodeError as exc:
        raise DesignFileError([f"file: not valid JSON: {exc.msg} at line {exc.lineno} "
                               f"column {exc.colno}"]) from None
    except RecursionError:
        raise DesignFileError(["file: nested too deeply to be a design"]) from None
    except ValueError as exc:
        raise DesignFileError([f"file: {exc}"]) from None


def _migrate_1_to_2(data: dict[str, Any]) -> dict[str, Any]:
    """Version 1 (the preview format) kept an object's colour at the top level as [r, g, b]
    floats in 0..1 and had no display block."""
    out = dict(data, version=2)
    objects = []
    for obj in data.get("objects", []):
        obj = dict(obj) if isinstance(obj, dict) else obj
        if isinstance(obj, dict) and "color" in obj:
            rgb = obj.pop("color")
            display = dict(obj.get("display", {}))
            if isinstance(rgb, list) and len(rgb) == 3 and all(isinstance(c, (int, float)) for c in rgb):
                display["color"] = "#" + "".join(f"{int(round(min(max(c, 0), 1) * 255)):02x}" for c in rgb)
            obj["display"] = display
        objects.append(obj)
    out["objects"] = objects
    return out


MIGRATIONS: dict[int, Callable[[dict[str, Any]], dict[str, Any]]] = {1: _migrate_1_to_2}


def migrate(data: Any) -> dict[str, Any]:
    """Bring a parsed file to the current version, or refuse it with a reason."""
    if not isinstance(data, dict):
        raise DesignFileError([f"file: must be a JSON object, got {type(data).__name__}"])
    if data.get("format") != FORMAT:
        raise DesignFileError([f"format: must be {FORMAT!r}, got {data.get('format')!r}"])
    version = data.get("version")
    if isinstance(version, bool) or not isinstance(version, int):
        raise DesignFileError([f"version: must be an integer, got {version!r}"])
    if version > VERSION:
        raise DesignFileError([f"version: this file is format version {version}, newer than this "
                               f"Knotwork reads (up to {VERSION}); please update Knotwork"])
    if version < 1:
        raise DesignFileError([f"version: must be >= 1, got {version}"])
    while version < VERSION:
        data = MIGRATIONS[version](data)
        version = data["version"]
    return data


def _schema_validator() -> Any:
    import jsonschema

    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    return jsonschema.Draft202012Validator(schema)


_VALIDATOR: Any = None


def path_text(parts: Any) -> str:
    text = ""
    for part in parts:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text or "file"


def _schema_message(error: Any) -> str:
    kind, value, inst = error.validator, error.validator_value, error.instance
    shown = json.dumps(inst)[:60] if not isinstance(inst, (dict, list)) else type(inst).__name__
    if kind == "exclusiveMinimum":
        return f"must be > {value}, got {shown}"
    if kind == "minimum":
        return f"must be >= {value}, got {shown}"
    if kind == "maximum":
        return f"must be <= {value}, got {shown}"
    if kind == "type":
        return f"must be of type {value}, got {shown}"
    if kind in ("enum", "const"):
        allowed = value if kind == "enum" else [value]
        return f"must be one of {', '.join(map(json.dumps, allowed))}, got {shown}"
    if kind == "required":
        return error.message.replace(" is a required property", "") + ": required field missing"
    if kind == "additionalProperties":
        return f"unknown field: {error.message.split('(')[-1].rstrip(')')}"
    if kind == "minItems":
        return f"must have at least {value} entries, got {len(inst)}"
    if kind == "maxItems":
        return f"must have at most {value} entries, got {len(inst)}"
    if kind == "pattern":
        return f"must match {value}, got {shown}"
    return error.message


def schema_errors(data: dict[str, Any]) -> list[str]:
    global _VALIDATOR
    if _VALIDATOR is None:
        _VALIDATOR = _schema_validator()
    errors = sorted(_VALIDATOR.iter_errors(data), key=lambda e: list(map(str, e.absolute_path)))
    out = []
    for error in errors[:MAX_ERRORS]:
        out.append(f"{path_text(error.absolute_path)}: {_schema_message(error)}")
    return out


def _file_field(message: str) -> str:
    """Core messages name constructor arguments; map them to the file's field names."""
    for core_name, file_name in (("[u]", "[0]"), ("[v]", "[1]"), ("control_net", "control_points")):
        head, sep, tail = message.partition(":")
        message = head.replace(core_name, file_name) + sep + tail
    return message


def object_from_dict(data: dict[str, Any]) -> DesignObject:
    if data["type"] == "curve":
        curve = BSplineCurve(data["control_points"], data["degree"], knots=data.get("knots"),
                             weights=data.get("weights"), mode=data["mode"])
        display = CurveDisplay(**_display_args(CurveDisplay, data.get("display", {})))
        return CurveObject(data["name"], curve, display)
    knots = data.get("knots")
    surface = BSplineSurface(data["control_points"], tuple(data["degree"]),
                             knots=None if knots is None else tuple(knots),
                             weights=data.get("weights"), mode=tuple(data["mode"]))
    display_s = SurfaceDisplay(**_display_args(SurfaceDisplay, data.get("display", {})))
    return SurfaceObject(data["name"], surface, display_s)


def _display_args(cls: type, data: dict[str, Any]) -> dict[str, Any]:
    names = {f.name for f in fields(cls)}
    args = {k: v for k, v in data.items() if k in names}
    if "radii" in args and args["radii"] is not None:
        args["radii"] = tuple(args["radii"])
    return args


def design_from_dict(data: Any) -> Design:
    """Validate and build a design from parsed JSON; raises DesignFileError listing problems."""
    data = migrate(data)
    problems = schema_errors(data)
    if problems:
        raise DesignFileError(problems)
    objects: list[DesignObject] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(data["objects"]):
        try:
            obj = object_from_dict(item)
        except SplineError as exc:
            problems.append(f"objects[{i}].{_file_field(str(exc))}")
            continue
        if obj.name in seen:
            problems.append(f"objects[{i}].name: {obj.name!r} is already used by objects[{seen[obj.name]}]")
        seen[obj.name] = i
        objects.append(obj)
    if problems:
        raise DesignFileError(problems[:MAX_ERRORS])
    cam = data.get("camera")
    camera = None if cam is None else Camera(tuple(cam["position"]), tuple(cam["focal_point"]),
                                            tuple(cam["view_up"]))
    return Design(tuple(objects), camera)


def loads(text: str | bytes) -> Design:
    return design_from_dict(parse_json(text))


def load_design(path: str | os.PathLike[str]) -> Design:
    """Read a design file (all or nothing)."""
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_BYTES:
            raise DesignFileError([f"file: {size / 2**20:.0f} MB is larger than the {MAX_BYTES // 2**20} MB "
                                   f"a design may have"])
        raw = p.read_bytes()
    except DesignFileError:
        raise
    except IsADirectoryError:
        raise DesignFileError([f"file: {p} is a folder, not a design file"]) from None
    except FileNotFoundError:
        raise DesignFileError([f"file: {p} does not exist"]) from None
    except OSError as exc:
        raise DesignFileError([f"file: cannot read {p}: {exc.strerror}"]) from None
    return loads(raw)


def validate_file(path: str | os.PathLike[str]) -> list[str]:
    """Every problem of a file (empty when it loads)."""
    try:
        load_design(path)
    except DesignFileError as exc:
        return exc.errors
    return []
