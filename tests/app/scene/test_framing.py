"""Fitting the camera to what is drawn (app.scene.framing), on a bare vtkCamera: every point in the
view, the limiting screen axis filled to 1 / MARGIN, and even margins on both sides of BOTH screen
axes (the drawing centred on the screen, not only between the frustum planes)."""
from __future__ import annotations

import numpy as np
import pytest
from vtkmodules.vtkRenderingCore import vtkCamera

from app.scene.framing import MARGIN, frame_points


def screen(camera: vtkCamera, points: np.ndarray, aspect: float) -> np.ndarray:
    """Normalised screen coordinates in [-1, 1] of ``points`` (the camera's own projection)."""
    matrix = camera.GetCompositeProjectionTransformMatrix(aspect, -1, 1)
    m = np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])
    h = np.c_[points, np.ones(len(points))] @ m.T
    return h[:, :2] / h[:, 3:4]


def random_view(seed: int, parallel: bool) -> tuple[np.ndarray, vtkCamera, float]:
    """A random cloud of 200 points (axes 0.1 .. 10 apart in scale, off the origin), a camera
    looking at it from a random direction, and a random aspect ratio."""
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(200, 3)) * rng.uniform(0.1, 10, 3) + rng.normal(size=3) * 5
    camera = vtkCamera()
    camera.SetParallelProjection(parallel)
    direction = rng.normal(size=3)
    camera.SetFocalPoint(*points.mean(axis=0))
    camera.SetPosition(*(points.mean(axis=0) - 50 * direction / np.linalg.norm(direction)))
    camera.SetViewUp(0, 0, 1) if abs(direction[2]) < 0.9 * np.linalg.norm(direction) else camera.SetViewUp(0, 1, 0)
    return points, camera, float(rng.uniform(0.5, 2.0))


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("parallel", [False, True])
def test_the_fit_fills_the_limiting_axis_and_centres_both(seed: int, parallel: bool) -> None:
    points, camera, aspect = random_view(seed, parallel)
    assert frame_points(camera, points, aspect)
    xy = screen(camera, points, aspect)
    low, high = xy.min(axis=0), xy.max(axis=0)
    assert (low >= -1).all() and (high <= 1).all(), "every point in the view"
    # the ends of each axis are equally far from the edges: screen coordinates are O(1), and the
    # fit's bisection and VTK's 4x4 matrix round to a few ulps of them
    np.testing.assert_allclose(1 + low, 1 - high, atol=1e-9)
    assert np.isclose(max(high - low), 2 / MARGIN, rtol=1e-9), "the limiting axis fills 1 / MARGIN"
