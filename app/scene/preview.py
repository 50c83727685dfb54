"""The proposed value of an object (the document's ``preview``: e.g. the curve after removing
a knot that is not removable, while the user is asked) drawn over the object in a warning
colour, so the deviation the question names can be seen. One mesh, rebuilt per preview."""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from core.design.model import CurveObject, DesignObject
from core.geometry.points import pad3
from core.geometry.sampling import span_samples

PREVIEW_COLOR = "#e8590c"
SAMPLES_PER_SPAN = 24


def preview_mesh(obj: DesignObject) -> pv.PolyData:
    """Polylines of the object: the curve, or a surface's isoparametric lines (wireframe)."""
    if isinstance(obj, CurveObject):
        c = obj.curve
        points = pad3(c.evaluate(span_samples(c.direction, SAMPLES_PER_SPAN)))
        return pv.lines_from_points(points)
    s = obj.surface
    du, dv = s.directions
    grid = s.evaluate(span_samples(du, 6), span_samples(dv, 6))            # (nu, nv, 3)
    lines = [grid[i] for i in range(grid.shape[0])] + [grid[:, j] for j in range(grid.shape[1])]
    cells, start = [], 0
    for line in lines:
        cells.append(np.concatenate([[len(line)], start + np.arange(len(line))]))
        start += len(line)
    return pv.PolyData(np.vstack(lines), lines=np.concatenate(cells))


class PreviewView:
    def __init__(self, plotter: Any) -> None:
        self.plotter = plotter
        self.actor: Any = None

    def show(self, obj: DesignObject | None) -> None:
        self.hide()
        if obj is not None:
            self.actor = self.plotter.add_mesh(preview_mesh(obj), color=PREVIEW_COLOR, line_width=4, opacity=0.85,
                                               pickable=False, reset_camera=False, render=False)

    def hide(self) -> None:
        if self.actor is not None:
            self.plotter.remove_actor(self.actor, render=False)
            self.actor = None
