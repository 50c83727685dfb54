"""A bare off-screen plotter for the trimmed views' tests, and one object shown on it from above."""
from __future__ import annotations

from typing import Any

import pytest


@pytest.fixture
def plotter():  # type: ignore[no-untyped-def]
    import pyvista as pv

    p = pv.Plotter(off_screen=True, window_size=(400, 400))
    yield p
    p.close()


def shown_from_above(plotter: Any, obj: Any) -> tuple[Any, Any]:
    """A scene on ``plotter`` holding ``obj`` (id 0) seen from above and rendered: (scene, view)."""
    from app.scene.scene import Scene

    scene = Scene(plotter)
    view = scene.add(0, obj)
    plotter.view_xy()
    plotter.reset_camera()
    plotter.render()
    return scene, view
