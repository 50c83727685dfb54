"""The 3-D scene: one view per design object, mapping it to pyvista meshes updated in place.

The same code draws the editor's view and the headless ``knotwork render`` images.
"""
from .deferred_imports import defer_imports

defer_imports()                    # before pyvista is imported (start-up)

from .scene import Scene  # noqa: E402
from .views import VIEWS, apply_view  # noqa: E402

__all__ = ["Scene", "VIEWS", "apply_view"]
