"""The fitted camera stays where the fit put it when anything reads pyvista's ``Plotter.camera``:
pyvista resets a camera it thinks unset to the bounds of every actor, which now include the
ground grid the fit leaves out, so a first read moved the view (a press then landed on a
control point instead of the surface)."""
from __future__ import annotations

import numpy as np
import pytest

from core.design.io import load_design
from tests.app.conftest import EXAMPLES

pytestmark = pytest.mark.gui


@pytest.mark.parametrize("view", ["iso", "top", "front"])
def test_reading_the_camera_does_not_move_it(window, view: str) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    window.set_view(view)
    window.plotter.render()
    camera = window.plotter.renderer.GetActiveCamera()
    before = (camera.GetPosition(), camera.GetFocalPoint(), camera.GetParallelScale())
    _ = window.plotter.camera.position
    after = (camera.GetPosition(), camera.GetFocalPoint(), camera.GetParallelScale())
    np.testing.assert_array_equal(np.array(after[:2]), np.array(before[:2]))
    assert after[2] == before[2]
