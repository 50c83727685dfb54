"""A bare bench for the view's tools: a pyvista plotter (off screen, no window, no dispatcher), a
document, an undo stack and a :class:`ToolContext` on them; events are made by hand."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pyvista as pv
from PyQt6.QtGui import QUndoStack

from app.interaction.picking import PointPicker
from app.interaction.tool import ToolContext, ViewEvent
from app.model.document import Document
from app.scene.projection import world_to_display
from core.design.model import Design
from core.geometry.points import pad3

SIZE = (400, 300)


@dataclass
class Quality:
    """What a tool asks of the render quality, counted."""

    begun: int = 0
    ended: int = 0

    def begin_interaction(self) -> None:
        self.begun += 1

    def end_interaction(self, at_once: bool = False) -> None:
        self.ended += 1


@dataclass
class Bench:
    plotter: Any
    doc: Document
    undo: QUndoStack
    ctx: ToolContext
    quality: Quality
    notices: list[str] = field(default_factory=list)

    def pixel(self, world: np.ndarray) -> tuple[float, float]:
        x, y = world_to_display(self.plotter.renderer, pad3(np.atleast_2d(world)))[0]
        return float(x), float(y)

    def event(self, xy: tuple[float, float], **modifiers: Any) -> ViewEvent:
        return ViewEvent(xy[0], xy[1], picker=self.ctx.pick, **modifiers)

    def world_per_pixel(self) -> float:
        """The top view's scale (parallel projection): world units per display pixel."""
        camera = self.plotter.renderer.GetActiveCamera()
        return 2.0 * camera.GetParallelScale() / self.plotter.renderer.GetSize()[1]

    def close(self) -> None:
        self.plotter.close()


def bench(design: Design) -> Bench:
    """The design in a top view (parallel projection), its control points pickable."""
    plotter = pv.Plotter(off_screen=True, window_size=SIZE)
    doc, undo = Document(), QUndoStack()
    doc.load(design)
    actors: dict[Any, int] = {}
    for object_id in doc.ids():
        obj = doc.object(object_id)
        actors[plotter.add_mesh(pv.PolyData(obj.points3d()), pickable=True, point_size=10)] = object_id
    plotter.view_xy()
    plotter.enable_parallel_projection()
    plotter.reset_camera()
    plotter.render()
    notices: list[str] = []
    quality = Quality()
    picker = PointPicker(plotter, doc, lambda: actors)
    ctx = ToolContext(doc, undo, plotter, picker.pick, quality, notices.append)   # type: ignore[arg-type]
    return Bench(plotter, doc, undo, ctx, quality, notices)
