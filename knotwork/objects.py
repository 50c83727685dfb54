"""Objects of the current design by name (or by position), as the verbs take them."""
from __future__ import annotations

from typing import Any

from core.design.model import Design, DesignObject
from core.errors import SplineError

from .session import Session

#: what a verb accepts for an object: its name, or its position in the design (0 = first)
ObjectRef = str | int


class ObjectNameError(SplineError):
    """No object of that name (or position), or a name two objects share."""


class DirectionError(SplineError):
    """A direction that is not "u" or "v" of a surface (curves have one, and take none)."""


def find(session: Session, ref: ObjectRef) -> tuple[int, DesignObject]:
    """The position and value of the object ``ref`` names in the session's design."""
    objects = session.design().objects
    if isinstance(ref, bool) or not isinstance(ref, (str, int)):
        raise ObjectNameError(f"object: must be a name or a position, got {ref!r}")
    if isinstance(ref, int):
        if not 0 <= ref < len(objects):
            raise ObjectNameError(f"object: position must be 0..{len(objects) - 1}, got {ref}")
        return ref, objects[ref]
    found = [k for k, obj in enumerate(objects) if obj.name == ref]
    if not found:
        names = ", ".join(repr(o.name) for o in objects[:8]) + (", …" if len(objects) > 8 else "")
        raise ObjectNameError(f"object: no object named {ref!r} (the design has {names or 'no objects'})")
    if len(found) > 1:
        raise ObjectNameError(f"object: {len(found)} objects are named {ref!r}; give its position "
                              f"({', '.join(map(str, found))}) instead")
    return found[0], objects[found[0]]


def ref_of(design: Design, index: int) -> ObjectRef:
    """How a line names the object at ``index``: its name, or its position when the name is shared."""
    name = design.objects[index].name
    return name if sum(1 for o in design.objects if o.name == name) == 1 else index


def axis_of(obj: DesignObject, direction: str | None) -> int:
    """The axis of ``direction``: a curve has one (None); a surface "u" (the default) or "v"; a
    point object none (refused: it has no knots, degree or direction to edit)."""
    if not obj.directions:
        raise DirectionError(f"object: {obj.name} is a point object; it has no knots, degree or direction "
                             "(only curves and surfaces do)")
    if len(obj.directions) == 1:
        if direction not in (None, "u"):
            raise DirectionError(f"direction: {obj.name} is a curve and has no direction {direction!r}")
        return 0
    if direction is None:
        return 0
    if direction not in ("u", "v"):
        raise DirectionError(f"direction: must be 'u' or 'v', got {direction!r}")
    return "uv".index(direction)


def direction_of(obj: DesignObject, axis: int) -> str | None:
    """The ``direction=`` a line writes for ``axis``: None on a curve."""
    return None if len(obj.directions) == 1 else "uv"[axis]


def unique_name(design: Design, base: str) -> str:
    """``base``, or ``base 2``, ``base 3``… (as the editor names new objects)."""
    names = set(design.names())
    if base not in names:
        return base
    k = 2
    while f"{base} {k}" in names:
        k += 1
    return f"{base} {k}"


def in_direction(obj: DesignObject, axis: int) -> str:
    """" in u" for a surface's axis, "" for a curve (the editor's command names end so)."""
    return f" in {'uv'[axis]}" if len(obj.directions) == 2 else ""


def checked_name(design: Design, name: Any, keep: str | None = None) -> str:
    if not isinstance(name, str) or not name.strip():
        raise ObjectNameError(f"name: must be a non-empty text, got {name!r}")
    if name != keep and name in design.names():
        raise ObjectNameError(f"name: {name!r} is already used; names must be unique")
    return name
