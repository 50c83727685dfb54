"""Verbs from curves to curves: the editor's Curve › Join, Extend, Offset, Blend and Match, each
one undo step, each computed with the same :mod:`core.ops` call and the same defaults as its
command, so the line the editor echoes replays to the same design, bit for bit.

Extend and Match change their (first) curve in place; Offset and Blend add a curve (named
"Offset", "Blend", … unless ``name`` is given) and return its name; Join replaces its curves by
one ("Joined")."""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from core import BSplineCurve
from core import blend as _blend
from core import extend as _extend
from core import join as _join
from core import match as _match
from core import offset as _offset
from core.construct.boundary import box_size, nearest_ends
from core.design.model import CurveObject
from core.errors import SplineError

from .from_curves import new_name, source_curves
from .lines import call
from .objects import ObjectRef
from .session import current

#: the editor's Join takes ends this close, relative to the curves' size
JOIN_TOLERANCE = 1e-6
ENDS = ("start", "end")


def _end(value: str, field: str) -> str:
    if value not in ENDS:
        raise SplineError(f"{field}: must be 'start' or 'end', got {value!r}")
    return value


def _replace(ref: ObjectRef, curve: BSplineCurve, text: str, line: str) -> None:
    s = current()
    index = source_curves([ref])[2][0]
    obj = s.design().objects[index]
    assert isinstance(obj, CurveObject)                 # source_curves took curves only
    s.replace(index, obj.with_geometry(curve), text, line)


def _add_curve(curve: BSplineCurve, name: str, text: str, line: str) -> str:
    current().insert(CurveObject(name, curve), None, text, line)
    return name


def extend(curve: ObjectRef, length: float, end: str = "end", kind: str = "smooth") -> None:
    """Make the curve longer by the arc ``length`` at its ``end`` ("start" or "end"): ``kind``
    "smooth" continues the end span, "line" goes along the tangent, "arc" is a tangent arc of
    the end's curvature (Curve › Extend).

    >>> knotwork.extend("rail", 0.5, end="start", kind="line")
    """
    (geometry,), refs, indices = source_curves([curve])
    result = _extend(geometry, length, _end(end, "end"), kind)
    text = f"Extend {current().design().objects[indices[0]].name}"
    _replace(curve, result, text, call("extend", refs[0], float(length), end=None if end == "end" else end,
                                       kind=None if kind == "smooth" else kind))


def offset(curve: ObjectRef, distance: float, normal: ArrayLike | None = None, tolerance: float | None = None, *,
           name: str | None = None) -> tuple[str, float]:
    """A new curve at ``distance`` from the planar curve (> 0 to its left seen from ``normal``,
    the plane's normal; default: the core's choice from the control points), within
    ``tolerance`` of the exact offset (default 1e-5 of the curve's size, as the dialog).
    Returns its name and the largest error found (a sampled estimate)."""
    (geometry,), refs, indices = source_curves([curve])
    limit = 1e-5 * box_size([geometry]) if tolerance is None else float(tolerance)
    plane = None if normal is None else tuple(float(x) for x in np.asarray(normal, float).reshape(-1))
    result, error = _offset(geometry, distance, plane, limit)
    name = new_name(name, "Offset")
    text = f"Offset of {current().design().objects[indices[0]].name}"
    line = call("offset", refs[0], float(distance), plane,
                tolerance=None if limit == 1e-5 * box_size([geometry]) else limit, name=name)
    return _add_curve(result, name, text, line), float(error)


def blend(first: ObjectRef, second: ObjectRef, end_a: str | None = None, end_b: str | None = None,
          continuity: str = "G2", bulge: float = 1.0, *, name: str | None = None) -> str:
    """A new curve bridging ``end_a`` of the first curve to ``end_b`` of the second (default:
    the two ends nearest each other), meeting them with ``continuity`` G0 to G3; ``bulge``
    scales how far it leaves each end (G2 and G3: 1 is the fairest bridge). Curve › Blend.

    >>> knotwork.blend("left", "right", continuity="G2", name="bridge")
    """
    (a, b), refs, indices = source_curves([first, second])
    near = nearest_ends(a, b)
    ea = near[0] if end_a is None else _end(end_a, "end_a")
    eb = near[1] if end_b is None else _end(end_b, "end_b")
    bridge = _blend(a, ea, b, eb, continuity, bulge)
    name = new_name(name, "Blend")
    design = current().design()
    text = f"Blend of {', '.join(design.objects[i].name for i in indices)}"
    line = call("blend", *refs, end_a=None if ea == near[0] else ea, end_b=None if eb == near[1] else eb,
                continuity=None if continuity == "G2" else continuity, bulge=None if bulge == 1.0 else float(bulge),
                name=name)
    return _add_curve(bridge, name, text, line)


def match(curve: ObjectRef, target: ObjectRef, end_a: str | None = None, end_b: str | None = None,
          continuity: str = "G2") -> None:
    """Change the curve at ``end_a`` to meet ``end_b`` of ``target`` with ``continuity``
    (default ends: the two nearest each other). Curve › Match."""
    (a, b), refs, indices = source_curves([curve, target])
    near = nearest_ends(a, b)
    ea = near[0] if end_a is None else _end(end_a, "end_a")
    eb = near[1] if end_b is None else _end(end_b, "end_b")
    result = _match(a, ea, b, continuity, eb)
    text = f"Match {current().design().objects[indices[0]].name}"
    _replace(curve, result, text, call("match", *refs, end_a=None if ea == near[0] else ea,
                                       end_b=None if eb == near[1] else eb,
                                       continuity=None if continuity == "G2" else continuity))


def join(curves: Sequence[ObjectRef], tolerance: float | None = None, *, name: str | None = None) -> str:
    """Replace curves that meet end to end by the one curve they make ("Joined", placed last);
    ends may miss by ``tolerance`` (default 1e-6 of the curves' size, as Curve › Join)."""
    geometries, refs, indices = source_curves(curves)
    if len(geometries) < 2:
        raise SplineError(f"curves: a join takes at least 2 curves, got {len(geometries)}")
    if len(set(indices)) != len(indices):
        raise SplineError("curves: a curve is named twice")
    default = JOIN_TOLERANCE * box_size(geometries)
    joined = _join(geometries, default if tolerance is None else float(tolerance))
    s = current()
    text = f"Join {', '.join(s.design().objects[i].name for i in indices)}"
    given = name
    with s.step(text):
        for index in sorted(indices, reverse=True):
            s.remove(index, text, "")
        name = new_name(given, "Joined")             # named among the curves that remain, as the editor
        line = call("join", refs, tolerance=None if tolerance is None or tolerance == default else float(tolerance),
                    name=name)
        s.insert(CurveObject(name, joined), None, text, line)
    return name
