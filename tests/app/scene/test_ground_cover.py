"""The ground grid covers what the camera sees of its plane, to every edge of the view, in every
view a person reaches: the standard views, 2-D mode, after zooming out with the wheel, in a wide
window, after File › New and opening examples (the grid once stopped inside the view, its right
part blank, where the view was wider than the drawing)."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, QPointF, Qt
from PyQt6.QtGui import QWheelEvent
from PyQt6.QtWidgets import QApplication
from vtkmodules.vtkRenderingCore import vtkCamera

from app.scene.ground_cover import seen_polygon, seen_region
from core.design.io import load_design
from core.geometry.planes import Plane
from tests.app.conftest import EXAMPLES, save_grab
from tests.pixels import rendered, rendered_without


def _clip_matrix(camera: vtkCamera, aspect: float) -> np.ndarray:
    matrix = camera.GetCompositeProjectionTransformMatrix(aspect, -1, 1)
    return np.array([[matrix.GetElement(i, j) for j in range(4)] for i in range(4)])


@pytest.mark.parametrize("seed", range(10))
@pytest.mark.parametrize("parallel", [False, True])
def test_the_seen_box_holds_every_plane_point_the_camera_projects_into_the_view(seed: int, parallel: bool) -> None:
    """The oracle runs the other way: plane points on a fine lattice over the cut's square,
    projected FORWARD by the camera's matrix; those in front of the eye and inside the view must
    lie in the box, and the box holds little more than them."""
    rng = np.random.default_rng(seed)
    camera = vtkCamera()
    camera.SetParallelProjection(parallel)
    camera.SetParallelScale(float(rng.uniform(1, 5)))
    focal = rng.normal(size=3) * 3
    direction = rng.normal(size=3)
    direction /= np.linalg.norm(direction)
    camera.SetFocalPoint(*focal)
    camera.SetPosition(*(focal - rng.uniform(5, 30) * direction))
    camera.SetViewUp(*np.cross(direction, rng.normal(size=3)))
    camera.SetClippingRange(0.1, 500.0)
    aspect = float(rng.uniform(0.5, 2.5))
    plane = Plane.through(rng.normal(size=3), rng.normal(size=3))
    centre = plane.project(focal)
    reach = 60.0
    matrix = _clip_matrix(camera, aspect)
    box = seen_region(matrix, plane, centre, reach)
    c = plane.to_local(centre)
    s = np.linspace(-reach, reach, 601)
    uv = np.stack(np.meshgrid(s + c[0], s + c[1]), axis=-1).reshape(-1, 2)
    world = plane.to_world(uv)
    h = np.column_stack([world, np.ones(len(world))]) @ matrix.T
    eye = np.array(camera.GetPosition())
    near = camera.GetClippingRange()[0]
    ahead = (world - eye) @ direction >= near                # beyond the near plane
    with np.errstate(divide="ignore", invalid="ignore"):
        ndc = h[:, :2] / h[:, 3:4]
    inside = ahead & (h[:, 3] > 0) & (np.abs(ndc) <= 1).all(axis=1)     # the lattice is the cut's square
    shown = uv[inside]
    if box is None:
        assert len(shown) == 0
        return
    u0, u1, v0, v1 = box
    assert len(shown) > 0
    # the lattice's points are exact to a few ulps of their size (reach)
    slack = 1e-9 * reach
    assert shown[:, 0].min() >= u0 - slack and shown[:, 0].max() <= u1 + slack
    assert shown[:, 1].min() >= v0 - slack and shown[:, 1].max() <= v1 + slack
    # and the box holds nothing unseen: it is the box of the polygon, whose corners, projected
    # forward, are in the view (to rounding: clip coordinates of size |w|, a few ulps of the
    # matrix's entries times the points' size)
    polygon = seen_polygon(matrix, plane, centre, reach)
    assert (u0, u1, v0, v1) == (polygon[:, 0].min(), polygon[:, 0].max(), polygon[:, 1].min(), polygon[:, 1].max())
    corners = plane.to_world(polygon)
    hc = np.column_stack([corners, np.ones(len(corners))]) @ matrix.T
    eps = 1e-9 * (np.abs(matrix).max() * (reach + np.abs(corners).max()))
    assert (hc[:, 3] >= -eps).all()
    assert (np.abs(hc[:, :2]) <= hc[:, 3:4] + eps).all() and (hc[:, 2] >= -hc[:, 3] - eps).all()
    assert (np.abs(polygon - c).max(axis=1) <= reach * (1 + 1e-12)).all()


def grid_box(window) -> tuple[float, float, float, float]:  # type: ignore[no-untyped-def]
    """Where the grid's lines are, in the plane's u, v: the bounds of the minor lines' mesh."""
    ground = window.view_control.ground
    points = np.asarray(ground.actors["minor"].GetMapper().GetInput().GetPoints().GetData(), float)
    uv = ground.plane.to_local(points)
    return float(uv[:, 0].min()), float(uv[:, 0].max()), float(uv[:, 1].min()), float(uv[:, 1].max())


