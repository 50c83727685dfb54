"""The rendered 3-D view shows the scene's colours, whatever the user does.

A double click on the view used to let pyvista's chart toggling put its own default interactor
style back; VTK's one-key bindings then came alive, and "3" switched the render window to
red-blue stereo: a magenta view. Every check drives the editor through its user path (keys,
mouse and actions on the interactor widget) and then looks at the pixels the view renders.
"""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtGui import QColor
from PyQt6.QtTest import QTest

from app.scene import style
from tests.app.conftest import drag, save_grab, screen_pos

# keys VTK's default interactor style binds: stereo, wireframe, surface, joystick, trackball,
# exit, user, pick, reset camera
VTK_KEYS = "3wsjteupr"


def _rgb(name: str) -> np.ndarray:
    colour = QColor(name)
    return np.array([colour.red(), colour.green(), colour.blue()], dtype=float)


def view_pixels(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The view as rendered now, (h, w, 3) floats."""
    window.plotter.render()
    return np.asarray(window.plotter.screenshot(None, return_img=True), dtype=float)[..., :3]


def background_share(pixels: np.ndarray) -> float:
    """Share of pixels on the background's vertical gradient (within a few levels)."""
    bottom, top = _rgb(style.BACKGROUND), _rgb(style.BACKGROUND_TOP)
    span = top - bottom
    t = np.clip(((pixels - bottom) @ span) / (span @ span), 0.0, 1.0)
    distance = np.linalg.norm(pixels - (bottom + t[..., None] * span), axis=-1)
    return float(np.mean(distance < 12.0))


def dominant_colour(pixels: np.ndarray) -> np.ndarray:
    """The most frequent colour, quantised to 16 levels a channel (the centre of its bin)."""
    bins = (pixels // 16).astype(int).reshape(-1, 3)
    codes, counts = np.unique(bins[:, 0] * 256 + bins[:, 1] * 16 + bins[:, 2], return_counts=True)
    code = int(codes[np.argmax(counts)])
    return np.array([code // 256, (code // 16) % 16, code % 16], dtype=float) * 16 + 8


def assert_scene_colours(window, after: str) -> None:  # type: ignore[no-untyped-def]
    pixels = view_pixels(window)
    share = background_share(pixels)
    if share < 0.5:
        save_grab(window, f"view-colours-{after}")
    assert share >= 0.5, (f"after {after}: only {share:.0%} of the view is background; the dominant "
                          f"colour is {dominant_colour(pixels)}, which the scene does not contain")


def double_click(window, button: Qt.MouseButton = Qt.MouseButton.LeftButton,  # type: ignore[no-untyped-def]
                 at: tuple[int, int] = (25, 25)) -> None:
    """What a real double click delivers: press, release, double-click, release (QTest's
    mouseClick gives the first two; PyQt6 6.12's mouseDClick only the double-click, so the last
    release is sent here: without it the view stayed in its cheap interactive frames, and the
    pixels compared depended on how slow a frame happened to be)."""
    QTest.mouseClick(window.plotter, button, Qt.KeyboardModifier.NoModifier, QPoint(*at))
    QTest.mouseDClick(window.plotter, button, Qt.KeyboardModifier.NoModifier, QPoint(*at))
    QTest.mouseRelease(window.plotter, button, Qt.KeyboardModifier.NoModifier, QPoint(*at))
    for _ in range(100):                    # the level of detail is back to full quality (a timer)
        if window.dragger.quality.full:
            break
        QTest.qWait(10)


def type_on_view(window, keys: str) -> None:  # type: ignore[no-untyped-def]
    window.plotter.setFocus()
    for key in keys:
        QTest.keyClick(window.plotter, key)
        window.plotter.render()


def test_the_view_starts_in_the_scene_s_colours(window) -> None:  # type: ignore[no-untyped-def]
    pixels = view_pixels(window)
    assert background_share(pixels) >= 0.5
    np.testing.assert_allclose(dominant_colour(pixels), _rgb(style.BACKGROUND), atol=16)


def test_the_colour_check_sees_a_magenta_view(window) -> None:  # type: ignore[no-untyped-def]
    """The check itself: the stereo mode a double click once turned on is caught."""
    window.plotter.render_window.SetStereoRender(True)
    try:
        assert background_share(view_pixels(window)) < 0.5
    finally:
        window.plotter.render_window.SetStereoRender(False)


def test_vtk_keys_after_a_double_click_leave_the_view_in_the_scene_s_colours(window) -> None:  # type: ignore[no-untyped-def]
    double_click(window)
    before, camera = view_pixels(window), window.plotter.camera_position
    for key in VTK_KEYS:
        type_on_view(window, key)
        assert_scene_colours(window, f"double-click-then-{key}")
    assert window.plotter.camera_position == camera
    np.testing.assert_array_equal(view_pixels(window), before)      # no wireframe, no stereo: nothing


def test_a_double_click_keeps_point_dragging(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    double_click(window)
    before = window.doc.object(object_id).curve.control_points[3].copy()
    start = screen_pos(window, before)
    drag(window, start, start + QPoint(0, -60))
    after = window.doc.object(object_id).curve.control_points[3]
    assert after[1] - before[1] > 0.3
    assert window.undo.undoText() == "Move point 3"


@pytest.mark.parametrize("gesture", ["view shortcuts", "2-D mode and grid", "right and double clicks",
                                     "resize"])
def test_view_actions_mixed_with_vtk_keys_keep_the_scene_s_colours(window, gesture: str) -> None:  # type: ignore[no-untyped-def]
    w = window.plotter
    steps = {
        "view shortcuts": [lambda k=k: QTest.keyClick(w, k, Qt.KeyboardModifier.ControlModifier)  # type: ignore[misc]
                           for k in "1234"] + [lambda: QTest.keyClick(w, "f")],
        "2-D mode and grid": [window.table.action("view.two_d").trigger, window.table.action("view.grid").trigger,
                              window.table.action("view.two_d").trigger, window.table.action("view.grid").trigger],
        "right and double clicks": [
            lambda: QTest.mouseClick(w, Qt.MouseButton.RightButton, Qt.KeyboardModifier.NoModifier, QPoint(30, 40)),
            lambda: double_click(window),
            lambda: double_click(window, Qt.MouseButton.RightButton, (40, 30))],
        "resize": [lambda: window.resize(900, 600), lambda: window.resize(1280, 860),
                   window.docks[2].toggleViewAction().trigger, window.docks[2].toggleViewAction().trigger],
    }[gesture]
    for i, step in enumerate(steps):
        step()
        QTest.qWait(20)
        type_on_view(window, "3")
        assert_scene_colours(window, f"{gesture}-{i}")
        type_on_view(window, "3")
        assert_scene_colours(window, f"{gesture}-{i}-again")
