"""Scene adapter of one point object: a round dot in the object's colour (its one "control
point", picked, dragged and selected as the curves' points are) and, while the object or its
point is selected, a wider dot in the selection colour behind it (a ring around the dot); both
meshes are made once and given the new location in place."""
from __future__ import annotations

from functools import partial
from typing import Any

import numpy as np
import pyvista as pv

from core.design.model import PointObject

from . import style
from .object_view import ObjectView
from .quality import Detail

#: the dot of a point object, larger than a control point's, so the two are told apart
DOT_SIZE = 17.0
HALO_SIZE = 27.0
#: how far the halo is pushed back in depth: VTK offsets a point's depth by 0.000016 units
#: (app.scene.in_front), and a sphere-drawn dot 5 pixels wider reaches that much further forward
HALO_UNITS = 4000.0


class PointView(ObjectView):
    """Draws a :class:`PointObject` and follows its changes."""

    obj: PointObject

    def __init__(self, plotter: Any, obj: PointObject) -> None:
        super().__init__(plotter, obj)
        self.points_mesh = pv.PolyData(obj.points3d())
        self.halo_mesh = pv.PolyData(obj.points3d())
        add = partial(plotter.add_mesh, render=False, reset_camera=False, render_points_as_spheres=True)
        self.actors.update({
            "halo": add(self.halo_mesh, color=style.SELECTED_COLOR, point_size=HALO_SIZE, pickable=False),
            "points": add(self.points_mesh, color=obj.display.color, point_size=DOT_SIZE, pickable=True),
        })
        self.actors["halo"].GetMapper().SetRelativeCoincidentTopologyPointOffsetParameter(HALO_UNITS)
        self.apply_display(obj)

    def update(self, obj: PointObject, moved: list[Any] | None = None) -> None:
        old = self.obj
        self.obj = obj
        xyz = obj.points3d()
        for mesh in (self.points_mesh, self.halo_mesh):
            mesh.points = xyz
        if old.display != obj.display:
            self.apply_display(obj)

    def update_display(self, obj: Any) -> None:
        self.obj = obj
        self.apply_display(obj)

    def apply_display(self, obj: PointObject) -> None:
        d = obj.display
        self.actors["points"].GetProperty().SetColor(pv.Color(d.color).float_rgb)
        self.actors["points"].SetVisibility(d.visible)
        self.set_selected(self.selected)
        self.set_highlighted(self.highlighted)

    def set_selected(self, keys: tuple[Any, ...]) -> None:
        self.selected = tuple(k for k in keys if k == 0)
        self._show_halo()

    def set_highlighted(self, on: bool) -> None:
        self.highlighted = bool(on)
        self._show_halo()

    def _show_halo(self) -> None:
        self.actors["halo"].SetVisibility((self.highlighted or bool(self.selected)) and self.obj.display.visible)

    def set_detail(self, detail: Detail) -> None:
        self._detail = detail                 # one dot: nothing to thin out

    def drawn_points(self) -> list[np.ndarray]:
        return [self.obj.points3d()] if self.obj.display.visible else []

    def bounds_points(self) -> np.ndarray:
        return self.obj.points3d()
