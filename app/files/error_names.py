"""Loader errors in a person's words: ``objects[1].weights[5]: ...`` becomes
``objects[1] ('wave').weights[5]: ...`` when the file names that object."""
from __future__ import annotations

import json
import re
from pathlib import Path

OBJECT_PATH = re.compile(r"objects\[(\d+)\](?! \()")


def object_names(path: Path) -> dict[int, str]:
    """The names of the file's objects by index, as far as its raw JSON can be read (none when
    it cannot: the errors then keep their paths)."""
    try:
        raw = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return {}
    objects = raw.get("objects") if isinstance(raw, dict) else None
    if not isinstance(objects, list):
        return {}
    return {i: o["name"] for i, o in enumerate(objects)
            if isinstance(o, dict) and isinstance(o.get("name"), str) and o["name"]}


def with_object_names(lines: list[str], path: Path) -> list[str]:
    """Each ``objects[i]`` in ``lines`` followed by that object's name from ``path``."""
    names = object_names(path)
    if not names:
        return lines

    def named(match: re.Match[str]) -> str:
        i = int(match.group(1))
        return f"{match.group(0)} ({names[i][:40]!r})" if i in names else match.group(0)
    return [OBJECT_PATH.sub(named, line) for line in lines]
