"""Edit › Keep Ends When Dragging, through the mouse on the view: dragging a curve
by a point near its clamped end used to move the end ((0, 0) -> (-0.001, 0.300)), dragging a
surface by a point near a corner moved the corner off the curve it was lofted from. With the
option (on by default) the end and the corners stay; off, the old least change moves them."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint

from core.design.io import load_design
from tests.app.conftest import EXAMPLES, drag, notice, screen_pos

pytestmark = pytest.mark.gui
EPS = np.finfo(float).eps


def _tolerance(points: np.ndarray) -> float:
    return 1e3 * EPS * max(1.0, float(np.abs(points).max()))


def test_a_curve_dragged_near_its_clamped_end_keeps_the_end_unless_asked(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id).curve
    assert window.table.action("edit.keep_ends").isChecked()
    start = screen_pos(window, before.evaluate([0.08])[0])          # the first span: P0 supports it
    drag(window, start, start + QPoint(15, -40))
    after = window.doc.object(object_id).curve
    assert window.undo.undoText().startswith("Drag curve")
    assert np.linalg.norm(after.control_points - before.control_points) > 0.05     # the curve moved
    tolerance = _tolerance(before.control_points)
    np.testing.assert_allclose(after.control_points[0], before.control_points[0], atol=tolerance)
    np.testing.assert_allclose(after.evaluate([0.0]), before.evaluate([0.0]), atol=tolerance)
    window.undo.undo()
    window.table.action("edit.keep_ends").trigger()
    assert not window.table.action("edit.keep_ends").isChecked() and "Keep ends off" in notice(window)
    drag(window, start, start + QPoint(15, -40))
    moved = window.doc.object(object_id).curve
    assert np.linalg.norm(moved.control_points[0] - before.control_points[0]) > 1e-2   # the m1 symptom


def test_a_surface_dragged_near_a_corner_keeps_its_corners(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    window.set_view("iso")
    window.plotter.render()
    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id).surface
    (u0, u1), (v0, v1) = before.domain
    window.table.action("surface.drag_point").trigger()
    start = screen_pos(window, before.evaluate([u0 + 0.15 * (u1 - u0)], [v0 + 0.2 * (v1 - v0)])[0, 0])
    drag(window, start, start + QPoint(20, -35))
    after = window.doc.object(object_id).surface
    assert window.undo.undoText().startswith("Drag surface")
    assert np.linalg.norm(after.control_net - before.control_net) > 0.05
    for u in (u0, u1):
        for v in (v0, v1):
            np.testing.assert_allclose(after.evaluate([u], [v]), before.evaluate([u], [v]),
                                       atol=_tolerance(before.control_net))
