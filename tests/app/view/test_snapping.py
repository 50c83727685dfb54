"""Snaps, working planes and Keep Planar through the user's path: the View › Snap and View ›
Working Plane actions, then a mouse drag on the view; the landing point is checked exactly."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve
from core.geometry.planes import curve_plane
from tests.app.conftest import close_modals, drag, screen_pos


def _two_curves(window) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    a = BSplineCurve(np.array([[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 1, 0.0]]), 3)
    b = BSplineCurve(np.array([[4, 3, 0], [5, 4, 0], [6, 3, 0.0]]), 2)
    window.load_design(Design((CurveObject("a", a), CurveObject("b", b))))
    window.set_view("top")
    window.plotter.render()
    return tuple(window.doc.ids())  # type: ignore[return-value]


def test_point_drag_snaps_to_the_end_of_another_curve_and_shows_the_marker(window) -> None:  # type: ignore[no-untyped-def]
    a, b = _two_curves(window)
    window.table.action("view.snap.ends").trigger()
    assert window.table.action("view.snap.ends").isChecked()
    start = screen_pos(window, window.doc.object(a).curve.control_points[3])
    end_b = window.doc.object(b).curve.evaluate([0.0])[0]
    near = screen_pos(window, end_b) + QPoint(4, -3)                 # a few pixels off the end
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 6):
        QTest.mouseMove(window.plotter, start + (near - start) * (k / 5))
    marker = window.view_control.placement.placement.sketch.actors["snap-marker"]
    assert marker.GetVisibility()
    np.testing.assert_allclose(np.asarray(marker.GetMapper().GetInput().points)[0], end_b, atol=1e-12)
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, near)
    assert not marker.GetVisibility()
    np.testing.assert_allclose(window.doc.object(a).curve.control_points[3], end_b, atol=1e-12)
    assert window.undo.count() == 1


def test_without_snaps_the_same_drag_lands_off_the_end(window) -> None:  # type: ignore[no-untyped-def]
    a, b = _two_curves(window)
    start = screen_pos(window, window.doc.object(a).curve.control_points[3])
    end_b = window.doc.object(b).curve.evaluate([0.0])[0]
    drag(window, start, screen_pos(window, end_b) + QPoint(4, -3))
    assert np.linalg.norm(window.doc.object(a).curve.control_points[3] - end_b) > 1e-3


def test_grid_snap_puts_the_point_on_a_grid_node(window) -> None:  # type: ignore[no-untyped-def]
    a, _ = _two_curves(window)
    window.table.action("view.snap.grid").trigger()
    start = screen_pos(window, window.doc.object(a).curve.control_points[1])
    drag(window, start, start + QPoint(23, 17))
    from app.interaction.rubber_band import snap_step

    p = window.doc.object(a).curve.control_points[1]
    step = snap_step(window.doc.design().objects[0].points3d())
    np.testing.assert_allclose(p / step, np.round(p / step), atol=1e-9)
    assert np.any(p != np.array([1.0, 2.0, 0.0]))


def test_keep_planar_holds_a_tilted_planar_curve_in_its_plane_in_the_iso_view(window) -> None:  # type: ignore[no-untyped-def]
    # a planar 3-D curve in the plane x + 2y + 4z = 4 (not facing the iso camera)
    pts = np.array([[4, 0, 0], [0, 2, 0], [0, 0, 1], [1, 1, 0.25], [2, 0, 0.5]])
    normal = np.array([1.0, 2.0, 4.0])
    window.load_design(Design((CurveObject("tilted", BSplineCurve(pts, 3)),)))
    window.set_view("iso")
    window.plotter.render()
    object_id = window.doc.ids()[0]
    assert window.table.action("view.plane.keep_planar").isChecked()
    start = screen_pos(window, pts[3])
    drag(window, start, start + QPoint(30, -40))
    moved = window.doc.object(object_id).curve.control_points
    assert np.linalg.norm(moved[3] - pts[3]) > 0.05
    np.testing.assert_allclose(moved @ normal, 4.0, atol=1e-12)
    assert curve_plane(window.doc.object(object_id).curve) is not None
    window.undo.undo()
    window.table.action("view.plane.keep_planar").trigger()       # off: the drag faces the camera
    drag(window, start, start + QPoint(30, -40))
    assert abs(window.doc.object(object_id).curve.control_points[3] @ normal - 4.0) > 1e-3


def test_world_yz_plane_keeps_drags_at_x_zero_and_the_grid_follows(window) -> None:  # type: ignore[no-untyped-def]
    pts = np.array([[0, 0, 0], [0, 1, 1], [0, 2, 0], [0, 3, 1.0]])
    window.load_design(Design((CurveObject("wall", BSplineCurve(pts, 3)),)))
    window.set_view("iso")
    window.plotter.render()
    window.table.action("view.plane.yz").trigger()
    assert window.table.action("view.plane.yz").isChecked() and not window.table.action("view.plane.free").isChecked()
    object_id = window.doc.ids()[0]
    start = screen_pos(window, pts[1])
    drag(window, start, start + QPoint(-25, 30))
    p = window.doc.object(object_id).curve.control_points[1]
    assert p[0] == 0.0 or abs(p[0]) < 1e-12
    assert np.linalg.norm(p - pts[1]) > 0.05
    np.testing.assert_allclose(window.view_control.ground.plane.normal, [1, 0, 0])


def test_three_point_plane_needs_three_non_collinear_points(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    timer = close_modals(qtbot)
    pts = np.array([[0, 0, 0], [1, 1, 0], [2, 2, 0], [0, 0, 2.0], [3, 0, 0]])
    window.load_design(Design((CurveObject("c", BSplineCurve(pts, 3)),)))
    object_id = window.doc.ids()[0]
    window.doc.select_points(object_id, (0, 1, 2))                 # collinear
    window.table.action("view.plane.three").trigger()
    assert window.view_control.placement.placement.plane is None
    assert window.table.action("view.plane.free").isChecked()
    window.doc.select_points(object_id, (0, 1, 3))
    window.table.action("view.plane.three").trigger()
    plane = window.view_control.placement.placement.plane
    assert plane is not None
    np.testing.assert_allclose(plane.signed_distance(pts[[0, 1, 3]]), 0.0, atol=1e-12)
    timer.stop()
