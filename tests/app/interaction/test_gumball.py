"""Edit › Gumball: axis arrows at the selection's centre; dragging the X arrow moves
the selection along X only, exactly as core.transforms.translate does, as one undo step; Ctrl
moves it in whole snapping steps."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt

from app.interaction.rubber_band import snap_step
from core.transforms import translate
from tests.app.conftest import drag, notice, screen_pos


def _setup(window):  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select_objects([object_id])
    window.table.action("edit.gumball").trigger()
    assert window.table.action("edit.gumball").isChecked() and "Gumball on" in notice(window)
    arrows = window.shaping.gumball.arrows()
    assert arrows is not None
    pts = window.doc.object(object_id).points3d()
    centre = 0.5 * (pts.min(axis=0) + pts.max(axis=0))
    for k, (a, b) in enumerate(arrows):                       # from the selection's centre along each axis
        np.testing.assert_allclose(a, centre, atol=1e-12)
        direction = (b - a) / np.linalg.norm(b - a)
        np.testing.assert_allclose(direction, np.eye(3)[k], atol=1e-12)
    return object_id, arrows


def test_dragging_the_x_arrow_moves_the_selection_along_x_as_one_step(window) -> None:  # type: ignore[no-untyped-def]
    object_id, arrows = _setup(window)
    before = window.doc.object(object_id)
    a, b = arrows[0]
    grip = a + 0.7 * (b - a)
    start = screen_pos(window, grip)
    end = start + QPoint(60, 25)                               # off the axis too: only x counts
    drag(window, start, end)
    after = window.doc.object(object_id)
    offset = after.points3d()[0] - before.points3d()[0]
    assert offset[0] > 0.1 and offset[1] == 0.0 and offset[2] == 0.0
    np.testing.assert_allclose(after.curve.control_points, translate(before.curve, offset).control_points,
                               atol=1e-12)
    np.testing.assert_array_equal(after.curve.knots, before.curve.knots)
    # the grabbed point of the arrow followed the cursor along x (within a pixel of rounding)
    assert abs(screen_pos(window, grip + offset).x() - end.x()) <= 1
    assert window.undo.count() == 1 and window.undo.undoText().startswith("Gumball move")
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_ctrl_moves_in_whole_steps(window) -> None:  # type: ignore[no-untyped-def]
    object_id, arrows = _setup(window)
    before = window.doc.object(object_id)
    a, b = arrows[0]
    start = screen_pos(window, a + 0.7 * (b - a))
    drag(window, start, start + QPoint(75, 0), modifier=Qt.KeyboardModifier.ControlModifier)
    offset = window.doc.object(object_id).points3d()[0] - before.points3d()[0]
    step = snap_step(before.points3d())
    assert offset[0] != 0 and abs(offset[0] / step - round(offset[0] / step)) < 1e-9
    assert window.doc.object(object_id).curve.control_points.shape == before.curve.control_points.shape
    assert window.undo.count() == 1


def test_a_press_beside_the_arrows_does_not_move_the_selection(window) -> None:  # type: ignore[no-untyped-def]
    _object_id, arrows = _setup(window)
    a, b = arrows[0]
    start = screen_pos(window, a + 0.5 * (b - a)) + QPoint(0, 40)
    drag(window, start, start + QPoint(40, 0))
    assert not any(window.undo.text(i).startswith("Gumball") for i in range(window.undo.count()))
    window.table.action("edit.gumball").trigger()              # off: the arrows go, a press there is no move
    assert window.shaping.gumball.arrows() is None
    assert not window.shaping.gumball.sketch.actors["gumball-move-x"].GetVisibility()
    drag(window, screen_pos(window, a + 0.7 * (b - a)), screen_pos(window, a + 0.7 * (b - a)) + QPoint(40, 0))
    assert not any(window.undo.text(i).startswith("Gumball") for i in range(window.undo.count()))


def test_a_whole_object_drag_is_previewed_by_the_actors_user_matrix(window) -> None:  # type: ignore[no-untyped-def]
    """Moving a whole object, the preview maps its actors (exact: the map is affine) and leaves the
    document alone until the release, which pushes the one step; the actors end unmapped."""
    from PyQt6.QtTest import QTest

    object_id, arrows = _setup(window)
    before = window.doc.object(object_id)
    a, b = arrows[0]
    start = screen_pos(window, a + 0.7 * (b - a))
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 4):
        QTest.mouseMove(window.plotter, start + QPoint(20 * k, 0))
    assert window.doc.object(object_id) == before and window.undo.count() == 0
    curve_actor = window.scene.views[object_id].actors["curve"]
    user = curve_actor.GetUserMatrix()
    assert user is not None and user.GetElement(0, 3) > 0.1 and user.GetElement(1, 3) == 0.0
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       start + QPoint(60, 0))
    after = window.doc.object(object_id)
    np.testing.assert_allclose(after.points3d() - before.points3d(),
                               np.tile([user.GetElement(0, 3), 0.0, 0.0], (len(before.points3d()), 1)), atol=1e-12)
    assert curve_actor.GetUserMatrix() is None and window.undo.count() == 1
