"""Surface › Drag by a Point on It: a press on the surface, off the net points,
grabs S(u, v) under the cursor; dragging puts that point on the cursor's ray exactly, by the
least change of the net (equal to numpy's pseudo-inverse solution), only the support moving; one
undo step; with the action off the same press turns the camera and changes nothing."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from core.design.io import load_design
from core.edit.point_on import surface_basis
from tests.app.conftest import EXAMPLES, drag, notice, screen_pos


def _patch(window):  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    window.set_view("iso")
    window.plotter.render()
    object_id = window.doc.ids()[0]
    obj = window.doc.object(object_id)
    (u0, u1), (v0, v1) = obj.surface.domain
    u, v = u0 + 0.37 * (u1 - u0), v0 + 0.61 * (v1 - v0)        # between net points
    return object_id, obj, (u, v), screen_pos(window, obj.surface.evaluate([u], [v])[0, 0])


def _ray(window) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """The ray through the pixel of the last mouse event, as VTK's interactor reports it."""
    from app.scene.projection import display_ray

    return display_ray(window.plotter.renderer, *window.plotter.iren.interactor.GetEventPosition())


def test_a_drag_on_the_surface_moves_the_point_under_the_cursor_by_the_least_change(window) -> None:  # type: ignore[no-untyped-def]
    object_id, before, (u, v), start = _patch(window)
    window.table.action("surface.drag_point").trigger()
    assert "press on a surface" in notice(window)
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    grab = window.dragger.surface_drag.grab
    assert grab is not None and window.dragger.drag is None
    gu, gv = grab.params                                    # the point under the cursor, on its ray
    origin, direction = _ray(window)
    w = before.surface.evaluate([gu], [gv])[0, 0] - origin
    assert np.linalg.norm(w - (w @ direction) * direction) < 1e-9
    assert abs(gu - u) < 0.05 and abs(gv - v) < 0.05
    support = window.dragger.surface_drag.support()
    assert 0 < len(support) <= before.surface.control_net.shape[0] * before.surface.control_net.shape[1]
    end = start + QPoint(30, -45)
    for k in range(1, 6):
        QTest.mouseMove(window.plotter, start + (end - start) * (k / 5))
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
    after = window.doc.object(object_id)
    point = after.surface.evaluate([gu], [gv])[0, 0]
    origin, direction = _ray(window)
    w = point - origin
    assert np.linalg.norm(w - (w @ direction) * direction) < 1e-6 * np.ptp(before.points3d())  # on the ray
    # the least change: the pseudo-inverse of the basis rows times the point's move, the four
    # corners held where they were (Edit › Keep Ends When Dragging, on by default;
    # every corner of a Bézier patch shares the support of S(u, v))
    (u0, u1), (v0, v1) = before.surface.domain
    corners = [(a, b) for a in (u0, u1) for b in (v0, v1)]
    rows = np.array([surface_basis(before.surface, a, b).ravel() for a, b in [(gu, gv), *corners]])
    goal_move = point - before.surface.evaluate([gu], [gv])[0, 0]
    moves = np.vstack([goal_move, np.zeros((4, 3))])
    least = (np.linalg.pinv(rows) @ moves).reshape(before.surface.control_net.shape)
    np.testing.assert_allclose(after.surface.control_net - before.surface.control_net, least, atol=1e-12)
    for a, b in corners:
        np.testing.assert_allclose(after.surface.evaluate([a], [b]), before.surface.evaluate([a], [b]), atol=1e-12)
    np.testing.assert_array_equal(after.surface.directions[0].knots, before.surface.directions[0].knots)
    assert window.undo.count() == 1 and window.undo.undoText().startswith("Drag surface at u")
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_with_the_action_off_a_press_on_the_surface_changes_nothing(window) -> None:  # type: ignore[no-untyped-def]
    object_id, before, _uv, start = _patch(window)
    camera = window.plotter.camera.position
    drag(window, start, start + QPoint(30, -45))
    assert window.doc.object(object_id) == before and window.undo.count() == 0
    assert window.plotter.camera.position != camera                 # the press turned the camera
    window.table.action("surface.drag_point").trigger()
    window.table.action("surface.drag_point").trigger()          # on and off again
    assert "turns the camera" in notice(window)
    window.set_view("iso")                                       # the first drag turned the camera
    window.plotter.render()
    drag(window, start, start + QPoint(30, -45))
    assert window.doc.object(object_id) == before and window.undo.count() == 0


def test_escape_during_a_surface_drag_puts_the_surface_back(window) -> None:  # type: ignore[no-untyped-def]
    object_id, before, _uv, start = _patch(window)
    window.table.action("surface.drag_point").trigger()
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    QTest.mouseMove(window.plotter, start + QPoint(20, -30))
    assert window.doc.object(object_id) != before
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       start + QPoint(20, -30))
    assert window.doc.object(object_id) == before and window.undo.count() == 0
