"""A point object in a design file (format version 4): ``{"type": "point", "name": ...,
"location": [x, y, z], "display": {"color": "#rrggbb", "visible": true}}``.

Reading checks the location as the loader checks control points (three finite numbers within
the representable range); an error names its field, e.g. ``location[2]: must be a finite number
of at most 1e+40, got 1e+41``, and the loader puts ``objects[i].`` before it.
"""
from __future__ import annotations

import math
from typing import Any

from .json_text import shown
from .limits import LIMITS_NOTE, MAX_COORDINATE
from .model import PointDisplay, PointLocationError, PointObject

#: the design format version that first holds point objects
POINT_VERSION = 4


def point_to_dict(obj: PointObject) -> dict[str, Any]:
    return {"type": "point", "name": obj.name, "location": [float(c) for c in obj.location],
            "display": {"color": obj.display.color, "visible": bool(obj.display.visible)}}


def point_from_dict(data: dict[str, Any]) -> PointObject:
    """The point object of a file's entry (the schema has checked the field types)."""
    location = data["location"]
    if not isinstance(location, list) or len(location) != 3:
        raise PointLocationError(f"location: must be 3 numbers [x, y, z], got {shown(location)}")
    for i, value in enumerate(location):
        try:
            number = float(value)
        except (TypeError, ValueError, OverflowError):
            number = math.nan
        if isinstance(value, bool) or not (math.isfinite(number) and abs(number) <= MAX_COORDINATE):
            raise PointLocationError(f"location[{i}]: must be a finite number of at most {MAX_COORDINATE:g} "
                                     f"({LIMITS_NOTE}), got {shown(value)}")
    display = data.get("display", {})
    args = {k: display[k] for k in ("color", "visible") if k in display}
    return PointObject(data["name"], (float(location[0]), float(location[1]), float(location[2])),
                       PointDisplay(**args))
