"""The modelling room's menu entries: Surface › From Curves (seven constructions) and the Curve
menu's "Curve to curve" section, each greyed out until enough curves are selected."""
from __future__ import annotations

from functools import partial
from typing import Any, Callable

from app.actions import CURVE, FOUR_CURVES, TWO_CURVES, TWO_SURFACES, ActionSpec, Rule
from app.editor import EditorContext, Feature

from .checks import CurveChecks
from .commands import Modelling

SURFACE_MENU = "Surface/From Curves"
THREE_CURVES = Rule("three selected curves",
                    lambda doc: sum(len(o.directions) == 1 for o in doc.selected_objects()) >= 3)
SECTION = "curve to curve"
#: shortcuts of the curve-to-curve commands (Rhino's letters where Ctrl+letter is free)
CURVE_KEYS = {"join": "Ctrl+J", "extend": "Ctrl+Alt+E", "offset": "Ctrl+Alt+O", "blend": "Ctrl+Shift+L",
              "match": "Ctrl+Alt+H", "intersect": "Ctrl+Alt+N", "intersect_points": "Ctrl+Alt+Shift+N",
              "continuity": "Ctrl+Alt+C"}
#: shortcuts of the common Surface › From Curves constructions (Loft, Revolve, Sweep, Extrude)
SURFACE_KEYS = {"loft": "Ctrl+L", "revolve": "Ctrl+R", "sweep": "Ctrl+Alt+W", "extrude": "Ctrl+Alt+X"}


def modelling_specs(modelling: Modelling, checks: CurveChecks) -> list[ActionSpec]:
    s = modelling.surface
    c = modelling.curve
    surfaces = [
        ("extrude", "&Extrude…", CURVE, "Extrude the current curve along a vector (exact)"),
        ("ruled", "&Ruled…", TWO_CURVES, "A ruled surface between the first two selected curves (exact)"),
        ("loft", "&Loft…", TWO_CURVES, "A skinned surface through the selected curves in selection order (P&T 10.3)"),
        ("loft_guided", "Loft with &Guides…", THREE_CURVES,
         "A loft through the first selected curves that follows the rest as guides (a Gordon surface, P&T 10.5)"),
        ("revolve", "Re&volve…", CURVE, "Revolve the current curve about an axis: the exact rational surface (A8.1)"),
        ("sweep", "&Sweep…", TWO_CURVES, "Sweep the first selected curve along the second (P&T 10.4)"),
        ("coons", "&Coons Patch…", FOUR_CURVES, "A bilinearly blended Coons patch bounded by four curves (P&T 10.5)"),
        ("gordon", "&Network (Gordon)…", FOUR_CURVES, "A Gordon surface through a network of curves (P&T 10.5)"),
    ]
    specs = [ActionSpec(f"surface.from.{key}", SURFACE_MENU, text, partial(s, key), SURFACE_KEYS.get(key), tip=tip,
                        enabled_when=rule)
             for key, text, rule, tip in surfaces]
    curves: list[tuple[str, str, Callable[[], Any], Rule, str]] = [
        ("join", "&Join", checks.join, TWO_CURVES, "Join the selected curves that meet end to end into one"),
        ("extend", "E&xtend…", partial(c, "extend"), CURVE, "Lengthen the current curve at one end"),
        ("offset", "&Offset…", partial(c, "offset"), CURVE, "A new curve at a distance from the current planar curve"),
        ("blend", "B&lend…", partial(c, "blend"), TWO_CURVES, "A bridge curve between two curve ends, G0 to G3"),
        ("match", "&Match…", partial(c, "match"), TWO_CURVES, "Change an end of the first curve to meet the second"),
        ("intersect", "I&ntersect", checks.intersect, TWO_CURVES,
         "Find where the two selected curves cross: listed in the Results panel and marked"),
        ("intersect_points", "Intersect, Ma&ke Points", partial(checks.intersect, add_points=True), TWO_CURVES,
         "Find where the two selected curves cross and add a point object at each crossing "
         "(intersection 1, 2, ...; one undo step)"),
        ("continuity", "Contin&uity Check", checks.check_continuity, TWO_CURVES,
         "The G0 / G1 / G2 deviations where the two selected curves meet"),
    ]
    specs += [ActionSpec(f"curve.{key}", "Curve", text, run, CURVE_KEYS.get(key), tip=tip, enabled_when=rule,
                         section=SECTION)
              for key, text, run, rule, tip in curves]
    specs.append(ActionSpec("surface.continuity", "Surface", "Continuit&y Check", checks.check_surfaces,
                            "Ctrl+Alt+Shift+C",
                            tip="G0 gap, G1 angle, G2 curvature jump along the nearest edges of two selected surfaces",
                            enabled_when=TWO_SURFACES, section="check"))
    return specs


def build(ctx: EditorContext) -> tuple[Feature, Modelling, CurveChecks]:
    modelling, checks = Modelling(ctx), CurveChecks(ctx)

    def reset() -> None:
        modelling.cancel()
        checks.reset()

    def close() -> None:
        modelling.cancel()
        checks.close()

    feature = Feature(actions=modelling_specs(modelling, checks), reset=reset, close=close)
    return feature, modelling, checks
