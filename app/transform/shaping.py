"""Edit › Proportional Editing (falloff, symmetry), Curve › Edit Points, Surface › Drag by a Point
on It, Edit › Keep Ends When Dragging and Edit › Gumball: the
actions that switch the view's shaping modes on and what they drive.

The modes are tools of the view (:mod:`app.interaction.proportional_drag`,
:mod:`app.interaction.edit_points`, :mod:`app.interaction.curve_drag`,
:mod:`app.interaction.surface_drag`, :mod:`app.interaction.gumball`), which this feature makes
and contributes (``Feature.tools``); it declares their actions and gives the gumball its
selection: the centre of the selected objects or points, a preview of them mapped, and the map
(a move, or a rotation or scale about the centre) as one undo step through :mod:`core.transforms`
(by :func:`app.transform.apply.apply_matrix`).
"""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtGui import QAction, QActionGroup

from app.actions import ALWAYS, ActionSpec
from app.editor import EditorContext, Feature
from app.interaction.curve_drag import CurveDrag
from app.interaction.edit_points import EditPointHandles
from app.interaction.gumball import Gumball
from app.interaction.proportional_drag import ProportionalDrag
from app.interaction.rubber_band import snap_step
from app.interaction.surface_drag import SurfaceDrag
from app.interaction.tool import CURVE_DRAG, EDIT_POINTS, GUMBALL, PROPORTIONAL, SURFACE_DRAG, ToolSpec
from core.design.model import DesignObject
from core.edit.proportional import FALLOFFS

from .apply import apply_matrix, has_targets, mapped_object, selection_centre, selection_points, targets

FALLOFF_TIPS = {"constant": "Neighbours inside the radius move as much as the dragged point",
                "linear": "Neighbours move less in proportion to their distance from the dragged point",
                "smooth": "Neighbours follow with a smooth falloff (zero slope at the point and at the radius)"}


class GumballMoves:
    """The gumball's selection: its centre, a preview of it moved, the move as one undo step.

    When whole objects move (objects selected, or every point of the current one), the preview is
    the scene's user matrix on their actors — exact, the maps being affine — and the document
    changes once, at the release; a subset of points is previewed through the document."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.start: list[tuple[int, DesignObject]] | None = None
        self.keys: tuple[Any, ...] = ()
        self.whole = False                # the preview is the actors' user matrix

    def centre(self) -> np.ndarray | None:
        return selection_centre(self.ctx.doc) if has_targets(self.ctx.doc) else None

    def step(self) -> float:
        pts = selection_points(self.ctx.doc)
        return float(snap_step(pts)) if len(pts) else 1.0

    def preview(self, matrix: np.ndarray) -> None:
        doc = self.ctx.doc
        if self.start is None:
            ids, self.keys = targets(doc)
            self.start = [(i, doc.object(i)) for i in ids]
            self.whole = not self.keys or (len(ids) == 1 and len(set(self.keys)) == len(doc.object(ids[0]).points3d()))
        if self.whole:
            self.ctx.scene.show_mapped([i for i, _ in self.start], matrix)
            return
        for i, obj in self.start:
            doc.set_object(i, mapped_object(obj, matrix, self.keys))

    def restore(self) -> None:
        start, self.start = self.start, None
        if self.whole:
            self.ctx.scene.show_mapped([i for i, _ in start or []], None)
            return
        for i, obj in start or []:
            self.ctx.doc.set_object(i, obj)

    def commit(self, matrix: np.ndarray, text: str) -> None:
        self.restore()                  # then the map from the objects as they were, as one step
        try:
            count = apply_matrix(self.ctx.doc, self.ctx.undo, matrix, text)
        except ValueError as error:     # a map core refuses (a singular scale) changes nothing
            self.ctx.notify(f"{text}: refused, {error}")
            return
        what = text[len("Gumball "):]
        self.ctx.notify(f"{what[:1].upper()}{what[1:]} ({count} object{'s' if count != 1 else ''})")


class Shaping:
    """The shaping modes of the view and their settings."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.proportional = ProportionalDrag(ctx.tools)
        self.edit_points = EditPointHandles(ctx.tools)
        self.curve_drag = CurveDrag(ctx.tools)         # a press on a curve's line drags the curve
        self.surface_drag = SurfaceDrag(ctx.tools)     # and on a surface, when Drag by a Point is ticked
        self.moves = GumballMoves(ctx)
        self.gumball = Gumball(ctx.tools, self.moves.centre, self.moves.preview, self.moves.commit,
                               self.moves.restore, self.moves.step)
        for signal in (ctx.doc.selection_changed, ctx.doc.geometry_changed, ctx.doc.points_moved, ctx.doc.reset):
            signal.connect(self._selection_changed)
        self.falloff_group = QActionGroup(ctx.parent)
        self.falloff_group.setExclusive(True)

    def _selection_changed(self, *_: object) -> None:
        """The selection or the design changed: the gumball moves to the new centre (its own drag's
        previews move it themselves)."""
        if self.gumball.enabled and self.gumball.gesture is None:
            self.gumball.refresh()

    def set_proportional(self, on: bool) -> None:
        self.proportional.enabled = bool(on)
        radius = self.proportional.radius
        size = "" if radius is None else f", radius {radius:.4g}"
        self.ctx.notify(f"Proportional editing {'on' if on else 'off'} ({self.proportional.kind}{size}; "
                        "the wheel while dragging or Alt+wheel changes the radius)" if on else
                        "Proportional editing off")

    def set_falloff(self, kind: str) -> None:
        self.proportional.set_kind(kind)
        self.ctx.notify(f"Proportional falloff: {kind}")

    def set_symmetry(self, axis: str, on: bool) -> None:
        (self.proportional.symmetry.add if on else self.proportional.symmetry.discard)(axis)
        self.ctx.notify(f"Proportional {axis.upper()} symmetry {'on' if on else 'off'}")

    def set_edit_points(self, on: bool) -> None:
        self.edit_points.set_enabled(on)
        if on and self.edit_points.curve() is None:
            self.ctx.notify("Edit points on: select a curve to see the points it passes through")
        else:
            self.ctx.notify(f"Edit points {'on' if on else 'off'}")

    def tools(self) -> list[ToolSpec]:
        """The shaping tools, the gumball's arrows on top of the edit points and the point drags."""
        p = self.proportional
        return [ToolSpec(self.gumball, GUMBALL), ToolSpec(self.edit_points, EDIT_POINTS),
                ToolSpec(p, PROPORTIONAL, lambda: p.enabled), ToolSpec(self.curve_drag, CURVE_DRAG),
                ToolSpec(self.surface_drag, SURFACE_DRAG, lambda: self.surface_drag.enabled)]

    def set_keep_ends(self, on: bool) -> None:
        self.curve_drag.keep_ends = self.surface_drag.keep_ends = bool(on)
        self.ctx.notify("Dragging a curve or surface by a point on it keeps its ends and corners" if on else
                        "Keep ends off: a drag by a point on a curve or surface may move its ends and corners")

    def set_surface_drag(self, on: bool) -> None:
        self.surface_drag.enabled = bool(on)
        self.ctx.notify("Drag surfaces by a point on them: press on a surface and drag (the camera turns "
                        "from empty space)" if on else "Surface drag off: a press on a surface turns the camera")

    def set_gumball(self, on: bool) -> None:
        self.gumball.set_enabled(on)
        self.ctx.notify("Gumball on: drag an arrow to move, a ring to rotate, a box to scale (Shift: uniformly; "
                        "Ctrl: in steps)" if on
                        else "Gumball off")

    def reset(self) -> None:
        self.edit_points.refresh()
        self.gumball.refresh()


