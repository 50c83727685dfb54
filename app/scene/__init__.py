"""The 3-D scene: one view per design object, mapping it to pyvista meshes updated in place.

The same code draws the editor's view and the headless ``knotwork render`` images.
"""
from .scene import Scene
from .views import VIEWS, apply_view

__all__ = ["Scene", "VIEWS", "apply_view"]
