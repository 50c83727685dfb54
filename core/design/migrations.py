"""Older design files brought to the current format version: :data:`MIGRATIONS` maps a version
to the function that makes the next one of it, and :func:`migrate` runs them (a newer version is
refused with a reason)."""
from __future__ import annotations

import math
from typing import Any, Callable

from core.errors import DesignFileError

from .json_text import cut, shown

FORMAT = "knotwork-design"
VERSION = 4


def _migrate_1_to_2(data: dict[str, Any]) -> dict[str, Any]:
    """Version 1 (the preview format) kept an object's colour at the top level as [r, g, b]
    floats in 0..1 and had no display block. Malformed parts are passed on unchanged for the
    schema to name."""
    out = dict(data, version=2)
    if not isinstance(data.get("objects"), list):
        return out
    objects = []
    for obj in data["objects"]:
        if isinstance(obj, dict) and "color" in obj and isinstance(obj.get("display", {}), dict):
            obj = dict(obj)
            rgb = obj.pop("color")
            display = dict(obj.get("display", {}))
            if isinstance(rgb, list) and len(rgb) == 3 and all(
                    isinstance(c, (int, float)) and not isinstance(c, bool) and math.isfinite(c) for c in rgb):
                display["color"] = "#" + "".join(f"{int(round(min(max(c, 0), 1) * 255)):02x}" for c in rgb)
            obj["display"] = display
        objects.append(obj)
    out["objects"] = objects
    return out


def _migrate_2_to_3(data: dict[str, Any]) -> dict[str, Any]:
    """Version 3 adds the optional ``trim`` of a surface (its loops in (u, v)); a version 2 file
    is a version 3 file without trims, read unchanged."""
    return dict(data, version=3)


def _migrate_3_to_4(data: dict[str, Any]) -> dict[str, Any]:
    """Version 4 adds point objects (``"type": "point"``); a version 3 file has none and is read
    unchanged."""
    return dict(data, version=4)


MIGRATIONS: dict[int, Callable[[dict[str, Any]], dict[str, Any]]] = {1: _migrate_1_to_2, 2: _migrate_2_to_3,
                                                                     3: _migrate_3_to_4}


def migrate(data: Any) -> dict[str, Any]:
    """Bring a parsed file to the current version, or refuse it with a reason."""
    if not isinstance(data, dict):
        raise DesignFileError([f"file: must be a JSON object, got {shown(data)}"])
    if data.get("format") != FORMAT:
        raise DesignFileError([f"format: must be {FORMAT!r}, got {shown(data.get('format'))}"])
    version = data.get("version")
    if isinstance(version, bool) or not isinstance(version, int):
        raise DesignFileError([f"version: must be an integer, got {shown(version)}"])
    if version > VERSION:
        raise DesignFileError([f"version: this file is format version {cut(str(version))}, newer than this "
                               f"Knotwork reads (up to {VERSION}); please update Knotwork"])
    if version < 1:
        raise DesignFileError([f"version: must be >= 1, got {cut(str(version))}"])
    while version < VERSION:
        data = MIGRATIONS[version](data)
        version = data["version"]
    return data
