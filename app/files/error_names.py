"""Loader errors in a person's words, the file's own path kept at the end for whoever edits the
JSON. The loader (:mod:`core.design.io`, an API) names each place by its JSON path::

    objects[1].weights[5]: must be > 0, got -1.0

and the editor shows::

    Object 2 'wave', weight of control point 6: must be > 0, got -1.0 (objects[1].weights[5] in the file)

Numbers a person reads count from 1 (object 2, control point 6); the path keeps JSON's 0-based
indices. A surface's control point is (u, v) by its row and column of the net; a knot vector,
degree and mode of a surface say their direction. Trim loops (:mod:`core.design.trim_io`) are
the outer loop and the holes, each a list of pcurves. The object's name and type are read from
the file's raw JSON (a file that does not parse keeps its paths); a line with no object path
(``file: ...``, ``camera...``) is shown as the loader wrote it.
"""
from __future__ import annotations

import json
import re
from pathlib import Path

#: a line ``objects[i]<fields>: message`` (fields: ``.name`` and ``[k]`` parts)
OBJECT_LINE = re.compile(r"^objects\[(\d+)\]((?:\.[A-Za-z_]+|\[\d+\])*)(: .*)$", re.S)
PART = re.compile(r"\.([A-Za-z_]+)|\[(\d+)\]")
#: ``objects[k]`` inside a message ("is already used by objects[0]")
INNER_OBJECT = re.compile(r"\bobjects\[(\d+)\]")
#: ``curves[k]`` inside a trim loop's message ("curves[0]: must end where curves[1] starts")
LOOP_CURVE = re.compile(r"\bcurves\[(\d+)\]")
AXES = "xyz"
PCURVE_AXES = "uv"
DIRECTIONS = "uv"

Parts = list[str | int]


def object_facts(path: Path) -> dict[int, tuple[str, str]]:
    """Each object's (name, type) by index, as far as the file's raw JSON can be read (none
    when it cannot: the errors then keep their paths). A missing name or type is ""."""
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    objects = raw.get("objects") if isinstance(raw, dict) else None
    if not isinstance(objects, list):
        return {}

    def text(o: dict[str, object], key: str) -> str:
        value = o.get(key)
        return value if isinstance(value, str) else ""
    return {i: (text(o, "name"), text(o, "type")) for i, o in enumerate(objects) if isinstance(o, dict)}


def object_names(path: Path) -> dict[int, str]:
    """The names of the file's objects by index (those that have one)."""
    return {i: name for i, (name, _) in object_facts(path).items() if name}


# ---------------------------------------------------------------------------- the words
def _point(indices: list[int], surface: bool, axes: str = AXES) -> str:
    """A control point (and a coordinate of it) of a curve (``[i]``, ``[i][k]``) or a surface's
    net (``[i]`` a row, ``[i][j]``, ``[i][j][k]``)."""
    if surface:
        if len(indices) == 1:
            return f"row u {indices[0] + 1} of the control points"
        point = f"control point (u {indices[0] + 1}, v {indices[1] + 1})"
        rest = indices[2:]
    else:
        point, rest = f"control point {indices[0] + 1}", indices[1:]
    if not rest:
        return point
    k = rest[0]
    axis = axes[k] if k < len(axes) else f"coordinate {k + 1}"
    return f"{axis} of {point}"


def _geometry(parts: Parts, surface: bool, axes: str = AXES) -> str | None:
    """The words for a curve's or surface's field (also a pcurve's), None if it is none of them."""
    field, rest = parts[0], parts[1:]
    indices = [p for p in rest if isinstance(p, int)]
    if len(indices) != len(rest):
        return None
    if field == "control_points":
        return "control points" if not indices else _point(indices, surface, axes)
    if field == "weights":
        if not indices:
            return "weights"
        if surface and len(indices) == 1:
            return f"weights of row u {indices[0] + 1}"
        return f"weight of {_point(indices[:2], surface)}"
    if field == "knots":
        if not surface:
            return "knot vector" if not indices else f"knot {indices[0] + 1}"
        if not indices:
            return "knot vectors"
        where = f" in {DIRECTIONS[indices[0]]}" if indices[0] < 2 else f" {indices[0] + 1}"
        return f"knot vector{where}" if len(indices) == 1 else f"knot {indices[1] + 1}{where}"
    if field in ("degree", "mode"):
        if not indices:
            return str(field)
        return f"{field} in {DIRECTIONS[indices[0]]}" if surface and indices[0] < 2 else None
    return None


