"""Edit points (Rhino's EditPtOn): the points the current curve passes through, one
per control point (at its Greville abscissa, :func:`core.edit.edit_points.edit_points`), shown as
markers while the mode is on. A press on a marker drags that edit point: each move re-solves the
curve from its value at the press with :func:`core.edit.edit_points.move_edit_point` (the other
edit points stay where they are; knots, degree and weights are kept), so the edit point lands on
the cursor's point of the drag plane (facing the camera; the working plane or a planar curve's
own plane through the snap filters). The release pushes one undo step; Escape puts the curve back.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np

from app.scene.projection import world_to_display
from core.design.model import CurveObject, DesignObject
from core.edit.edit_points import edit_points, move_edit_point
from core.geometry.points import pad3

from .object_grab import Grab, ObjectGrabDrag
from .tool import ToolContext, ViewEvent

PICK_PIXELS = 9.0
MARKERS = "edit-points"
HELD = "edit-point-held"


@dataclass
class EditGrab(Grab):
    """The drag of edit point ``k`` of a curve."""

    k: int = 0


class EditPointHandles(ObjectGrabDrag):
    """The Edit Points mode of one view: its markers and the drag of one of them."""

    name = "edit_points"

    def __init__(self, ctx: ToolContext) -> None:
        super().__init__(ctx)
        self.doc = ctx.doc
        self.enabled = False
        doc = self.doc
        for signal in (doc.selection_changed, doc.geometry_changed, doc.points_moved, doc.display_changed,
                       doc.object_removed, doc.reset):
            signal.connect(lambda *_: self.refresh())

    def curve(self) -> tuple[int, CurveObject] | None:
        """(id, object) of the curve whose edit points are shown: the current object, a visible curve."""
        object_id = self.doc.selected_id
        if not self.enabled or object_id is None or object_id not in self.doc:
            return None
        obj = self.doc.object(object_id)
        if len(obj.directions) != 1 or not obj.display.visible:
            return None
        return object_id, cast(CurveObject, obj)             # one direction: a curve

    def points(self) -> np.ndarray:
        """The shown edit points (n, 3); empty when none are shown."""
        found = self.curve()
        return np.zeros((0, 3)) if found is None else pad3(edit_points(found[1].geometry)[1])

    def set_enabled(self, on: bool) -> None:
        self.enabled = bool(on)
        self.refresh()

    def refresh(self) -> None:
        pts = self.points()
        self.sketch.points(MARKERS, pts if len(pts) else None, color="#00b3b3", point_size=13,
                           render_points_as_spheres=True)
        self.ctx.request_render()

    def hit(self, x: float, y: float) -> int | None:
        """The index of the edit point marker under display pixel (x, y), if any."""
        pts = self.points()
        if not len(pts):
            return None
        d = np.linalg.norm(world_to_display(self.ctx.renderer, pts) - np.array([x, y], float), axis=1)
        k = int(np.argmin(d))
        return k if d[k] <= PICK_PIXELS else None

    # ------------------------------------------------------------------ the drag (a tool)
    def press(self, ev: ViewEvent) -> bool:
        k = self.hit(ev.x, ev.y)
        found = self.curve()
        if k is None or found is None:
            return False
        object_id, obj = found
        self.begin(EditGrab(object_id, obj, self.points()[k].copy(), k=k))
        return True

    def reshaped(self, grab: Grab, target: np.ndarray) -> DesignObject:
        assert isinstance(grab, EditGrab) and isinstance(grab.start_obj, CurveObject)
        curve = grab.start_obj.geometry
        return grab.start_obj.with_geometry(move_edit_point(curve, grab.k, target[: curve.dimension]))

    def mark(self, obj: DesignObject, at: np.ndarray) -> None:
        self.sketch.points(HELD, pad3(np.atleast_2d(at)), color="#e8175d", point_size=16,
                           render_points_as_spheres=True)

    def unmark(self) -> None:
        self.sketch.points(HELD, None)

    def step_text(self, grab: Grab) -> str:
        assert isinstance(grab, EditGrab)
        return f"Move edit point {grab.k}"
