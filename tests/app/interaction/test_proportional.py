"""Proportional editing in the window: Edit › Proportional Editing on, a dragged
control point carries its neighbours by the falloff of their distance over the radius, the
wheel while dragging changes the radius (a circle shows it), X symmetry moves the mirrored point
by the mirrored drag; knots, degree and weights stay; one undo step per drag."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QPoint, QPointF, Qt
from PyQt6.QtGui import QWheelEvent
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from core.design.io import load_design
from tests.app.conftest import EXAMPLES, drag, notice, screen_pos


def _wheel(window, pos: QPoint, modifier=Qt.KeyboardModifier.NoModifier, buttons=Qt.MouseButton.NoButton) -> None:  # type: ignore[no-untyped-def]
    event = QWheelEvent(QPointF(pos), QPointF(window.plotter.mapToGlobal(pos)), QPoint(0, 0), QPoint(0, 120),
                        buttons, modifier, Qt.ScrollPhase.NoScrollPhase, False)
    QApplication.sendEvent(window.plotter, event)


def _expected_linear(points: np.ndarray, k: int, radius: float) -> np.ndarray:
    """Blender's linear falloff by hand: 1 - d / r inside the radius, 0 outside."""
    d = np.linalg.norm(points - points[k], axis=1)
    return np.clip(1.0 - d / radius, 0.0, None)


def _turn_on(window, falloff: str) -> None:  # type: ignore[no-untyped-def]
    action = window.table.action("edit.proportional")
    assert action.isCheckable() and not action.isChecked()
    action.trigger()
    assert action.isChecked() and window.dragger.proportional.enabled
    assert "Proportional editing on" in notice(window)
    window.table.action(f"edit.proportional.{falloff}").trigger()
    assert window.table.action(f"edit.proportional.{falloff}").isChecked()
    assert window.dragger.proportional.kind == falloff


def test_a_drag_carries_the_neighbours_by_the_linear_falloff_and_the_wheel_changes_the_radius(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id)
    pts = before.points3d()
    _turn_on(window, "linear")
    start = screen_pos(window, pts[3])
    end = start + QPoint(0, -40)
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 5):
        QTest.mouseMove(window.plotter, start + (end - start) * (k / 4))
    tool = window.dragger.proportional
    first = tool.radius
    assert first is not None and first > 0
    moved = window.doc.object(object_id).points3d()
    delta = moved[3] - pts[3]
    assert np.linalg.norm(delta) > 0.1
    np.testing.assert_allclose(moved - pts, _expected_linear(pts, 3, first)[:, None] * delta, atol=1e-12)
    # the circle: around the dragged point, of the radius
    circle = window.dragger.proportional.sketch.actors["proportional-radius"]
    ring = np.asarray(circle.GetMapper().GetInput().points)
    assert circle.GetVisibility()
    np.testing.assert_allclose(np.linalg.norm(ring - moved[3], axis=1), first, rtol=1e-9)
    # three wheel steps with the button down grow the radius; the neighbours follow at once
    for _ in range(3):
        _wheel(window, end, buttons=Qt.MouseButton.LeftButton)
    assert np.isclose(tool.radius, first * 1.15 ** 3, rtol=1e-12)
    grown = window.doc.object(object_id).points3d()
    delta = grown[3] - pts[3]
    factors = _expected_linear(pts, 3, tool.radius)
    assert np.count_nonzero(factors) > np.count_nonzero(_expected_linear(pts, 3, first))   # more points move
    np.testing.assert_allclose(grown - pts, factors[:, None] * delta, atol=1e-12)
    ring = np.asarray(circle.GetMapper().GetInput().points)
    np.testing.assert_allclose(np.linalg.norm(ring - grown[3], axis=1), tool.radius, rtol=1e-9)
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, end)
    assert not circle.GetVisibility()
    after = window.doc.object(object_id).curve
    np.testing.assert_array_equal(after.knots, before.curve.knots)
    np.testing.assert_array_equal(after.weights, before.curve.weights)
    assert after.degree == before.curve.degree
    assert window.undo.count() == 1                       # one step for the whole drag
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_alt_wheel_changes_the_radius_and_the_smooth_falloff_is_used(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    pts = window.doc.object(object_id).points3d()
    _turn_on(window, "smooth")
    tool = window.dragger.proportional
    tool.radius = 2.5                        # a radius set before (the first drag sizes it otherwise)
    _wheel(window, screen_pos(window, pts[0]), Qt.KeyboardModifier.AltModifier)
    assert np.isclose(tool.radius, 2.5 * 1.15)
    assert "Proportional radius" in notice(window)
    drag(window, screen_pos(window, pts[2]), screen_pos(window, pts[2]) + QPoint(0, 30))
    moved = window.doc.object(object_id).points3d()
    delta = moved[2] - pts[2]
    s = np.clip(1.0 - np.linalg.norm(pts - pts[2], axis=1) / tool.radius, 0.0, 1.0)
    np.testing.assert_allclose(moved - pts, (3 * s**2 - 2 * s**3)[:, None] * delta, atol=1e-12)


def test_off_a_drag_moves_only_the_point(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    pts = window.doc.object(object_id).points3d()
    drag(window, screen_pos(window, pts[3]), screen_pos(window, pts[3]) + QPoint(0, 30))
    moved = window.doc.object(object_id).points3d()
    assert np.linalg.norm(moved[3] - pts[3]) > 0.1
    np.testing.assert_array_equal(np.delete(moved, 3, axis=0), np.delete(pts, 3, axis=0))


def test_x_symmetry_moves_the_mirrored_point_by_the_mirrored_drag(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    data = json.loads((EXAMPLES / "seven-point-cubic.json").read_text())
    for p in data["objects"][0]["control_points"]:
        p[0] -= 3.0                                       # symmetric about x = 0
    path = tmp_path / "symmetric.json"
    path.write_text(json.dumps(data))
    window.load_design(load_design(path))
    window.set_view("top")
    window.plotter.render()
    object_id = window.doc.ids()[0]
    pts = window.doc.object(object_id).points3d()
    _turn_on(window, "constant")
    window.table.action("edit.proportional.symmetry_x").trigger()
    window.dragger.proportional.radius = 0.5              # only the dragged point and its mirror
    drag(window, screen_pos(window, pts[1]), screen_pos(window, pts[1]) + QPoint(20, -30))
    moved = window.doc.object(object_id).points3d()
    delta = moved[1] - pts[1]
    assert abs(delta[0]) > 0.05 and abs(delta[1]) > 0.05
    np.testing.assert_allclose(moved[5] - pts[5], delta * np.array([-1.0, 1.0, 1.0]), atol=1e-12)
    still = [0, 2, 3, 4, 6]
    np.testing.assert_array_equal(moved[still], pts[still])
    assert window.undo.count() == 1