def _pcurve(parts: Parts, where: str) -> str:
    if not parts:
        return where
    said = _geometry(parts, surface=False, axes=PCURVE_AXES)
    return f"{said} of {where}" if said else f"{_raw(parts)} of {where}"


def _trim(parts: Parts) -> str:
    """``trim``, ``.outer[k]...``, ``.inner[h][k]...``."""
    if not parts:
        return "trim"
    loop, rest = parts[0], parts[1:]
    if loop == "outer":
        if not rest:
            return "outer trim loop"
        if isinstance(rest[0], int):
            return _pcurve(rest[1:], f"pcurve {rest[0] + 1} of the outer trim loop")
    if loop == "inner":
        if not rest:
            return "holes (inner trim loops)"
        if isinstance(rest[0], int):
            hole = f"hole {rest[0] + 1} (inner trim loop)"
            if len(rest) == 1:
                return hole
            if isinstance(rest[1], int):
                return _pcurve(rest[2:], f"pcurve {rest[1] + 1} of hole {rest[0] + 1}")
    return f"trim{_raw(parts)}"


def _display(parts: Parts) -> str:
    if not parts:
        return "display settings"
    field, rest = parts[0], parts[1:]
    if field == "radii":
        if not rest:
            return "tube radii"
        if len(rest) == 1 and isinstance(rest[0], int):
            return f"tube radius at control point {rest[0] + 1}"
    if field == "color" and not rest:
        return "colour"
    return f"display setting {str(field).replace('_', ' ')}{_raw(rest)}"


def _raw(parts: Parts) -> str:
    return "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in parts)


def field_words(parts: Parts, kind: str) -> str:
    """The words for an object's field path (``["weights", 5]``) given its type."""
    if not parts:
        return ""
    head = parts[0]
    if head == "trim":
        return _trim(parts[1:])
    if head == "display":
        return _display(parts[1:])
    said = _geometry(parts, surface=kind == "surface") if kind in ("curve", "surface", "") else None
    if said is not None:
        return said
    if head == "location" and len(parts) == 2 and isinstance(parts[1], int) and parts[1] < len(AXES):
        return f"{AXES[parts[1]]} of the location"                      # a point object's place
    return f"{str(head).replace('_', ' ')}{_raw(parts[1:])}"


def _object_words(index: int, facts: dict[int, tuple[str, str]], word: str = "Object") -> str:
    name = facts.get(index, ("", ""))[0]
    return f"{word} {index + 1}" + (f" {name[:40]!r}" if name else "")


def in_words(line: str, facts: dict[int, tuple[str, str]]) -> str:
    """One loader line in words (``facts``: :func:`object_facts`), or the line as it was."""
    match = OBJECT_LINE.match(line)
    if match is None:
        return line
    index, path, message = int(match.group(1)), match.group(2), match.group(3)
    parts: Parts = [int(n) if n else f for f, n in PART.findall(path)]
    kind = facts.get(index, ("", ""))[1]
    place = _object_words(index, facts)
    said = field_words(parts, kind)
    if said:
        place += f", {said}"
    message = INNER_OBJECT.sub(lambda m: _object_words(int(m.group(1)), facts, "object"), message)
    if parts[:1] == ["trim"]:                                 # a loop's rule names its pcurves
        message = LOOP_CURVE.sub(lambda m: f"pcurve {int(m.group(1)) + 1}", message)
    if said.startswith("control point "):                    # a point's entries are its coordinates
        message = message.replace(" entries", " coordinates")
    elif said.startswith("row u "):                           # a row's are control points
        message = message.replace(" entries", " control points")
    elif parts[:1] == ["trim"] and said.startswith(("hole ", "outer trim loop")) and " of " not in said:
        message = message.replace(" entries", " pcurves")                   # a loop's are its pcurves
    return f"{place}{message} (objects[{index}]{path} in the file)"


def with_object_names(lines: list[str], path: Path) -> list[str]:
    """The loader's lines for ``path`` in words (see the module's docstring)."""
    facts = object_facts(path)
    return [in_words(line, facts) for line in lines]
