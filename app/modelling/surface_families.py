"""Surface › From Curves: the options and the construction of each family (core.construct), as
data. ``make(curves, values)`` builds the surface from the selected curves (in selection order)
and the dialog's values; a broken rule raises the core's SplineError, which the dialog shows."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence, cast

import numpy as np

from core import BSplineCurve, BSplineSurface, SplineError, coons, extrude, gordon, loft, revolve, ruled, sweep
from core.construct.boundary import arrange_boundary, box_size
from core.construct.loft_guides import loft_guided
from core.construct.loft_tangent import end_tangency, surface_under
from core.construct.surfaces_sweep import FRAMES

from .fields import Field

Make = Callable[[Sequence[BSplineCurve], dict[str, Any]], tuple[BSplineSurface, str]]


@dataclass(frozen=True)
class Family:
    """One construction: its name (also the new surface's), how many curves it takes (at least
    ``fewest``; ``most`` None for any number), its options (from the curves, for defaults that
    fit them) and how it is made."""

    name: str
    fewest: int
    most: int | None
    fields: Callable[[Sequence[BSplineCurve]], list[Field]]
    make: Make
    intro: str


def size(curves: Sequence[BSplineCurve]) -> float:
    """The diagonal of the curves' control points' box (1 when they are all one point)."""
    return box_size(curves)


def _extrude_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("vector", "Vector", (0.0, 0.0, round(size(curves) / 2, 3) or 1.0),
                  "The direction and length of the extrusion: x, y, z")]


def _loft_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("degree", "Degree across", 3, "The degree across the sections (at most sections - 1)", low=1, high=9),
            Field("parameterization", "Parameterization", "chord_length", "How the sections are spaced in v",
                  choices=("chord_length", "centripetal", "uniform")),
            Field("closed", "Closed", False, "Loft back to the first section (needs at least 3)"),
            Field("start", "Start", "free", END_TIP, choices=END_CHOICES),
            Field("start_direction", "Start direction", (0.0, 0.0, 1.0), "The start's direction: x, y, z"),
            Field("end", "End", "free", END_TIP, choices=END_CHOICES),
            Field("end_direction", "End direction", (0.0, 0.0, 1.0), "The end's direction: x, y, z"),
            Field("magnitude", "End tangent size", 1.0, "Scales the end tangents (1: the chord to the next section)")]


END_CHOICES = ("free", "normal", "direction", "tangent")
END_TIP = ("free; normal to the (planar) section; along the direction below; or tangent to the surface of the "
           "design that the section lies on")
#: the key under which the commands hand a family the design's surfaces (for "tangent")
SURFACES = "surfaces"


def _end(values: dict[str, Any], which: str, section: BSplineCurve) -> object:
    choice = values[which]
    if choice == "tangent":
        return surface_under(section, values.get(SURFACES, ()), which)
    return values[f"{which}_direction"] if choice == "direction" else (None if choice == "free" else choice)


def _revolve_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("axis_point", "Axis point", (0.0, 0.0, 0.0), "A point on the axis of revolution: x, y, z"),
            Field("axis_direction", "Axis direction", (0.0, 1.0, 0.0), "The direction of the axis: x, y, z"),
            Field("angle", "Angle (degrees)", 360.0, "How far to turn, up to a full turn (360), either sign")]


def _sweep_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("frame", "Frame", "rotation_minimizing", "How the profile turns along the rail", choices=FRAMES),
            Field("tolerance", "Tolerance", 1e-4 * size(curves), "The largest deviation from the exact sweep")]


def _gordon_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("u_count", "Curves in u", max(2, len(curves) // 2),
                  "How many of the selected curves (the first ones) run in u; the rest run in v",
                  low=2, high=max(2, len(curves) - 2))]


def _no_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return []


def _extrude(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    return extrude(curves[0], values["vector"]), ""


def _ruled(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    return ruled(curves[0], curves[1]), ""


def _loft(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    start, end = _end(values, "start", curves[0]), _end(values, "end", curves[-1])
    surface, v = loft(list(curves), values["degree"], values["parameterization"], values["closed"],
                      with_parameters=True, start=start, end=end, magnitude=values["magnitude"])
    note = (f"degree across {surface.degree[1]}, sections at v = "
            + ", ".join(f"{x:.4g}" for x in np.asarray(v)[:len(curves)]))
    for which, condition in (("start", start), ("end", end)):
        if values[which] == "tangent":
            tangency = end_tangency(surface, which, cast(BSplineSurface, condition))
            note += f"; {which} tangent to the surface within a sine of {tangency:.2g}"
    return surface, note


def _guided_fields(curves: Sequence[BSplineCurve]) -> list[Field]:
    return [Field("sections", "Sections", max(2, len(curves) - 1),
                  "How many of the selected curves (the first ones) are sections; the rest are guides across them",
                  low=2, high=max(2, len(curves) - 1))]


def _guided(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    k = values["sections"]
    if not 2 <= k <= len(curves) - 1:
        raise SplineError(f"Sections: must leave at least one guide, got {k} of {len(curves)} curves")
    surface, notes = loft_guided(list(curves[:k]), list(curves[k:]))
    return surface, "; ".join(notes)


def _revolve(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    return revolve(curves[0], values["axis_point"], values["axis_direction"], np.radians(values["angle"])), ""


def _sweep(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    surface, error = sweep(curves[0], curves[1], values["frame"], values["tolerance"])
    return surface, f"largest deviation from the exact sweep {error:.3g}"


def _coons(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    return coons(*arrange_boundary(curves)), ""


def _gordon(curves: Sequence[BSplineCurve], values: dict[str, Any]) -> tuple[BSplineSurface, str]:
    k = values["u_count"]
    if not 2 <= k <= len(curves) - 2:
        raise SplineError(f"Curves in u: must leave at least two curves in each direction, got {k} of {len(curves)}")
    return gordon(list(curves[:k]), list(curves[k:])), ""


FAMILIES: dict[str, Family] = {
    "extrude": Family("Extrusion", 1, 1, _extrude_fields, _extrude, "The current curve moved along a vector."),
    "ruled": Family("Ruled", 2, 2, _no_fields, _ruled, "Straight lines between the first two selected curves."),
    "loft": Family("Loft", 2, None, _loft_fields, _loft, "A surface through the selected curves, in selection order."),
    "loft_guided": Family("Guided loft", 3, None, _guided_fields, _guided,
                          "A loft through the first selected curves (the sections) that also follows the rest "
                          "(guides running across them): a Gordon surface of the network."),
    "revolve": Family("Revolution", 1, 1, _revolve_fields, _revolve, "The current curve turned about an axis."),
    "sweep": Family("Sweep", 2, 2, _sweep_fields, _sweep,
                    "The first selected curve (the profile) swept along the second (the rail)."),
    "coons": Family("Coons patch", 4, 4, _no_fields, _coons, "A patch bounded by the four selected curves."),
    "gordon": Family("Network", 4, None, _gordon_fields, _gordon,
                     "A surface through a network: the first curves run in u, the rest cross them in v."),
}
