"""Level of detail by screen size: a large mesh draws what the screen can show.

What is checked is what a person would see: on the screen of the view, every sample a curve
leaves out lies within half a pixel of the line drawn (still frames), every control point left
out is within a cell of one drawn, and a surface's shown neighbours are the stated number of
pixels apart. The projection itself is checked against VTK's own (vtkCoordinate). Nothing is
timed."""
from __future__ import annotations

import numpy as np
import pyvista as pv
from vtkmodules.vtkRenderingCore import vtkCoordinate

from app.scene.quality import coarse_indices
from app.scene.screen_detail import MOVING, STILL, Screen, grid_steps, point_subset, polyline_subset, screen_of
from core import BSplineCurve
from core.design.model import CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject
from core.geometry.points import pad3


# ---------------------------------------------------------------------------------- pure functions
def _flat_screen(width: int = 200, height: int = 100) -> Screen:
    """World x, y in [-1, 1] fill the view; z is the depth (an orthographic camera)."""
    return Screen(np.eye(4), width, height)


def test_projection_agrees_with_vtk(window) -> None:  # type: ignore[no-untyped-def]
    renderer = window.plotter.renderer
    window.plotter.camera.Azimuth(30)
    window.plotter.camera.Elevation(20)
    window.plotter.render()
    points = np.random.default_rng(3).uniform(-1, 6, size=(40, 3))
    pixels, _, front = screen_of(renderer).project(points)
    coordinate = vtkCoordinate()
    coordinate.SetCoordinateSystemToWorld()
    expected = []
    for p in points:
        coordinate.SetValue(*p)
        expected.append(coordinate.GetComputedDoubleDisplayValue(renderer))
    assert front.all()
    np.testing.assert_allclose(pixels, np.array(expected), atol=1e-6)


def test_polyline_subset_keeps_both_ends_and_a_sample_per_spacing() -> None:
    pixels = np.column_stack([np.arange(101) * 0.25, np.zeros(101)])      # 25 px in steps of 1/4 px
    front = np.ones(101, bool)
    kept = polyline_subset(pixels, front, spacing=1.0)
    assert kept[0] == 0 and kept[-1] == 100
    assert np.all(np.diff(pixels[kept, 0]) <= 1.0 + 1e-12)
    assert kept.size == 26                                                # one per pixel of length
    front[50] = False                                                     # behind the eye: kept, with its neighbours
    assert {49, 50, 51} <= set(polyline_subset(pixels, front, spacing=1.0))


def test_point_subset_keeps_the_nearest_point_of_each_cell_and_those_behind() -> None:
    pixels = np.array([[0.2, 0.2], [0.7, 0.4], [3.5, 3.5], [9.0, 9.0]])
    depth = np.array([0.5, 0.1, 0.3, 0.0])
    front = np.array([True, True, True, False])
    np.testing.assert_array_equal(point_subset(pixels, depth, front, cell=1.0), [1, 2, 3])


def test_grid_steps_follow_the_spacing_on_the_screen() -> None:
    screen = _flat_screen(200, 200)                      # 2 world units = 200 px
    u, v = np.linspace(-1, 1, 401), np.linspace(-0.5, 0.5, 101)   # 0.5 px and 1 px apart
    grid = np.stack([*np.meshgrid(u, v, indexing="ij"), np.zeros((401, 101))], axis=-1)
    assert grid_steps(screen, grid, 2.0, (8, 8)) == (4, 2)
    assert grid_steps(screen, grid, 2.0, (3, 8)) == (3, 2)         # never more than at_most
    assert grid_steps(screen, grid, 0.4, (8, 8)) == (1, 1)


# ---------------------------------------------------------------------------------- a large curve
def _big_curve(window, n: int = 10_000) -> int:  # type: ignore[no-untyped-def]
    t = np.linspace(0, 20 * np.pi, n)
    points = np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)])
    window.load_design(Design((CurveObject("big", BSplineCurve(points, 3), CurveDisplay(samples_per_span=10)),)))
    window.plotter.render()
    return window.doc.ids()[0]


