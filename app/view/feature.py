"""The View menu's camera actions and the view toolbar: standard views, Fit, 2-D mode and the
grid, declared as actions of the editor context; and the view's own tools: dragging control
points, Ctrl+click to add one, the clicks a measurement waits for, with the working plane and
the snaps as their snap filter."""
from __future__ import annotations

from PyQt6.QtGui import QAction

from app.actions import ALWAYS, ActionSpec
from app.editor import EditorContext, Feature
from app.interaction.add_point import AddPoint
from app.interaction.point_drag import PointDrag
from app.interaction.point_pick import PointPick
from app.interaction.tool import ADD_POINT, PICK, POINT_DRAG, ToolSpec
from app.scene.ground import Ground

from .measure_actions import Measure, measure_specs
from .placement_actions import PlacementControl, placement_specs


class ViewControl:
    """What the view actions do: the camera of ``ctx.viewport`` over what the scene draws."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.ground = Ground(ctx.plotter)
        self.placement: PlacementControl | None = None
        self.measure: Measure | None = None
        for signal in (ctx.doc.reset, ctx.doc.object_added, ctx.doc.object_removed):
            signal.connect(self.fit_ground)

    def fit_ground(self, *_: object) -> None:
        self.ground.fit(self.ctx.visible_points())
        self.ctx.viewport.request_render()

    def set_ground(self, on: bool) -> None:
        self.ground.set_visible(on)
        self.ctx.viewport.request_render()

    def set_view(self, name: str) -> None:
        self.ctx.scene.hover(None, None)        # the camera moves: nothing is under the cursor any more
        self.ctx.viewport.set_view(name, self.ctx.visible_points())

    def fit_view(self) -> None:
        self.ctx.scene.hover(None, None)
        self.ctx.fit_view()

    def set_two_d(self, on: bool) -> None:
        """2-D mode: the camera looks down on XY, in parallel projection, and a drag on empty
        space pans (the viewport's camera mode, which the view's tools read)."""
        self.ctx.viewport.set_two_d(on, self.ctx.visible_points())


def build(ctx: EditorContext) -> tuple[Feature, ViewControl]:
    view = ViewControl(ctx)
    specs = [ActionSpec(f"view.{name}", "View", text, lambda n=name: view.set_view(n), key,
                        f"{text.replace('&', '')} view: look along the standard direction and fit",
                        section="camera", toolbar=True)
             for text, name, key in (("&Iso", "iso", "Ctrl+1"), ("&Top", "top", "Ctrl+2"),
                                     ("&Front", "front", "Ctrl+3"), ("&Side", "side", "Ctrl+4"))]
    specs += [
        ActionSpec("view.fit", "View", "Fit &All", view.fit_view, "F", "Fit what is drawn into the view",
                   section="camera", toolbar=True),
        ActionSpec("view.two_d", "View", "&2-D Mode", view.set_two_d, "Ctrl+T",
                   "Lock the camera to the XY plane (drag on empty space pans)", checkable=True, section="mode",
                   toolbar=True),
    ]
    # the ground grid replaces the labelled bounding box "Grid" was: on from the start
    ground = QAction("&Grid", ctx.parent)
    ground.setCheckable(True)
    ground.setChecked(True)
    ground.toggled.connect(view.set_ground)
    specs.append(ActionSpec("view.grid", "View", "&Grid", None, "Ctrl+G",
                            "The ground grid on the working plane: minor and major lines, X axis red, Y green, the "
                            "origin (Ctrl while dragging snaps to a grid step)", ALWAYS, section="mode",
                            qaction=ground, toolbar=True))
    placement, control = placement_specs(ctx, view.ground.set_plane)
    view.placement = control
    specs += placement
    picker = PointPick(ctx.tools)
    measures, view.measure = measure_specs(ctx, picker)
    specs += measures
    view.fit_ground()
    tools = [ToolSpec(picker, PICK), ToolSpec(PointDrag(ctx.tools), POINT_DRAG),
             ToolSpec(AddPoint(ctx.tools), ADD_POINT)]
    return Feature(actions=specs, reset=view.measure.reset, tools=tools, snaps=[control.placement]), view
