"""A trimmed surface's loops in a design file (format version 3): ``"trim": {"outer": [...],
"inner": [[...], ...]}`` beside the surface's own fields, each loop a list of 2-D pcurves
written as a curve is (degree, mode, control_points, weights when rational, knots when given).

Reading builds each pcurve with the curve constructor and the loops with the trim's rules
(:mod:`core.trim.model`); an error names its place, e.g. ``trim.inner[1][0].weights[2]: ...`` or
``trim.inner[0]: must run clockwise ...``, and the loader puts ``objects[i].`` before it.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.trim.model import TrimError, TrimLoop, TrimmedSurface

from .model import SurfaceDisplay, TrimmedSurfaceObject

PCURVE_FIELDS = ("degree", "mode", "control_points", "weights", "knots")


def pcurve_to_dict(curve: BSplineCurve) -> dict[str, Any]:
    out: dict[str, Any] = {"degree": curve.degree, "mode": curve.mode, "control_points": curve.control_points.tolist()}
    if np.any(curve.weights != 1):
        out["weights"] = curve.weights.tolist()
    if not curve.knots_generated:
        out["knots"] = curve.knots.tolist()
    return out


def trim_to_dict(obj: TrimmedSurfaceObject) -> dict[str, Any]:
    trimmed = obj.trimmed
    return {"outer": [pcurve_to_dict(c) for c in trimmed.outer.curves],
            "inner": [[pcurve_to_dict(c) for c in loop.curves] for loop in trimmed.inner]}


def _prefixed(place: str, exc: SplineError) -> SplineError:
    text = str(exc)
    head, sep, tail = text.partition(":")
    return type(exc)(f"{place}.{head}{sep}{tail}" if sep and not head.startswith(("loop", "outer", "inner"))
                     else f"{place}: {text}")


def pcurve_from_dict(data: Any, place: str) -> BSplineCurve:
    if not isinstance(data, dict):
        raise TrimError(f"{place}: must be a pcurve object (degree, mode, control_points), got {type(data).__name__}")
    try:
        curve = BSplineCurve(data["control_points"], data.get("degree", 3), knots=data.get("knots"),
                             weights=data.get("weights"), mode=data.get("mode", "clamped"))
    except SplineError as exc:
        raise _prefixed(place, exc) from None
    except (KeyError, TypeError, ValueError) as exc:
        raise TrimError(f"{place}: not a pcurve ({exc})") from None
    if curve.dimension != 2:
        raise TrimError(f"{place}.control_points: a pcurve has 2 coordinates (u, v) per point, got {curve.dimension}")
    return curve


def loop_from_dict(data: Any, place: str) -> TrimLoop:
    if not isinstance(data, list) or not data:
        raise TrimError(f"{place}: must be a non-empty list of pcurves")
    curves = tuple(pcurve_from_dict(c, f"{place}[{k}]") for k, c in enumerate(data))
    try:
        return TrimLoop(curves)
    except TrimError as exc:
        raise TrimError(f"{place}: {str(exc).removeprefix('loop: ').removeprefix('loop.')}") from None


def trimmed_from_dict(name: str, surface: BSplineSurface, display: SurfaceDisplay, data: Any) -> TrimmedSurfaceObject:
    """The trimmed surface object of a file's ``trim`` block (errors name ``trim....``)."""
    if not isinstance(data, dict) or "outer" not in data:
        raise TrimError("trim: must be an object with an 'outer' loop (and 'inner' loops)")
    outer = loop_from_dict(data["outer"], "trim.outer")
    inner = data.get("inner", [])
    if not isinstance(inner, list):
        raise TrimError("trim.inner: must be a list of loops")
    holes = tuple(loop_from_dict(loop, f"trim.inner[{k}]") for k, loop in enumerate(inner))
    try:
        TrimmedSurface(surface, outer, holes)
    except TrimError as exc:
        raise TrimError(f"trim.{exc}") from None
    return TrimmedSurfaceObject(name, surface, display, outer, holes)
