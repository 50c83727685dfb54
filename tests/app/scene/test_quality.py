"""Level of detail: cheap frames (no FXAA) while a control point is dragged or the camera moves,
full quality and one more frame after the release. Nothing is timed: the restore timer is waited
for, however long the machine takes."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from tests.app.conftest import screen_pos


def _frames(window) -> list[bool]:  # type: ignore[no-untyped-def]
    """FXAA state of every frame drawn from now on (appended by a render-window observer)."""
    frames: list[bool] = []
    renderer = window.plotter.renderer
    window.plotter.ren_win.AddObserver("EndEvent", lambda *_: frames.append(bool(renderer.GetUseFXAA())))
    return frames


def test_drag_draws_cheap_frames_then_full_quality_after_release(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    quality, renderer, widget = window.dragger.quality, window.plotter.renderer, window.plotter
    assert renderer.GetUseFXAA() and quality.full
    frames = _frames(window)
    start = screen_pos(window, window.doc.object(window.doc.ids()[0]).curve.control_points[3])
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    assert window.dragger.drag is not None                          # the press picked point 3
    for k in range(1, 6):
        QTest.mouseMove(widget, start + QPoint(0, -8 * k))
        window.plotter.render()
    assert not renderer.GetUseFXAA() and not quality.full
    assert frames and not any(frames)                               # every drag frame was cheap
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start + QPoint(0, -40))
    assert window.undo.count() == 1
    # a drag's end restores full quality at once (its last frame is the still one): no timer
    assert renderer.GetUseFXAA() and quality.full
    cheap = len(frames)
    qtbot.waitUntil(lambda: len(frames) > cheap, timeout=5000)
    assert frames[cheap:] == [True]                                 # one still frame, at full quality


def test_camera_rotation_draws_cheap_frames(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    renderer, widget = window.plotter.renderer, window.plotter
    camera_before = window.plotter.camera_position
    empty = QPoint(8, 8)                                            # a corner: no control point there
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, empty)
    assert window.dragger.drag is None
    for k in range(1, 6):
        QTest.mouseMove(widget, empty + QPoint(10 * k, 6 * k))
    assert not renderer.GetUseFXAA()
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, empty + QPoint(50, 30))
    assert window.plotter.camera_position != camera_before          # it really was a rotation
    qtbot.waitUntil(lambda: renderer.GetUseFXAA(), timeout=5000)


def test_full_quality_can_be_kept_during_interaction(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    quality = window.dragger.quality
    quality.keep_full = True
    quality.begin_interaction()
    assert window.plotter.renderer.GetUseFXAA() and quality.full
    quality.end_interaction()
    qtbot.waitUntil(lambda: not quality.interacting, timeout=5000)
    assert window.plotter.renderer.GetUseFXAA()


def test_anti_aliasing_asked_for_during_an_interaction_comes_with_the_still_frame(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """The editor's first frame goes without FXAA and asks for it after (set_fxaa): a button
    already down then must not lose it, nor have it in the cheap frames."""
    quality, renderer = window.dragger.quality, window.plotter.renderer
    quality.set_fxaa(False)
    assert not renderer.GetUseFXAA()
    quality.begin_interaction()
    quality.set_fxaa(True)
    assert not renderer.GetUseFXAA()                                # the cheap frames stay cheap
    quality.end_interaction(at_once=True)
    assert renderer.GetUseFXAA()


def test_user_without_anti_aliasing_keeps_it_off(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    quality, renderer = window.dragger.quality, window.plotter.renderer
    renderer.SetUseFXAA(False)
    quality.begin_interaction()
    quality.end_interaction()
    qtbot.waitUntil(lambda: not quality.interacting, timeout=5000)
    assert not renderer.GetUseFXAA()                                # restored to what it was, not forced on


def test_slow_frames_also_thin_lines_and_flatten_points_until_release(window, qtbot, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import app.scene.quality as quality_module

    monkeypatch.setattr(quality_module, "THIN_FRAME_SECONDS", 0.0)     # every frame counts as slow
    view = window.scene.views[window.doc.ids()[0]]
    curve, points = view.actors["curve"].GetProperty(), view.actors["points"].GetProperty()
    width = curve.GetLineWidth()
    assert width > 1 and points.GetRenderPointsAsSpheres()
    widget = window.plotter
    start = screen_pos(window, window.doc.object(window.doc.ids()[0]).curve.control_points[3])
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 4):
        QTest.mouseMove(widget, start + QPoint(0, -8 * k))
        window.plotter.render()
    assert window.dragger.quality.thin
    assert curve.GetLineWidth() == 1 and not points.GetRenderPointsAsSpheres()
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start + QPoint(0, -24))
    qtbot.waitUntil(lambda: not window.dragger.quality.interacting, timeout=5000)
    assert curve.GetLineWidth() == width and points.GetRenderPointsAsSpheres()


def test_fast_frames_keep_lines_and_spheres(window, qtbot, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import app.scene.quality as quality_module

    monkeypatch.setattr(quality_module, "THIN_FRAME_SECONDS", 1e9)
    quality = window.dragger.quality
    quality.begin_interaction()
    window.plotter.render()
    assert not quality.thin and window.scene.views[window.doc.ids()[0]].actors["curve"].GetProperty().GetLineWidth() > 1
    quality.end_interaction()
    qtbot.waitUntil(lambda: not quality.interacting, timeout=5000)


def test_drag_frames_blend_translucency_in_order_and_the_still_frame_is_order_independent(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """VTK's order-independent translucency adds full-window passes (8-9 ms a frame
    with the rational view's cone); a drag's frames blend translucent meshes in their drawing
    order, and the still frame after it is order-independent again. The translucent hull is
    drawn in both (its pixels differ from a frame without it)."""
    from tests.app.scene.test_scene_pixels import shown_without

    renderer, widget = window.plotter.renderer, window.plotter
    window.table.action("view.strong_hull").trigger()
    hull = window.overlay_ui.overlays.strong_hull
    assert hull.actors and renderer.GetUseOIT()
    kinds = []
    window.plotter.ren_win.AddObserver("EndEvent", lambda *_: kinds.append(bool(renderer.GetUseOIT())))
    start = screen_pos(window, window.doc.object(window.doc.ids()[0]).curve.control_points[3])
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 4):
        QTest.mouseMove(widget, start + QPoint(0, -6 * k))
        window.plotter.render()
    assert kinds and not any(kinds)
    with_hull, without = shown_without(window, hull.actors.values())
    assert (np.abs(with_hull.astype(int) - without).max(axis=-1) > 10).sum() > 500     # drawn while dragging
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start + QPoint(0, -18))
    assert renderer.GetUseOIT()
    count = len(kinds)
    qtbot.waitUntil(lambda: len(kinds) > count, timeout=5000)
    assert kinds[-1] is True
