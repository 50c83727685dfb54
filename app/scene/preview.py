"""The proposed value of an object (the document's ``preview``: e.g. the curve after removing
a knot that is not removable, while the user is asked) drawn over the object in a warning
colour, so the deviation the question names can be seen. One mesh, rebuilt per preview: a
modelling dialog proposes a new surface each time an option changes, so a surface is drawn by
isoparametric lines at its knots (between ``MIN_ISOLINES`` and ``MAX_ISOLINES`` each way), not a
dense grid."""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from core.design.model import CurveObject, DesignObject, PointObject
from core.geometry.points import pad3
from core.geometry.sampling import breakpoint_parameters, span_samples

PREVIEW_COLOR = "#e8590c"
SAMPLES_PER_SPAN = 24
#: isoparametric lines drawn each way on a previewed surface: its breakpoints, thinned evenly to
#: at most MAX_ISOLINES, or each span divided evenly where there are fewer than MIN_ISOLINES
MAX_ISOLINES, MIN_ISOLINES = 24, 9


def isoline_parameters(direction: object) -> np.ndarray:
    """Where a previewed surface's isolines run along one direction (both ends kept)."""
    breaks = breakpoint_parameters(direction)  # type: ignore[arg-type]
    if len(breaks) < MIN_ISOLINES:
        return span_samples(direction, -(-(MIN_ISOLINES - 1) // (len(breaks) - 1)))  # type: ignore[arg-type]
    if len(breaks) <= MAX_ISOLINES:
        return breaks
    return breaks[np.unique(np.round(np.linspace(0, len(breaks) - 1, MAX_ISOLINES)).astype(int))]


def preview_mesh(obj: DesignObject) -> pv.PolyData:
    """Polylines of the object: the curve, or a surface's isoparametric lines (wireframe); a point
    object's location."""
    if isinstance(obj, PointObject):
        return pv.PolyData(obj.points3d())
    if isinstance(obj, CurveObject):
        c = obj.curve
        points = pad3(c.evaluate(span_samples(c.direction, SAMPLES_PER_SPAN)))
        return pv.lines_from_points(points)
    s = obj.surface
    du, dv = s.directions
    along_u, along_v = span_samples(du, 6), span_samples(dv, 6)
    at_u = s.evaluate(isoline_parameters(du), along_v)                     # lines of constant u
    at_v = s.evaluate(along_u, isoline_parameters(dv))                     # lines of constant v
    lines = [at_u[i] for i in range(at_u.shape[0])] + [at_v[:, j] for j in range(at_v.shape[1])]
    cells, start = [], 0
    for line in lines:
        cells.append(np.concatenate([[len(line)], start + np.arange(len(line))]))
        start += len(line)
    return pv.PolyData(np.vstack(lines), lines=np.concatenate(cells))


class PreviewView:
    """One actor while a preview is shown, given each new proposal's mesh in place (a live
    preview changes many times a second; a new actor each time costs the renderer its setup);
    removed when the preview ends."""

    def __init__(self, plotter: Any) -> None:
        self.plotter = plotter
        self.actor: Any = None

    def show(self, obj: DesignObject | None) -> None:
        if obj is None:
            self.hide()
            return
        mesh = preview_mesh(obj)
        if self.actor is None:
            self.actor = self.plotter.add_mesh(mesh, color=PREVIEW_COLOR, line_width=4, opacity=0.85,
                                               pickable=False, reset_camera=False, render=False)
            return
        self.actor.GetMapper().SetInputData(mesh)

    def hide(self) -> None:
        if self.actor is not None:
            self.plotter.remove_actor(self.actor, render=False)
            self.actor = None
