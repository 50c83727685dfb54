"""View › Snap and View › Working Plane: the snap bar's toggles, the working planes (world XY /
YZ / ZX, the view plane, through three selected points) and Keep Planar, as actions."""
from __future__ import annotations

from typing import Callable

import numpy as np
from PyQt6.QtGui import QAction, QActionGroup

from app.actions import ALWAYS, ActionSpec
from app.editor import EditorContext
from app.interaction.placement import SNAP_KINDS, Placement
from app.scene.projection import view_normal
from core.geometry.planes import Plane, PlaneError, plane_from_points

SNAP_TIPS = {"Grid": "Snap dragged points to the grid", "Points": "Snap to other objects' control points",
             "Ends": "Snap to curve ends", "Midpoints": "Snap to curve midpoints (by arc length)",
             "Near": "Snap to the nearest point on a curve", "Knots": "Snap to the curve points at the knots",
             "Origin": "Snap to the origin"}
SNAP_KEYS = {"Grid": "Alt+1", "Points": "Alt+2", "Ends": "Alt+3", "Midpoints": "Alt+4", "Near": "Alt+5",
             "Knots": "Alt+6", "Origin": "Alt+7"}
PLANES = (("Free (Facing the Camera)", "free"), ("World &XY", "xy"), ("World &YZ", "yz"), ("World &ZX", "zx"),
          ("&View Plane", "view"), ("Through &Three Selected Points", "three"))


class PlacementControl:
    """What the snap and working-plane actions do to the view's :class:`Placement`."""

    def __init__(self, ctx: EditorContext, on_plane: Callable[[Plane | None], None]) -> None:
        self.ctx, self.on_plane = ctx, on_plane
        self.placement = Placement(ctx.plotter, ctx.doc)      # the view feature's snap filter
        self.plane_actions: dict[str, QAction] = {}
        self.group = QActionGroup(ctx.parent)
        self.group.setExclusive(True)

    def set_snap(self, name: str, on: bool) -> None:
        (self.placement.snaps.add if on else self.placement.snaps.discard)(name)
        self.ctx.notify(f"Snap to {name.lower()} {'on' if on else 'off'}")

    def set_plane(self, name: str) -> bool:
        """Choose the working plane; a plane that cannot be made says why and keeps the old one."""
        try:
            plane = self._make_plane(name)
        except PlaneError as exc:
            self.ctx.messages.show_error("Working plane", [str(exc)])
            self._check_current()
            return False
        self.placement.plane = plane
        self._check_current(name)
        self.on_plane(plane)                                          # the ground grid follows it
        self.ctx.notify("Working plane: " + ("none (drags face the camera)" if plane is None else name))
        self.ctx.viewport.request_render()
        return True

    def _make_plane(self, name: str) -> Plane | None:
        if name == "free":
            return None
        if name in ("xy", "yz", "zx"):
            return Plane.world(name)
        if name == "view":
            camera = self.ctx.plotter.renderer.GetActiveCamera()
            return Plane.through(np.array(camera.GetFocalPoint()), view_normal(self.ctx.plotter.renderer),
                                 np.cross(view_normal(self.ctx.plotter.renderer), camera.GetViewUp()))
        doc = self.ctx.doc
        obj = doc.selected_object()
        if obj is None or len(doc.selected_points) != 3:
            raise PlaneError("points: select exactly three control points to put a working plane through them")
        pts = obj.points3d()[[obj.flat_of(k) for k in doc.selected_points]]
        return plane_from_points(*pts)

    def _check_current(self, name: str | None = None) -> None:
        if name is None:
            plane = self.placement.plane
            name = "free" if plane is None else next(
                (n for n in ("xy", "yz", "zx") if np.allclose(plane.normal, Plane.world(n).normal)
                 and not np.any(plane.origin)), "view")
        for key, action in self.plane_actions.items():
            action.setChecked(key == name)

    def set_keep_planar(self, on: bool) -> None:
        self.placement.keep_planar = bool(on)


def placement_specs(ctx: EditorContext, on_plane: Callable[[Plane | None], None]
                    ) -> tuple[list[ActionSpec], PlacementControl]:
    control = PlacementControl(ctx, on_plane)
    specs = [ActionSpec(f"view.snap.{name.lower()}", "View/Snap", f"&{name}",
                        lambda on, n=name: control.set_snap(n, on), SNAP_KEYS[name], SNAP_TIPS[name], ALWAYS,
                        checkable=True) for name in SNAP_KINDS]
    for text, name in PLANES:
        action = QAction(text, ctx.parent)
        action.setCheckable(True)
        action.setChecked(name == "free")
        control.group.addAction(action)
        control.plane_actions[name] = action
        specs.append(ActionSpec(f"view.plane.{name}", "View/Working Plane", text,
                                lambda _on, n=name: control.set_plane(n), None,
                                "Drags and new points stay on " + ("the plane facing the camera" if name == "free"
                                                                   else f"the {text.replace('&', '')} plane"),
                                ALWAYS, checkable=True, qaction=action, section="planes"))
    keep = QAction("&Keep Planar", ctx.parent)
    keep.setCheckable(True)
    keep.setChecked(True)
    specs.append(ActionSpec("view.plane.keep_planar", "View/Working Plane", "&Keep Planar", control.set_keep_planar,
                            None, "A planar curve dragged in any view stays in its plane", ALWAYS, checkable=True,
                            qaction=keep, section="keep"))
    return specs, control
