"""Driving the editor as a user does: dragging points, the camera, undo/redo, adding points."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from core.design.model import CurveObject
from tests.app.conftest import drag, notice, save_grab, screen_pos


def _curve_id(window) -> int:  # type: ignore[no-untyped-def]
    return window.doc.ids()[0]


def test_dragging_a_point_moves_it_updates_the_mesh_and_keeps_the_camera(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _curve_id(window)
    before = window.doc.object(object_id)
    view = window.scene.views[object_id]
    mesh_before = np.array(view.curve_mesh.points)
    camera_before = window.plotter.camera_position
    start = screen_pos(window, before.curve.control_points[3])
    drag(window, start, start + QPoint(0, -60))
    after = window.doc.object(object_id)
    moved = after.curve.control_points[3] - before.curve.control_points[3]
    assert moved[1] > 0.3 and abs(moved[0]) < 0.05           # up on screen = +y in the top view
    np.testing.assert_array_equal(np.delete(after.curve.control_points, 3, 0),
                                  np.delete(before.curve.control_points, 3, 0))
    assert not np.allclose(np.array(view.curve_mesh.points), mesh_before)
    np.testing.assert_allclose(np.array(view.curve_mesh.points),
                               after.curve.evaluate(view.sample_params), atol=1e-9)
    assert window.plotter.camera_position == camera_before
    assert window.undo.count() == 1 and window.undo.undoText() == "Move point 3"
    assert window.doc.selected_point == 3
    save_grab(window, "drag-point")
    window.undo.undo()
    assert window.doc.object(object_id) == before
    np.testing.assert_allclose(np.array(view.curve_mesh.points), mesh_before, atol=1e-12)
    window.undo.redo()
    assert window.doc.object(object_id) == after


def test_drag_on_empty_space_rotates_the_camera_and_changes_nothing(window) -> None:  # type: ignore[no-untyped-def]
    window.set_view("iso")
    window.plotter.render()
    design = window.doc.design()
    camera_before = window.plotter.camera_position
    drag(window, QPoint(40, 40), QPoint(140, 90), steps=8)
    assert window.plotter.camera_position != camera_before
    assert window.doc.design() == design
    assert window.undo.count() == 0


def test_axis_constraint_moves_along_x_only(window) -> None:  # type: ignore[no-untyped-def]
    window.set_view("iso")
    window.plotter.render()
    object_id = _curve_id(window)
    before = window.doc.object(object_id).curve.control_points[2].copy()
    start = screen_pos(window, before)
    QTest.keyPress(window.plotter, Qt.Key.Key_X)
    drag(window, start, start + QPoint(50, 30))
    QTest.keyRelease(window.plotter, Qt.Key.Key_X)
    after = window.doc.object(object_id).curve.control_points[2]
    assert abs(after[0] - before[0]) > 0.1 and after[1] == before[1]


def test_escape_cancels_a_drag(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _curve_id(window)
    before = window.doc.object(object_id)
    start = screen_pos(window, before.curve.control_points[1])
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    QTest.mouseMove(window.plotter, start + QPoint(30, 30))
    assert window.doc.object(object_id) != before
    QTest.keyPress(window.plotter, Qt.Key.Key_Escape)
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       start + QPoint(30, 30))
    assert window.doc.object(object_id) == before and window.undo.count() == 0


def test_ctrl_click_inserts_on_the_polygon_and_appends_elsewhere(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _curve_id(window)
    window.doc.select(object_id, None)
    pts = window.doc.object(object_id).curve.control_points
    middle = screen_pos(window, (pts[1] + pts[2]) / 2)
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.ControlModifier, middle)
    curve = window.doc.object(object_id).curve
    assert curve.control_points.shape[0] == 8
    np.testing.assert_allclose(curve.control_points[2], (pts[1] + pts[2]) / 2, atol=0.05)
    assert window.undo.undoText() == "Insert point"
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.ControlModifier, QPoint(30, 30))
    assert window.doc.object(object_id).curve.control_points.shape[0] == 9
    assert window.undo.undoText() == "Append point"
    window.undo.undo()
    window.undo.undo()
    np.testing.assert_array_equal(window.doc.object(object_id).curve.control_points, pts)


def test_delete_point_and_refusal_when_degree_forbids(window) -> None:  # type: ignore[no-untyped-def]
    object_id = _curve_id(window)
    window.doc.select(object_id, 3)
    window.edits.delete_selected_points()
    assert window.doc.object(object_id).curve.control_points.shape[0] == 6
    for _ in range(2):
        window.doc.select(object_id, 0)
        window.edits.delete_selected_points()
    assert window.doc.object(object_id).curve.control_points.shape[0] == 4
    window.doc.select(object_id, 0)
    window.edits.delete_selected_points()
    assert window.doc.object(object_id).curve.control_points.shape[0] == 4
    assert "needs at least 4 points" in notice(window)


def test_shift_wheel_over_a_point_changes_its_weight(window) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtCore import QPointF
    from PyQt6.QtGui import QWheelEvent
    from PyQt6.QtWidgets import QApplication

    object_id = _curve_id(window)
    pos = screen_pos(window, window.doc.object(object_id).curve.control_points[4])
    for _ in range(3):
        event = QWheelEvent(QPointF(pos), QPointF(window.plotter.mapToGlobal(pos)), QPoint(0, 0), QPoint(0, 120),
                            Qt.MouseButton.NoButton, Qt.KeyboardModifier.ShiftModifier,
                            Qt.ScrollPhase.NoScrollPhase, False)
        QApplication.sendEvent(window.plotter, event)
    obj = window.doc.object(object_id)
    assert isinstance(obj, CurveObject)
    assert obj.curve.weights[4] == np.float64(1.1) ** 3 or abs(obj.curve.weights[4] - 1.1**3) < 1e-12
    assert window.undo.count() == 1                       # wheel steps merge into one undo step
    window.undo.undo()
    assert window.doc.object(object_id).curve.weights[4] == 1.0


def test_two_d_mode_pans_instead_of_rotating(window) -> None:  # type: ignore[no-untyped-def]
    window.table.action("view.two_d").trigger()
    window.plotter.render()
    assert window.plotter.camera.parallel_projection
    direction_before = np.subtract(window.plotter.camera.focal_point, window.plotter.camera.position)
    focal_before = np.array(window.plotter.camera.focal_point)
    drag(window, QPoint(30, 30), QPoint(130, 80), steps=6)
    direction_after = np.subtract(window.plotter.camera.focal_point, window.plotter.camera.position)
    np.testing.assert_allclose(direction_after, direction_before, atol=1e-9)     # still looking down z
    assert np.linalg.norm(np.array(window.plotter.camera.focal_point) - focal_before) > 1e-3
    assert window.undo.count() == 0
    window.table.action("view.two_d").trigger()
    assert not window.plotter.camera.parallel_projection


def test_hover_shows_the_point_in_the_status_bar(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = _curve_id(window)
    window.doc.select(object_id, None)
    pos = screen_pos(window, window.doc.object(object_id).curve.control_points[5])
    # QTest moves the X pointer: the motion event reaches the view when the X server sends it
    # (and not at all if the pointer is already there), so come from elsewhere and wait for it
    QTest.mouseMove(window.plotter, QPoint(5, 5))
    QTest.mouseMove(window.plotter, pos)
    qtbot.waitUntil(lambda: "hover" in window.hover_label.text(), timeout=5000)
    text = window.hover_label.text()
    assert "hover" in text and "point 5" in text and "(5, 2, 0)" in text and "w=1" in text
    assert window.hover_actor.GetVisibility()
    np.testing.assert_allclose(window.hover_mesh.points[0], [5, 2, 0])
    QTest.mouseMove(window.plotter, QPoint(5, 5))
    qtbot.waitUntil(lambda: not window.hover_actor.GetVisibility(), timeout=5000)


def test_edit_menu_names_the_action_and_has_platform_shortcuts(window) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtGui import QKeySequence

    object_id = _curve_id(window)
    before = window.doc.object(object_id)
    start = screen_pos(window, before.curve.control_points[2])
    drag(window, start, start + QPoint(25, 25))
    after = window.doc.object(object_id)
    edit = next(a for a in window.menuBar().actions() if a.text() == "&Edit").menu()
    undo_action, redo_action = edit.actions()[:2]
    assert undo_action.text() == "&Undo Move point 2"
    assert undo_action.shortcut() == QKeySequence(QKeySequence.StandardKey.Undo)
    assert QKeySequence("Ctrl+Shift+Z") in redo_action.shortcuts()
    # (Xvfb has no window manager to activate the window, so shortcuts are checked, actions triggered)
    undo_action.trigger()
    assert window.doc.object(object_id) == before and redo_action.text() == "&Redo Move point 2"
    redo_action.trigger()
    assert window.doc.object(object_id) == after
    for action in window.findChildren(type(undo_action)):
        if action.text() and not action.isSeparator():
            assert action.toolTip(), f"{action.text()} has no tooltip"


def test_points_of_a_2d_curve_follow_the_mouse_in_their_plane(window) -> None:  # type: ignore[no-untyped-def]
    from core import BSplineCurve
    from core.design.model import Design

    window.load_design(Design((CurveObject("flat", BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], 3)),)))
    window.set_view("iso")
    window.plotter.render()
    object_id = window.doc.ids()[0]
    start = screen_pos(window, [3.0, 2.0, 0.0])
    drag(window, start, start + QPoint(30, 0))
    moved = window.doc.object(object_id).curve.control_points[2]
    from app.scene.projection import world_to_display

    # the new point is where the mouse is, seen through the camera: its screen position matches
    xy = world_to_display(window.plotter.renderer, np.array([[moved[0], moved[1], 0.0]]))[0]
    height = window.plotter.renderer.GetSize()[1]
    target = start + QPoint(30, 0)
    assert abs(xy[0] - target.x()) < 2 and abs((height - xy[1]) - target.y()) < 2