def _left_out_distance(screen: Screen, every: np.ndarray, shown: np.ndarray) -> float:
    """Largest distance on the screen (px) of a sample left out from the line between the shown
    samples on either side of it."""
    pixels = screen.project(every)[0]
    right = np.searchsorted(shown, np.arange(len(every)))
    inside = (right > 0) & (right < len(shown))
    i = np.flatnonzero(inside)
    a, b, p = pixels[shown[right[i] - 1]], pixels[shown[right[i]]], pixels[i]
    ab = b - a
    t = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
    return float(np.max(np.linalg.norm(a + t[:, None] * ab - p, axis=1)))


def _shown_indices(view) -> np.ndarray:  # type: ignore[no-untyped-def]
    return np.searchsorted(view._sampler.params, view.sample_params)


def test_a_large_curve_draws_what_the_screen_can_show(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = _big_curve(window)
    view, renderer = window.scene.views[object_id], window.plotter.renderer
    curve = window.doc.object(object_id).curve
    every = pad3(curve.evaluate(view._sampler.params))                   # 99,971 samples
    assert every.shape[0] == 9997 * 10 + 1
    shown = view.sample_params
    assert 1000 < shown.size < every.shape[0] / 4
    np.testing.assert_allclose(np.array(view.curve_mesh.points), pad3(curve.evaluate(shown)), atol=1e-9)
    np.testing.assert_allclose(np.array(view.curve_mesh.points)[[0, -1]], every[[0, -1]], atol=1e-9)
    assert _left_out_distance(screen_of(renderer), every, _shown_indices(view)) <= 0.5
    # zoomed in 32x, the same samples would be visibly off the line: the view chooses again
    before = _shown_indices(view)
    window.plotter.camera.Zoom(32.0)
    window.plotter.render()
    zoomed = screen_of(renderer)
    assert _left_out_distance(zoomed, every, before) > 0.5
    assert _left_out_distance(zoomed, every, _shown_indices(view)) <= 0.5


def test_a_drag_shows_fewer_samples_and_every_sample_it_changes(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = _big_curve(window)
    view, quality, renderer = window.scene.views[object_id], window.dragger.quality, window.plotter.renderer
    still = view.sample_params.size
    quality.begin_interaction()
    assert view.sample_params.size < still / 2
    obj = window.doc.object(object_id)
    moved = obj.curve.control_points.copy()
    moved[5000, 1] += 2.0
    window.doc.set_object(object_id, obj.with_points([5000], moved[5000:5001]))   # a drag's step
    curve = window.doc.object(object_id).curve
    np.testing.assert_allclose(np.array(view.curve_mesh.points), pad3(curve.evaluate(view.sample_params)), atol=1e-9)
    knots, params = curve.knots, view._sampler.params
    support = params[(params > knots[5000]) & (params < knots[5000 + curve.degree + 1])]
    assert support.size > 30 and np.isin(support, view.sample_params).all()
    every = pad3(curve.evaluate(params))
    assert _left_out_distance(screen_of(renderer), every, _shown_indices(view)) <= MOVING.line / 2
    quality.end_interaction()
    qtbot.waitUntil(lambda: quality.full, timeout=5000)
    assert _left_out_distance(screen_of(renderer), every, _shown_indices(view)) <= STILL.line / 2
    np.testing.assert_allclose(np.array(view.curve_mesh.points), pad3(curve.evaluate(view.sample_params)), atol=1e-9)


def test_a_large_curve_draws_the_points_the_screen_can_tell_apart(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    from core.geometry.sampling import breakpoints

    object_id = _big_curve(window)
    view = window.scene.views[object_id]
    curve = window.doc.object(object_id).curve
    screen = screen_of(window.plotter.renderer)
    meshes = ((view.points_mesh, pad3(curve.control_points)), (view.knots_mesh, pad3(breakpoints(curve)[1])))
    for mesh, points in meshes:
        np.testing.assert_allclose(np.array(mesh.points), points, atol=1e-9)     # every point stays (picking)
        drawn = mesh.verts.reshape(-1, 2)[:, 1]
        assert 100 < drawn.size < len(points) / 2
        pixels = screen.project(points)[0]
        hidden = np.setdiff1d(np.arange(len(points)), drawn)
        cell = np.floor(pixels / STILL.points)
        # every point not drawn shares its one-pixel cell with a drawn one
        drawn_cells = {tuple(c) for c in cell[drawn]}
        assert all(tuple(c) in drawn_cells for c in cell[hidden])


def test_small_designs_draw_every_sample_and_point(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    view, quality = window.scene.views[window.doc.ids()[0]], window.dragger.quality
    window.plotter.render()
    count = view._sampler.params.size
    assert view.curve_mesh.n_points == count and view.points_mesh.n_verts == view.points_mesh.n_points
    quality.begin_interaction()                                     # the seven-point example
    assert view.curve_mesh.n_points == count and view.points_mesh.n_verts == view.points_mesh.n_points
    quality.end_interaction()
    qtbot.waitUntil(lambda: quality.full, timeout=5000)


# ---------------------------------------------------------------------------------- a large surface
def _gaps(screen: Screen, grid: np.ndarray) -> tuple[float, float]:
    pixels = screen.project(grid.reshape(-1, 3))[0].reshape(*grid.shape[:2], 2)
    return tuple(float(np.percentile(np.linalg.norm(np.diff(pixels, axis=a), axis=-1), 90)) for a in (0, 1))


def test_a_large_surface_steps_its_rows_and_columns_for_the_screen(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    import dataclasses

    from core.construct.conics import flat_grid

    display = SurfaceDisplay(samples_per_span=6, color_mode="gaussian")
    window.load_design(Design((SurfaceObject("net", flat_grid(40, 40, (3, 3)), display),)))
    window.plotter.render()
    object_id = window.doc.ids()[0]
    view, quality, renderer = window.scene.views[object_id], window.dragger.quality, window.plotter.renderer
    side = 37 * 6 + 1
    screen = screen_of(renderer)
    full_gaps = _gaps(screen, view._sampler.values)

    def check(spacing: float) -> None:
        steps, (u, v) = view._steps, view.params
        assert (len(u), len(v)) == (len(coarse_indices(side, steps[0])), len(coarse_indices(side, steps[1])))
        assert view.surface_mesh.n_points == len(u) * len(v)
        shown = window.doc.object(object_id).surface.evaluate(u, v)
        np.testing.assert_allclose(np.array(view.surface_mesh.points), shown.reshape(-1, 3), atol=1e-9)
        gaps = _gaps(screen, shown)
        for k in (0, 1):
            # neighbours about ``spacing`` apart (the gaps are measured on 64 probe lines: 10 %)...
            assert gaps[k] <= spacing * 1.1 or steps[k] == 1
            # ...and no finer than that, unless one sample per span is all that is left
            assert steps[k] == 6 or (steps[k] + 1) * full_gaps[k] > spacing * 0.9

    check(STILL.surface)
    quality.begin_interaction()
    check(MOVING.surface)
    assert view._steps[0] > 1                                      # interacting: coarser
    obj = window.doc.object(object_id)
    point = obj.surface.control_net[20, 20] + [0.0, 0.0, 1.5]
    window.doc.set_object(object_id, obj.with_points([(20, 20)], point[None]))
    surface, mesh = window.doc.object(object_id).surface, view.surface_mesh
    np.testing.assert_allclose(np.array(mesh.points), surface.evaluate(*view.params).reshape(-1, 3), atol=1e-9)
    assert len(mesh.point_data["Normals"]) == len(mesh.point_data["curvature"]) == mesh.n_points
    moving_steps = view._steps
    quality.end_interaction()
    qtbot.waitUntil(lambda: quality.full, timeout=5000)
    assert view._steps < moving_steps
    np.testing.assert_allclose(np.array(view.surface_mesh.points),
                               surface.evaluate(*view.params).reshape(-1, 3), atol=1e-9)
    checker = dataclasses.replace(display, color_mode="checker")
    window.doc.set_object(object_id, dataclasses.replace(window.doc.object(object_id), display=checker))
    quality.begin_interaction()                                     # again, with texture coordinates
    mesh = view.surface_mesh
    assert mesh.n_points < side * side and len(mesh.active_texture_coordinates) == mesh.n_points


def test_full_quality_kept_during_interaction_keeps_the_still_detail(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    view, quality = window.scene.views[_big_curve(window)], window.dragger.quality
    still = view.sample_params.size
    quality.keep_full = True
    quality.begin_interaction()
    assert view.sample_params.size == still


def test_every_kth_sample_and_always_the_last() -> None:
    np.testing.assert_array_equal(coarse_indices(10, 3), [0, 3, 6, 9])
    np.testing.assert_array_equal(coarse_indices(11, 3), [0, 3, 6, 9, 10])
    np.testing.assert_array_equal(coarse_indices(4, 1), [0, 1, 2, 3])


def test_a_mouse_drag_on_a_large_curve_shows_the_moved_piece_whole_then_the_still_detail(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Through the user's path: a press on control point 5000 in the view, moves, a release."""
    from PyQt6.QtCore import QPoint, Qt
    from PyQt6.QtTest import QTest

    from tests.app.conftest import screen_pos

    object_id = _big_curve(window)
    view, renderer, widget = window.scene.views[object_id], window.plotter.renderer, window.plotter
    window.plotter.camera.Zoom(20.0)                 # point 5000 alone under the cursor
    window.plotter.camera.SetFocalPoint(*pad3(window.doc.object(object_id).curve.control_points[5000]))
    window.plotter.render()
    start = screen_pos(window, window.doc.object(object_id).curve.control_points[5000])
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    assert window.dragger.drag is not None and window.dragger.drag.key == 5000
    for k in range(1, 6):
        QTest.mouseMove(widget, start + QPoint(3 * k, -6 * k))
    assert window.dragger.quality.interacting
    curve = window.doc.object(object_id).curve
    params, knots = view._sampler.params, curve.knots
    support = params[(params > knots[5000]) & (params < knots[5000 + curve.degree + 1])]
    assert np.isin(support, view.sample_params).all()                # the moved piece in full
    np.testing.assert_allclose(np.array(view.curve_mesh.points), pad3(curve.evaluate(view.sample_params)), atol=1e-9)
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start + QPoint(15, -30))
    assert window.undo.count() == 1 and not window.dragger.quality.interacting
    curve = window.doc.object(object_id).curve
    every = pad3(curve.evaluate(params))
    screen = screen_of(renderer)
    # the drag made a sharp tip: there a chord misses by up to half its length, which is at most
    # the spacing plus one sample step on the screen
    step = float(np.max(np.linalg.norm(np.diff(screen.project(every)[0], axis=0), axis=1)))
    assert _left_out_distance(screen, every, _shown_indices(view)) <= (STILL.line + step) / 2


def test_many_shown_points_are_drawn_flat_and_a_few_as_spheres(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Still frames: more than SPHERES_UP_TO shown net points are drawn flat (as Rhino
    draws control points; 9,749 shaded spheres were 16 of the 100×100 net's 78 ms still frame),
    a smaller net keeps its spheres, also after an interaction (which may flatten every point
    and restores them)."""
    from app.scene.meshes import SPHERES_UP_TO
    from core.construct.conics import flat_grid

    quality = window.dragger.quality
    for n, spheres in ((60, False), (30, True)):
        display = SurfaceDisplay(samples_per_span=2)
        window.load_design(Design((SurfaceObject("net", flat_grid(n, n, (3, 3), float(n)), display),)))
        window.plotter.render()
        view = window.scene.views[window.doc.ids()[0]]
        shown = view.points_mesh.n_verts
        assert (shown > SPHERES_UP_TO) == (not spheres), shown
        points = view.actors["points"].GetProperty()
        assert bool(points.GetRenderPointsAsSpheres()) is spheres
        quality.begin_interaction()
        window.plotter.render()
        quality.end_interaction(at_once=True)
        qtbot.waitUntil(lambda: quality.full, timeout=5000)
        window.plotter.render()
        assert bool(points.GetRenderPointsAsSpheres()) is spheres


def test_a_dense_net_draws_its_points_small_enough_to_show_the_surface_between_them(window) -> None:  # type: ignore[no-untyped-def]
    """Still frames: a 100×100 net's 10,000 points at 11 pixels were one black mass
    over the surface (and 8 ms of the frame); a dense mesh's points are drawn at half the gap
    between neighbours on the screen (3 pixels at least), so the surface shows between them, its
    net one pixel wide, and at full size again once a zoom spreads them out. A small net keeps
    the full sizes."""
    from app.scene import style
    from app.scene.projection import world_to_display
    from app.scene.screen_detail import LEAST_POINT_SIZE, POINT_GAP_SHARE, THIN_LINE_GAP
    from core.construct.conics import flat_grid

    window.set_view("top")
    base = style.POINT_SIZE - 2

    def shown(n: int) -> tuple[float, float]:
        """(point size, share of the net's square on the screen that the points cover)."""
        net = flat_grid(n, n, (3, 3), float(n))
        window.load_design(Design((SurfaceObject("net", net, SurfaceDisplay(samples_per_span=2)),)))
        window.set_view("top")
        window.plotter.render()
        view = window.scene.views[window.doc.ids()[0]]
        size = view.actors["points"].GetProperty().GetPointSize()
        image = np.asarray(window.plotter.screenshot(None, return_img=True))[..., :3].astype(int)
        corners = world_to_display(window.plotter.renderer, pad3(net.control_net.reshape(-1, 3)))
        height = window.plotter.renderer.GetSize()[1]
        (x0, y0), (x1, y1) = corners.min(axis=0)[:2], corners.max(axis=0)[:2]
        inner = image[int(height - y1) + 8: int(height - y0) - 8, int(x0) + 8: int(x1) - 8]
        dark = np.abs(inner - np.array(pv.Color(style.POINT_COLOR).int_rgb)).max(axis=-1) < 30
        return size, float(dark.mean())

    size, covered = shown(100)
    screen = screen_of(window.plotter.renderer)
    view = window.scene.views[window.doc.ids()[0]]
    pixels = screen.project(np.asarray(view.points_mesh.points))[0].reshape(100, 100, 2)
    gap = min(np.median(np.linalg.norm(np.diff(pixels, axis=a), axis=-1)) for a in (0, 1))
    assert size == np.clip(POINT_GAP_SHARE * gap, LEAST_POINT_SIZE, base) < base
    assert covered < 0.6, covered                                   # the surface shows between them
    assert gap < THIN_LINE_GAP and view.actors["net"].GetProperty().GetLineWidth() == 1.0
    window.plotter.camera.zoom(12)                                  # the points spread out
    window.dragger.quality.begin_interaction()
    window.dragger.quality.end_interaction(at_once=True)
    window.plotter.render()
    assert view.actors["points"].GetProperty().GetPointSize() > size
    assert view.actors["net"].GetProperty().GetLineWidth() == style.POLYGON_WIDTH   # 12 x the gap
    small, _ = shown(20)
    assert small == base
    view = window.scene.views[window.doc.ids()[0]]
    assert view.actors["net"].GetProperty().GetLineWidth() == style.POLYGON_WIDTH