def build(ctx: EditorContext) -> tuple[Feature, Shaping]:
    shaping = Shaping(ctx)
    specs = [ActionSpec("edit.proportional", "Edit", "Proportional E&diting", shaping.set_proportional, "O",
                        "A dragged control point carries its neighbours with a falloff over a radius "
                        "(the wheel while dragging changes it)", ALWAYS, checkable=True, section="proportional")]
    for kind in FALLOFFS:
        action = QAction(f"&{kind.capitalize()}", ctx.parent)
        action.setCheckable(True)
        action.setChecked(kind == shaping.proportional.kind)
        shaping.falloff_group.addAction(action)
        specs.append(ActionSpec(f"edit.proportional.{kind}", "Edit/Proportional Falloff", f"&{kind.capitalize()}",
                                lambda _on, k=kind: shaping.set_falloff(k), None, FALLOFF_TIPS[kind], ALWAYS,
                                checkable=True, qaction=action, section="proportional"))
    for axis in "xyz":
        specs.append(ActionSpec(f"edit.proportional.symmetry_{axis}", "Edit/Proportional Symmetry",
                                f"&{axis.upper()} Symmetry", lambda on, a=axis: shaping.set_symmetry(a, on), None,
                                f"Proportional drags move the points mirrored across the world {axis.upper()} = 0 "
                                "plane too", ALWAYS, checkable=True, section="proportional"))
    specs.append(ActionSpec("curve.edit_points", "Curve", "Edit Points on &Curve", shaping.set_edit_points,
                            "Ctrl+Shift+P",
                            "Show the points the current curve passes through; drag one to re-solve the curve",
                            ALWAYS, checkable=True, section="edit points"))
    specs.append(ActionSpec("surface.drag_point", "Surface", "&Drag by a Point on It", shaping.set_surface_drag,
                            "Ctrl+Shift+U",
                            "A press on a surface grabs the point under the cursor: the net follows by the least "
                            "change that keeps that point under the mouse", ALWAYS, checkable=True,
                            section="edit points"))
    keep = QAction("&Keep Ends When Dragging", ctx.parent)
    keep.setCheckable(True)
    keep.setChecked(True)
    specs.append(ActionSpec("edit.keep_ends", "Edit", "&Keep Ends When Dragging", shaping.set_keep_ends, None,
                            "A curve or surface dragged by a point on it keeps its ends and corners where they are",
                            ALWAYS, checkable=True, qaction=keep, section="proportional"))
    specs.append(ActionSpec("edit.gumball", "Edit", "&Gumball", shaping.set_gumball, "Ctrl+Shift+G",
                            "Handles at the selection's centre: arrows move it along an axis, rings rotate it, "
                            "boxes scale it (Shift: uniformly, Ctrl: in steps)",
                            ALWAYS, checkable=True, section="proportional"))
    return Feature(actions=specs, reset=shaping.reset, tools=shaping.tools()), shaping
