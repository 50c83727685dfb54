"""Dragging the curve itself: a press on the curve's line, off the control points,
drags C(t) so that it lands on the cursor's ray exactly, by the minimal change of the control
points, as one undo step; the moving control points are marked during the drag."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from core.edit.point_on import curve_basis
from core.geometry.points import pad3
from tests.app.conftest import drag, screen_pos


def _ray_distance(window, xy: tuple[int, int], world: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    """Distance of ``world`` from the ray through display pixel ``xy``."""
    from app.scene.projection import display_ray

    origin, direction = display_ray(window.plotter.renderer, *xy)
    w = pad3(world) - origin
    return float(np.linalg.norm(w - (w @ direction) * direction))


def _press_point(window, curve, t: float) -> QPoint:  # type: ignore[no-untyped-def]
    return screen_pos(window, pad3(curve.evaluate([t])[0]))


def test_dragging_a_curve_point_puts_it_on_the_cursor_ray_with_the_minimal_change(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id)
    curve = before.curve
    lo, hi = curve.domain
    t_press = lo + 0.43 * (hi - lo)                     # between control points, on the line
    start = _press_point(window, curve, t_press)
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    grab = window.dragger.curve_drag.grab
    assert grab is not None and grab.object_id == object_id and window.dragger.drag is None
    assert abs(grab.t - t_press) < 0.02 * (hi - lo)
    end = start + QPoint(25, -50)
    for k in range(1, 6):
        QTest.mouseMove(window.plotter, start + (end - start) * (k / 5))
    marker = window.dragger.curve_drag.sketch.actors["curve-drag-support"]
    support = window.dragger.curve_drag.support()
    assert marker.GetVisibility() and marker.GetMapper().GetInput().n_points == len(support) <= curve.degree + 1
    last = window.plotter.iren.interactor.GetEventPosition()       # the pixel VTK got for the last move
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
    assert not marker.GetVisibility()
    after = window.doc.object(object_id).curve
    t = grab.t
    point = pad3(after.evaluate([t])[0])
    scale = float(np.abs(curve.control_points).max())
    assert _ray_distance(window, last, point) < 1e-9 * scale        # on the cursor's ray
    assert abs(point[2]) < 1e-12                                    # a 2-D curve stays in z = 0
    change = after.control_points - curve.control_points
    np.testing.assert_array_equal(np.flatnonzero(np.abs(change).sum(axis=1)), support)
    # the least-norm change meeting C(t) = target: numpy's pseudo-inverse of the basis row
    row = curve_basis(curve, [t])
    target = after.evaluate([t])
    expected = np.linalg.pinv(row) @ (target - curve.evaluate([t]))
    np.testing.assert_allclose(change, expected, atol=1e-12)
    assert window.undo.count() == 1 and window.undo.undoText().startswith("Drag curve")
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_escape_during_a_curve_drag_puts_the_curve_back(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id)
    lo, hi = before.curve.domain
    start = _press_point(window, before.curve, lo + 0.6 * (hi - lo))
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    QTest.mouseMove(window.plotter, start + QPoint(0, 40))
    assert window.doc.object(object_id) != before
    assert window.dragger.cancel_drag()
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start + QPoint(0, 40))
    assert window.doc.object(object_id) == before and window.undo.count() == 0


def test_a_press_off_the_curve_still_turns_the_camera(window) -> None:  # type: ignore[no-untyped-def]
    window.set_view("iso")
    window.plotter.render()
    design = window.doc.design()
    camera = window.plotter.camera_position
    drag(window, QPoint(30, 30), QPoint(120, 80), steps=6)
    assert window.dragger.curve_drag.grab is None
    assert window.plotter.camera_position != camera and window.doc.design() == design


def test_the_status_line_measures_the_length_once_the_curve_holds_still(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """A curve drag reshapes the curve on every step; its arc length (the slow part of the status
    line) comes once the curve holds still, and is then the new curve's length."""
    from core.analysis.arclength import arc_length

    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    qtbot.waitUntil(lambda: f"length {arc_length(window.doc.object(object_id).curve):.6g}"
                    in window.hover_label.full_text())
    curve = window.doc.object(object_id).curve
    lo, hi = curve.domain
    start = _press_point(window, curve, lo + 0.43 * (hi - lo))
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    QTest.mouseMove(window.plotter, start + QPoint(10, -20))
    QTest.qWait(5)                                       # one turn of the loop: redrawn, not measured
    assert "length …" in window.hover_label.full_text()
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       start + QPoint(10, -20))
    moved = window.doc.object(object_id).curve
    assert moved != curve
    qtbot.waitUntil(lambda: f"length {arc_length(moved):.6g}" in window.hover_label.full_text())
