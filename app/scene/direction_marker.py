"""The direction marker of a curve: a small cone at the curve's start pointing the way the curve
runs, so that Reverse shows (Rhino's Dir and Blender's curve arrows do the same).

The cone is a VTK glyph (``vtkGlyph3D`` of a ``vtkConeSource``) of a one-point mesh carrying the
direction as a vector: an edit moves that point and sets the vector, and VTK re-places the cone
when it renders, so a drag adds no work beyond that. The direction is the chord from the first
to the second drawn sample, the direction of C'(t0) to the sampling's resolution (and defined
where C'(t0) = 0 at repeated end points). Its length is set from the curve's size when the
curve changes outside a drag.
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv
from vtkmodules.vtkFiltersCore import vtkGlyph3D
from vtkmodules.vtkFiltersSources import vtkConeSource
from vtkmodules.vtkRenderingCore import vtkPolyDataMapper

RELATIVE_LENGTH = 0.07          # of the curve's diagonal
DIRECTION = "direction"


class DirectionMarker:
    """A cone along ``ahead - start``, ``length`` long, its base 0.3 lengths past ``start``;
    ``actor`` is its VTK actor."""

    def __init__(self, color: str) -> None:
        self.mesh = pv.PolyData(np.zeros((1, 3)))
        self.mesh.point_data[DIRECTION] = np.array([[1.0, 0.0, 0.0]])
        cone = vtkConeSource()
        cone.SetResolution(20)
        cone.SetHeight(1.0)
        cone.SetRadius(0.32)
        cone.SetCenter(0.8, 0.0, 0.0)           # just ahead of the start point's sphere, tip forward
        cone.SetDirection(1.0, 0.0, 0.0)
        self.glyph = vtkGlyph3D()
        self.glyph.SetInputData(self.mesh)
        self.glyph.SetSourceConnection(cone.GetOutputPort())
        self.glyph.SetInputArrayToProcess(1, 0, 0, 0, DIRECTION)     # array 1: the orienting vectors
        self.glyph.SetVectorModeToUseVector()
        self.glyph.SetScaleModeToDataScalingOff()
        self.glyph.OrientOn()
        mapper = vtkPolyDataMapper()
        mapper.SetInputConnection(self.glyph.GetOutputPort())
        mapper.ScalarVisibilityOff()                                  # the curve's colour, not the vectors'
        self.actor = pv.Actor(mapper=mapper)
        self.actor.GetProperty().SetColor(pv.Color(color).float_rgb)
        self.actor.SetPickable(False)

    def place(self, start: np.ndarray, ahead: np.ndarray, length: float | None = None) -> None:
        """Move the cone to ``start`` pointing at ``ahead``; a new ``length`` if given."""
        self.mesh.points[0] = start
        direction = np.asarray(ahead, float) - np.asarray(start, float)
        norm = float(np.linalg.norm(direction))
        self.mesh.point_data[DIRECTION][0] = direction / norm if norm > 0 else (1.0, 0.0, 0.0)
        self.mesh.Modified()
        if length is not None:
            self.glyph.SetScaleFactor(length if length > 0 else 1.0)

    @staticmethod
    def length_for(points: np.ndarray) -> float:
        """The cone's length for a curve sampled at ``points``."""
        return RELATIVE_LENGTH * float(np.linalg.norm(np.ptp(points, axis=0)))

    def set_color(self, color: str) -> None:
        self.actor.GetProperty().SetColor(pv.Color(color).float_rgb)

    def add_to(self, plotter: Any) -> Any:
        plotter.add_actor(self.actor, reset_camera=False, pickable=False, render=False)
        return self.actor
