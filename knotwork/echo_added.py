"""Verbs for objects a step added (the Add menu's kinds, Edit › Paste, a drop): a copy of an
object still in the design is ``knotwork.duplicate(original, name=…, index=…)``; any other curve,
surface or point is ``add_curve`` / ``add_surface`` / ``add_point`` with its points, degree,
knots (only where they are not the mode's own) and weights, plus ``set_display`` for display
settings that are not the defaults. Each line is *run* and kept only when it gives the object
exactly (its design-file JSON as text); otherwise the echo writes the exact form."""
from __future__ import annotations

import json
from dataclasses import asdict, replace
from typing import Any, Callable

from core.design.io import object_to_dict
from core.design.model import (
    CurveDisplay,
    CurveObject,
    Design,
    DesignObject,
    PointDisplay,
    PointObject,
    SurfaceDisplay,
    SurfaceObject,
)

from .lines import call
from .objects import ref_of, unique_name

Replay = Callable[[Design, list[str]], Design]


def added_lines(design: Design, objects: list[tuple[int, DesignObject]], run: Replay) -> list[str]:
    """Lines that add ``objects`` (each at its position of the design after the step, in that
    order) to ``design``; [] when one of them has no verb that gives it exactly."""
    lines: list[str] = []
    for index, obj in objects:
        found = _one(design, index, obj, run)
        if not found:
            return []
        lines += found
        items = list(design.objects)
        items.insert(index, obj)
        design = Design(tuple(items))
    return lines


def _one(design: Design, index: int, obj: DesignObject, run: Replay) -> list[str]:
    items = list(design.objects)
    items.insert(index, obj)
    goal = _text(Design(tuple(items)))
    for lines in _candidates(design, index, obj):
        try:
            if _text(run(design, lines)) == goal:
                return lines
        except Exception:                   # a candidate that fails is simply not the line
            continue
    return []


def _text(design: Design) -> str:
    return json.dumps([object_to_dict(o) for o in design.objects])


def _candidates(design: Design, index: int, obj: DesignObject) -> list[list[str]]:
    out: list[list[str]] = []
    at_end = index == len(design.objects)
    for k, other in enumerate(design.objects):
        if other.name != obj.name and replace(other, name=obj.name) == obj:
            default = unique_name(design, other.name + " copy")
            out.append([call("duplicate", ref_of(design, k), name=None if obj.name == default else obj.name,
                             index=None if index == k + 1 else index)])
            break
    if not at_end:                          # the add verbs place the object last
        return out
    if isinstance(obj, PointObject):
        made = call("add_point", list(obj.location), name=obj.name, color=obj.display.color)
        out.append(_with_display(made, obj, PointDisplay(color=obj.display.color)))
    elif isinstance(obj, CurveObject):
        g = obj.curve
        weights = g.weights if (g.weights != 1).any() else None
        knots = None if g.knots_generated else g.knots
        made = call("add_curve", g.control_points, int(g.degree), name=obj.name,
                    mode=None if g.mode == "clamped" else g.mode, knots=knots, weights=weights,
                    color=obj.display.color)
        out.append(_with_display(made, obj, CurveDisplay(color=obj.display.color)))
    elif type(obj) is SurfaceObject:        # a trimmed surface has no add verb: its exact form
        s = obj.surface
        weights = s.weights if (s.weights != 1).any() else None
        net_knots = None if all(s.knots_generated) else [None if generated else k
                                                         for generated, k in zip(s.knots_generated, s.knots)]
        degree: Any = s.degree[0] if s.degree[0] == s.degree[1] else tuple(s.degree)
        mode: Any = s.mode[0] if s.mode[0] == s.mode[1] else tuple(s.mode)
        made = call("add_surface", s.control_net, degree, name=obj.name, mode=None if mode == "clamped" else mode,
                    knots=net_knots, weights=weights, color=obj.display.color)
        out.append(_with_display(made, obj, SurfaceDisplay(color=obj.display.color)))
    return out


def _with_display(made: str, obj: DesignObject, default: Any) -> list[str]:
    """The add line, then ``set_display`` for the settings that differ from the defaults."""
    changes = {k: v for k, v in asdict(obj.display).items() if asdict(default).get(k) != v}
    return [made] + ([call("set_display", obj.name, **changes)] if changes else [])
