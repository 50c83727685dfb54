"""Transient drawings of a tool in the 3-D view (the fit tool's data points and trial curve, a
snap marker, a measurement): named meshes made on first use, then given new data in place, and
hidden or removed by name. Tools outside the scene draw through this and import no pyvista."""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv


class Sketch:
    """Named point sets and polylines on one plotter; the caller renders."""

    def __init__(self, plotter: Any) -> None:
        self.plotter = plotter
        self.actors: dict[str, Any] = {}

    def points(self, name: str, xyz: np.ndarray | None, **style: Any) -> None:
        """Show ``xyz`` (n × 3) as points under ``name``; None or no rows hides them."""
        self._show(name, pv.PolyData(np.asarray(xyz, float)) if xyz is not None and len(xyz) else None, style)

    def line(self, name: str, xyz: np.ndarray | None, **style: Any) -> None:
        """Show ``xyz`` (n × 3) as one polyline under ``name``; None hides it. A polyline of the
        same length as the one shown gets its new points in place (a handle following a drag)."""
        actor = self.actors.get(name)
        if xyz is not None and len(xyz) > 1 and actor is not None:
            mesh = actor.GetMapper().GetInput()
            if mesh is not None and mesh.GetNumberOfPoints() == len(xyz) and mesh.GetNumberOfCells() == len(xyz) - 1:
                pv.wrap(mesh).points = np.asarray(xyz, float)
                actor.SetVisibility(True)
                return
        self._show(name, pv.lines_from_points(np.asarray(xyz, float)) if xyz is not None and len(xyz) > 1 else None,
                   style)

    def labels(self, name: str, xyz: np.ndarray | None, texts: list[str] | None = None, **style: Any) -> None:
        """Show ``texts`` at the points ``xyz`` (n × 3), always on top, under ``name``; None hides
        them. Made anew each time (VTK's label actor keeps its strings)."""
        old = self.actors.pop(name, None)
        if old is not None:
            self.plotter.remove_actor(old, render=False)
        if xyz is None or not len(xyz) or not texts:
            return
        self.actors[name] = self.plotter.add_point_labels(
            np.asarray(xyz, float), list(texts), show_points=False, always_visible=True, shape_opacity=0.75,
            reset_camera=False, render=False, name=f"sketch-{name}", **style)

    def _show(self, name: str, mesh: pv.PolyData | None, style: dict[str, Any]) -> None:
        actor = self.actors.get(name)
        if mesh is None:
            if actor is not None:
                actor.SetVisibility(False)
            return
        if actor is None:
            self.actors[name] = self.plotter.add_mesh(mesh, pickable=False, reset_camera=False, render=False, **style)
            return
        actor.GetMapper().SetInputData(mesh)
        actor.SetVisibility(True)

    def clear(self) -> None:
        for actor in self.actors.values():
            self.plotter.remove_actor(actor, render=False)
        self.actors.clear()
