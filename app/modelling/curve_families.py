"""Curve › Curve to curve: Extend, Offset, Blend and Match (core.ops), as data like the surface
families. Extend and Match change the first selected curve (``replaces``); Offset and Blend add
a curve. The ends of two curves default to the nearest pair, as a person picks them."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

import numpy as np

from core import BSplineCurve, blend, extend, match, offset
from core.analysis.differential import curvature
from core.construct.boundary import ENDS, nearest_ends
from core.geometry.points import pad3
from core.ops.blend_fair import fold_warning

from .fields import Field
from .surface_families import size

MakeCurve = Callable[[Sequence[BSplineCurve], dict[str, Any]], tuple[BSplineCurve, str]]
CONTINUITIES = ("G0", "G1", "G2", "G3")


@dataclass(frozen=True)
class CurveFamily:
    name: str
    count: int
    replaces: bool
    fields: Callable[[Sequence[BSplineCurve]], list[Field]]
    make: MakeCurve
    intro: str


def _extend_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("length", "Length", round(size(curves) / 4, 3) or 1.0, "The arc length added"),
            Field("end", "At the", "end", "Which end grows", choices=ENDS),
            Field("kind", "Kind", "smooth", "smooth: the end span continued; line: along the tangent; "
                  "arc: a tangent arc of the end's curvature", choices=("smooth", "line", "arc"))]


def plane_normal(curve: BSplineCurve) -> tuple[float, float, float]:
    """The normal of the plane the curve's control points span (turned towards +z, +y, +x), or
    z where they do not span one (a straight line lies in many planes: the view's ground)."""
    points = pad3(curve.control_points)
    _, s, vt = np.linalg.svd(points - points.mean(axis=0))
    if not s[1] > 1e-9 * max(s[0], 1e-300):
        return (0.0, 0.0, 1.0)
    n = vt[-1]
    n = -n if n[np.flatnonzero(np.abs(n) > 1e-12)[-1]] < 0 else n
    return tuple(round(float(x), 12) + 0.0 for x in n)      # type: ignore[return-value]


def _offset_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("distance", "Distance", round(size(curves) / 10, 3) or 0.1,
                  "How far from the curve (> 0 to its left, seen from the plane normal)"),
            Field("normal", "Plane normal", plane_normal(curves[0]), "The normal of the curve's plane: x, y, z"),
            Field("tolerance", "Tolerance", 1e-5 * size(curves), "The largest error against the exact offset")]


def _two_end_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    ea, eb = nearest_ends(curves[0], curves[1])
    return [Field("end_a", "End of the first", ea, "Which end of the first selected curve", choices=ENDS),
            Field("end_b", "End of the second", eb, "Which end of the second selected curve", choices=ENDS),
            Field("continuity", "Continuity", "G2", "G0 meets, G1 also tangent, G2 also curvature, G3 also its rate",
                  choices=CONTINUITIES)]


def _blend_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return _two_end_fields(curves) + [Field("bulge", "Bulge", 1.0,
                                            "How far the bridge leaves each end: G1, 1 is a third of the gap; "
                                            "G2 and G3, 1 is the fairest bridge (least variation of curvature)")]


def _extend(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineCurve, str]:
    return extend(curves[0], values["length"], values["end"], values["kind"]), ""


def _offset(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineCurve, str]:
    curve, error = offset(curves[0], values["distance"], values["normal"], values["tolerance"])
    return curve, f"largest error against the exact offset {error:.3g}"


def _blend(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineCurve, str]:
    a, b = curves[0], curves[1]
    bridge = blend(a, values["end_a"], b, values["end_b"], values["continuity"], values["bulge"])
    ends = tuple(float(curvature(c, [c.domain[0 if end == "start" else 1]])[0])
                 for c, end in ((a, values["end_a"]), (b, values["end_b"])))
    folds = fold_warning(bridge.control_points, (ends[0], ends[1]))
    return bridge, f"Warning: {folds}; try a smaller bulge" if folds else ""


def _match(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineCurve, str]:
    return match(curves[0], values["end_a"], curves[1], values["continuity"], values["end_b"]), ""


CURVE_FAMILIES: dict[str, CurveFamily] = {
    "extend": CurveFamily("Extend", 1, True, _extend_fields, _extend, "The current curve made longer at one end."),
    "offset": CurveFamily("Offset", 1, False, _offset_fields, _offset,
                          "A new curve at a distance from the current (planar) curve."),
    "blend": CurveFamily("Blend", 2, False, _blend_fields, _blend,
                         "A new curve bridging an end of the first selected curve to an end of the second."),
    "match": CurveFamily("Match", 2, True, _two_end_fields, _match,
                         "The first selected curve changed at one end to meet the second."),
}
