"""The Curve and Surface menus, declared once over an axis: every operation of
:class:`~app.operations.operations.Operations` for a curve (axis 0) and for a surface in u and
in v, each an :class:`~app.actions.ActionSpec` greyed out unless such an object is selected."""
from __future__ import annotations

from functools import partial
from typing import Callable

from app.actions import ALWAYS, CURVE, SURFACE, ActionSpec, Rule
from app.editor import EditorContext, Feature

from .operations import Operations

#: (id, text, method, tip, section) of each operation along an axis; "{d}" is " in u" etc.
OPERATIONS: tuple[tuple[str, str, str, str, str], ...] = (
    ("insert_knot", "&Insert Knot{d}…", "insert_knot",
     "Insert a knot{d} at a typed value, with a multiplicity (A5.1, shape kept)", "knots"),
    ("remove_knot", "&Remove Knot{d}…", "remove_knot",
     "Remove a knot{d} (A5.8), showing the deviation and the new shape first", "knots"),
    ("elevate", "&Elevate Degree{d}", "elevate", "Raise the degree{d} by one (A5.9, shape kept)", "degree"),
    ("reduce", "Re&duce Degree{d}…", "reduce", "Lower the degree{d} by one, showing the deviation first", "degree"),
    ("split", "&Split{d} at…", "split", "Cut into two objects at a typed parameter{d}", "pieces"),
    ("bezier", "&Bézier Form{d}", "decompose",
     "Every knot{d} to multiplicity p: the control points become the Bézier points of each span (A5.6)", "pieces"),
    ("reverse", "Re&verse{d}", "reverse", "Traverse{d} the other way (shape kept)", "pieces"),
)


#: the Curve menu's operations by key
CURVE_KEYS = {"insert_knot": "Ctrl+K", "remove_knot": "Ctrl+Shift+K", "elevate": "Ctrl+Alt+Up",
              "reduce": "Ctrl+Alt+Down", "split": "Ctrl+Shift+X", "bezier": "Ctrl+Alt+B", "reverse": "Ctrl+Alt+V"}
#: the Surface menu's operations in u by key; in v the same key with Shift ("Alt+K" inserts a knot
#: in u, "Alt+Shift+K" in v). No letter of a menu bar mnemonic (Alt+F, E, A, C, S, V, T, H): the
#: surface's Reverse is Alt+R where the curve's is Ctrl+Alt+V. The degree is Alt+PgUp / PgDown, not
#: Alt+Up / Down: a focused combo box opens its list with Alt+Down (the shortcut would take it)
SURFACE_KEYS = {"insert_knot": "Alt+K", "remove_knot": "Alt+J", "elevate": "Alt+PgUp", "reduce": "Alt+PgDown",
                "split": "Alt+X", "bezier": "Alt+B", "reverse": "Alt+R"}


def surface_key(key: str, axis: int) -> str | None:
    """The shortcut of a surface operation in u (axis 0) or v (axis 1: Shift added)."""
    u = SURFACE_KEYS.get(key)
    return None if u is None else (u if axis == 0 else u.replace("Alt+", "Alt+Shift+", 1))


def operation_specs(ops: Operations) -> list[ActionSpec]:
    """The Curve menu (axis 0 of a curve) and the Surface menu (u and v), from one table."""
    specs: list[ActionSpec] = []
    # a surface's operations go in one submenu per direction, so each keeps its mnemonic
    targets: tuple[tuple[str, str, Rule, int, str], ...] = (
        ("curve", "Curve", CURVE, 0, ""), ("surface", "Surface/In u", SURFACE, 0, " in u"),
        ("surface", "Surface/In v", SURFACE, 1, " in v"))
    for kind, menu, rule, axis, words in targets:
        for key, text, method, tip, section in OPERATIONS:
            run: Callable[[], None] = partial(getattr(ops, method), axis)
            suffix = f".{'uv'[axis]}" if kind == "surface" else ""
            specs.append(ActionSpec(f"{kind}.{key}{suffix}", menu, text.format(d=""), run,
                                    CURVE_KEYS.get(key) if kind == "curve" else surface_key(key, axis),
                                    tip=tip.format(d=words), enabled_when=rule, section=section))
    specs.append(ActionSpec("curve.explode", "Curve", "Explode into Bé&zier Segments", ops.explode, "Ctrl+Alt+Z",
                            tip="The curve's Bézier segments (A5.6) as separate objects, each its own colour",
                            enabled_when=CURVE, section="pieces"))
    specs.append(ActionSpec("curve.tolerance", "Curve", "Set &Tolerance…", ops.ask_tolerance,
                            tip="Largest deviation a knot removal or degree reduction may cause",
                            enabled_when=ALWAYS, section="settings"))
    return specs


def build(ctx: EditorContext) -> tuple[Feature, Operations]:
    ops = Operations(ctx.doc, ctx.undo, ctx.notify, ctx.parent)
    return Feature(actions=operation_specs(ops)), ops
