"""Edit › Gumball's rings and boxes (as Rhino's gumball): a drag on the Z ring rotates
the selection about Z through its centre, exactly as core.transforms.rotate does; a drag on the X
box scales it along X only (Shift: uniformly); Ctrl rounds to 15° and to 0.1; the handles keep
their size on screen when the view zooms; each gesture is one undo step."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from app.interaction.gumball_handles import BOX_SHARE, HANDLES, RING_SHARE, Handle
from core.transforms import rotate, scale
from tests.app.conftest import drag, notice, screen_pos

Z = np.array([0.0, 0.0, 1.0])


def _on(window):  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select_objects([object_id])
    window.table.action("edit.gumball").trigger()
    assert "ring to rotate" in notice(window)
    centre, length = window.shaping.gumball.placement()
    return object_id, window.doc.object(object_id), centre, length


def _ring_point(centre: np.ndarray, length: float, degrees: float) -> np.ndarray:
    t = np.radians(degrees)                      # the Z ring runs from +X towards +Y
    return centre + RING_SHARE * length * np.array([np.cos(t), np.sin(t), 0.0])


def _turn(before: np.ndarray, after: np.ndarray, centre: np.ndarray) -> float:
    """The angle about Z that takes the point farthest from the centre from ``before`` to ``after``."""
    k = int(np.argmax(np.linalg.norm((before - centre)[:, :2], axis=1)))
    a, b = (before - centre)[k, :2], (after - centre)[k, :2]
    return float(np.arctan2(a[0] * b[1] - a[1] * b[0], a @ b))


def test_the_z_ring_is_drawn_and_a_drag_on_it_rotates_about_z_as_one_step(window) -> None:  # type: ignore[no-untyped-def]
    object_id, before, centre, length = _on(window)
    QTest.qWait(60)                                              # the requested frame is drawn
    image = np.asarray(window.plotter.screenshot(None, return_img=True))[..., :3].astype(int)
    ratio = window.plotter.devicePixelRatioF()
    p = screen_pos(window, _ring_point(centre, length, 45.0))
    pixel = image[int(p.y() * ratio), int(p.x() * ratio)]
    assert pixel[2] > 150 and pixel[0] < 120, f"the blue Z ring is not drawn where it is picked: {pixel}"
    drag(window, p, screen_pos(window, _ring_point(centre, length, 75.0)), steps=8)
    after = window.doc.object(object_id)
    angle = _turn(before.points3d(), after.points3d(), centre)
    assert abs(np.degrees(angle) - 30.0) < 2.0                   # where the cursor went, within pixels
    expected = rotate(before.curve, Z, angle, centre)
    np.testing.assert_allclose(after.curve.control_points, expected.control_points, atol=1e-12)
    np.testing.assert_array_equal(after.curve.knots, before.curve.knots)
    np.testing.assert_array_equal(after.curve.weights, before.curve.weights)
    assert window.undo.count() == 1 and window.undo.undoText().startswith("Gumball rotate about Z")
    assert notice(window).startswith("Rotate about Z by ")                  # the axis named as drawn
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_ctrl_rotates_in_whole_15_degree_steps_past_half_a_turn(window) -> None:  # type: ignore[no-untyped-def]
    """The angle is unwrapped move by move, so a drag once round past 180° is not read as -160°."""
    object_id, before, centre, length = _on(window)
    start = screen_pos(window, _ring_point(centre, length, 40.0))
    end = screen_pos(window, _ring_point(centre, length, 40.0 + 200.0))
    drag(window, start, end, steps=20, modifier=Qt.KeyboardModifier.ControlModifier)
    angle = np.degrees(_turn(before.points3d(), window.doc.object(object_id).points3d(), centre)) % 360.0
    assert abs(angle / 15.0 - round(angle / 15.0)) < 1e-9 and abs(angle - 200.0) <= 15.0
    assert window.undo.count() == 1


def test_the_x_box_scales_along_x_only_and_shift_scales_uniformly(window) -> None:  # type: ignore[no-untyped-def]
    object_id, before, centre, length = _on(window)
    box = centre + BOX_SHARE * length * np.array([1.0, 0.0, 0.0])
    assert window.shaping.gumball.hit(*_display(window, box)) == Handle("scale", 0)
    drag(window, screen_pos(window, box), screen_pos(window, centre + 1.5 * (box - centre)), steps=6)
    after = window.doc.object(object_id)
    pts0, pts1 = before.points3d(), after.points3d()
    factor = (pts1[:, 0] - centre[0]) @ (pts0[:, 0] - centre[0]) / np.sum((pts0[:, 0] - centre[0]) ** 2)
    assert abs(factor - 1.5) < 0.05
    np.testing.assert_allclose(after.curve.control_points, scale(before.curve, [factor, 1, 1], centre).control_points,
                               atol=1e-12)
    assert window.undo.undoText().startswith("Gumball scale X")
    window.undo.undo()
    drag(window, screen_pos(window, box), screen_pos(window, centre + 2.0 * (box - centre)), steps=6,
         modifier=Qt.KeyboardModifier.ShiftModifier | Qt.KeyboardModifier.ControlModifier)
    after = window.doc.object(object_id)
    np.testing.assert_allclose(after.curve.control_points, scale(before.curve, 2.0, centre).control_points,
                               atol=1e-12)                     # Ctrl: exactly 2.0; Shift: y and z too
    assert window.undo.undoText().startswith("Gumball scale uniformly")


def _display(window, world: np.ndarray) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    p = screen_pos(window, world)
    ratio = window.plotter.devicePixelRatioF()
    return p.x() * ratio, window.plotter.renderer.GetSize()[1] - p.y() * ratio


def test_top_view_hides_what_is_edge_on_and_draws_the_boxes_facing_the_viewer(window) -> None:  # type: ignore[no-untyped-def]
    """Seen from the top, the X and Y rings would be lines over the Y and X arrows (a press there
    would be ambiguous) and the Z arrow a dot: Rhino hides them, so does this."""
    _on(window)
    gumball = window.shaping.gumball
    shown = {h.name for h in HANDLES if gumball.handle_points(h) is not None}
    assert shown == {"gumball-move-x", "gumball-move-y", "gumball-rotate-z", "gumball-scale-x", "gumball-scale-y"}
    for name in ("gumball-rotate-x", "gumball-move-z", "gumball-scale-z"):
        actor = gumball.sketch.actors.get(name)                  # never made, or hidden
        assert actor is None or not actor.GetVisibility()
    box = gumball.handle_points(Handle("scale", 0))
    a, b = screen_pos(window, box[0]), screen_pos(window, box[2])   # opposite corners: a square on screen
    assert abs(abs(b.x() - a.x()) - abs(b.y() - a.y())) <= 1 and abs(b.x() - a.x()) >= 6
    window.set_view("iso")
    window.plotter.render()                                      # now every handle shows
    assert all(h.name in gumball.sketch.actors and gumball.sketch.actors[h.name].GetVisibility() for h in HANDLES)


def test_the_handles_keep_their_size_on_screen_when_the_view_zooms(window) -> None:  # type: ignore[no-untyped-def]
    _object_id, _before, centre, _length = _on(window)
    actor = window.shaping.gumball.sketch.actors["gumball-move-x"]

    def drawn_pixels() -> float:
        ends = np.array(actor.GetMapper().GetInput().GetPoints().GetData())   # what VTK draws now
        a, b = screen_pos(window, ends[0]), screen_pos(window, ends[-1])
        return float(np.hypot(b.x() - a.x(), b.y() - a.y()))

    pixels = drawn_pixels()
    window.plotter.setFocus()
    for _ in range(3):                                           # zoom in with the wheel, as a user does
        QTest.mouseMove(window.plotter, screen_pos(window, centre))
        window.plotter.renderer.GetActiveCamera().Zoom(1.5)
        window.plotter.render()
    assert abs(drawn_pixels() - pixels) <= 2.0
    start = screen_pos(window, centre + 0.7 * (np.array(actor.GetMapper().GetInput().GetPoints().GetData())[-1]
                                               - centre))
    drag(window, start, start + QPoint(30, 0))                     # the zoomed arrow still grabs
    assert window.undo.undoText().startswith("Gumball move along X")