def seen_hits(window, reach_cut: float | None) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The plane points under display pixels every 16 px (and on the view's edges), through
    VTK's own DisplayToWorld: the frustum's intersection with the ground plane, in u, v; those
    outside the square of half side ``reach_cut`` about the view's centre on the plane left out."""
    from app.scene.projection import display_ray

    renderer = window.plotter.renderer
    width, height = renderer.GetSize()
    plane = window.view_control.ground.plane
    camera = renderer.GetActiveCamera()
    centre = plane.project(np.array(camera.GetFocalPoint()))
    hits = []
    for x in np.unique(np.r_[np.arange(0, width, 16), width - 1]):
        for y in np.unique(np.r_[np.arange(0, height, 16), height - 1]):
            origin, direction = display_ray(renderer, float(x), float(y))
            hit = plane.intersect_ray(origin, direction, both_ways=False)
            if hit is None:
                continue
            if reach_cut is not None and np.abs(plane.to_local(hit) - plane.to_local(centre)).max() > reach_cut:
                continue
            hits.append(plane.to_local(hit))
    return np.array(hits)


def grid_pixels(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    ground = window.view_control.ground
    shot = rendered(window)
    return np.abs(shot - rendered_without(window, list(ground.actors.values()))).max(axis=-1) > 3


def wheel_out(window, notches: int) -> None:  # type: ignore[no-untyped-def]
    centre = QPoint(window.plotter.width() // 2, window.plotter.height() // 2)
    for _ in range(notches):
        event = QWheelEvent(QPointF(centre), QPointF(window.plotter.mapToGlobal(centre)), QPoint(0, 0),
                            QPoint(0, -120), Qt.MouseButton.NoButton, Qt.KeyboardModifier.NoModifier,
                            Qt.ScrollPhase.NoScrollPhase, False)
        QApplication.sendEvent(window.plotter, event)
    QApplication.processEvents()


def check_cover(window, name: str, edges: str = "lrtb") -> None:  # type: ignore[no-untyped-def]
    """The grid's lines cover the seen part of the plane (within the cut the grid itself uses, a
    square REACH camera distances about the view's centre, which matters only where the view
    reaches the horizon) and its pixels reach the edges named (l, r, t, b)."""
    from app.scene.ground_cover import REACH

    rendered(window)
    ground = window.view_control.ground
    camera = window.plotter.renderer.GetActiveCamera()
    distance = float(np.linalg.norm(np.subtract(camera.GetFocalPoint(), camera.GetPosition())))
    hits = seen_hits(window, 0.999 * REACH * max(distance, ground.extent))
    u0, u1, v0, v1 = grid_box(window)
    assert len(hits) > 10
    lo, hi = hits.min(axis=0), hits.max(axis=0)
    slack = 1e-9 * float(np.abs(hits).max())
    ok = lo[0] >= u0 - slack and hi[0] <= u1 + slack and lo[1] >= v0 - slack and hi[1] <= v1 + slack
    pixels = grid_pixels(window)
    rows, cols = np.nonzero(pixels)
    height, width = pixels.shape
    reached = {"l": cols.min() <= 2, "r": cols.max() >= width - 3, "t": rows.min() <= 2, "b": rows.max() >= height - 3}
    if not ok or not all(reached[e] for e in edges):
        save_grab(window, f"ground-cover-{name}")
    assert ok, (f"{name}: seen u {lo[0]:.3g}..{hi[0]:.3g}, v {lo[1]:.3g}..{hi[1]:.3g}; "
                f"grid {u0:.3g}..{u1:.3g}, {v0:.3g}..{v1:.3g}")
    assert all(reached[e] for e in edges), f"{name}: the grid's pixels reach {reached} in a {width} x {height} view"


@pytest.mark.gui
def test_the_grid_reaches_every_edge_of_the_view_wherever_the_camera_looks(window) -> None:  # type: ignore[no-untyped-def]
    table = window.table
    window.resize(1400, 700)
    QApplication.processEvents()
    window.load_design(load_design(EXAMPLES / "tubes.json"))       # a drawing narrower than the view
    QApplication.processEvents()
    table.action("view.top").trigger()
    check_cover(window, "tubes-top")
    save_grab(window, "ground-cover-tubes-top")
    table.action("view.iso").trigger()
    check_cover(window, "tubes-iso", "lrb")                         # the horizon: sky above
    save_grab(window, "ground-cover-tubes-iso")
    table.action("view.front").trigger()
    check_cover(window, "tubes-front", "lrb")
    table.action("view.top").trigger()
    wheel_out(window, 12)                                          # zoom out with the wheel
    check_cover(window, "tubes-zoomed-out")
    save_grab(window, "ground-cover-tubes-zoomed-out")
    window.resize(900, 900)                                        # the window resized
    QApplication.processEvents()
    check_cover(window, "tubes-resized")
    table.action("view.two_d").trigger()                           # 2-D mode
    check_cover(window, "tubes-2d")
    table.action("view.two_d").trigger()
    window.load_design(load_design(EXAMPLES / "helix.json"))       # tall, small on the ground
    QApplication.processEvents()
    table.action("view.top").trigger()
    check_cover(window, "helix-top")
    window.table.action("file.new").trigger()                      # File › New
    QApplication.processEvents()
    window.resize(1400, 700)
    QApplication.processEvents()
    table.action("view.top").trigger()
    check_cover(window, "new-top")
    save_grab(window, "ground-cover-new-top")


@pytest.mark.gui
def test_the_fit_frames_the_drawing_not_the_grid(window) -> None:  # type: ignore[no-untyped-def]
    """The grid follows the view; Fit All still frames the drawing however often it is pressed."""
    window.resize(1400, 700)
    QApplication.processEvents()
    table = window.table
    table.action("view.iso").trigger()
    rendered(window)
    def camera() -> np.ndarray:
        return np.array([list(v) for v in window.plotter.camera_position], float)

    first = camera()
    for _ in range(3):
        table.action("view.fit").trigger()
        rendered(window)
    np.testing.assert_allclose(camera(), first, rtol=1e-9, atol=1e-9)
