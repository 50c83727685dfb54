"""Curve › Edit Points (Rhino's EditPtOn): the markers are the curve's edit points
(the curve at its Greville abscissae); dragging one re-solves the curve so that it passes through
the cursor's point of the drag plane there, the other edit points staying put; one undo step."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from core.geometry.points import pad3
from tests.app.conftest import notice, screen_pos


def _greville_points(curve) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """The edit points by hand: the curve at t*_i = (t_{i+1} + ... + t_{i+p}) / p (clamped curve)."""
    p, t = curve.degree, np.asarray(curve.knots, float)
    params = np.array([t[i + 1:i + p + 1].mean() for i in range(len(curve.control_points))])
    return params, pad3(curve.evaluate(params))


def _turn_on(window) -> None:  # type: ignore[no-untyped-def]
    window.doc.select(window.doc.ids()[0])
    action = window.table.action("curve.edit_points")
    action.trigger()
    assert action.isChecked()
    assert "Edit points on" in notice(window)


def test_the_markers_are_the_edit_points_and_a_drag_puts_one_on_the_cursor(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id)
    _turn_on(window)
    params, points = _greville_points(before.curve)
    markers = window.shaping.edit_points.sketch.actors["edit-points"]
    assert markers.GetVisibility()
    np.testing.assert_allclose(np.asarray(markers.GetMapper().GetInput().points), points, atol=1e-12)
    k = 2
    start = screen_pos(window, points[k])
    end = start + QPoint(30, -45)
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    assert window.shaping.edit_points.grab is not None and window.dragger.drag is None
    for step in range(1, 6):
        QTest.mouseMove(window.plotter, start + (end - start) * (step / 5))
    last = window.plotter.iren.interactor.GetEventPosition()
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
    from app.scene.projection import display_ray

    origin, direction = display_ray(window.plotter.renderer, *last)
    goal = origin + (-origin[2] / direction[2]) * direction      # the cursor's point of the plane z = 0
    after = window.doc.object(object_id).curve
    reached = pad3(after.evaluate(params))
    np.testing.assert_allclose(reached[k], goal, atol=1e-9)
    others = np.delete(np.arange(len(params)), k)
    np.testing.assert_allclose(reached[others], points[others], atol=1e-9)   # the other edit points stay
    np.testing.assert_array_equal(after.knots, before.curve.knots)
    np.testing.assert_array_equal(after.weights, before.curve.weights)
    assert after.degree == before.curve.degree
    # the markers follow the new curve
    np.testing.assert_allclose(np.asarray(markers.GetMapper().GetInput().points), reached, atol=1e-12)
    assert window.undo.count() == 1 and window.undo.undoText() == f"Move edit point {k}"
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_escape_puts_the_curve_back_and_off_the_markers_go(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id)
    _turn_on(window)
    _params, points = _greville_points(before.curve)
    start = screen_pos(window, points[4])
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    QTest.mouseMove(window.plotter, start + QPoint(0, 40))
    assert window.doc.object(object_id) != before
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start + QPoint(0, 40))
    assert window.doc.object(object_id) == before and window.undo.count() == 0
    window.table.action("curve.edit_points").trigger()
    assert not window.shaping.edit_points.sketch.actors["edit-points"].GetVisibility()
    # with the mode off a press there is no edit-point drag
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    assert window.shaping.edit_points.grab is None
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
