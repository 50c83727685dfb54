"""Each tool of the view on its own: a ToolContext on a bare plotter (no window, no dispatcher),
events made by hand. The expected positions come from the camera (the top view's parallel
projection: a pixel is ``2 * parallel scale / height`` world units) and the expected shapes from
numpy's pseudo-inverse of the constraint rows (the least change, Fowler & Bartels 1993)."""
from __future__ import annotations

from typing import Iterator

import numpy as np
import pytest

from app.interaction.add_point import AddPoint
from app.interaction.band_select import BandSelect
from app.interaction.curve_drag import CurveDrag
from app.interaction.edit_points import EditPointHandles
from app.interaction.point_drag import PointDrag
from app.interaction.point_pick import PointPick
from app.interaction.proportional_drag import ProportionalDrag
from app.interaction.rubber_band import snap_step
from app.interaction.surface_drag import SurfaceDrag
from core import BSplineCurve, BSplineSurface
from core.design.model import CurveObject, Design, SurfaceObject
from core.edit.edit_points import edit_points
from core.edit.point_on import curve_basis, surface_basis
from core.geometry.points import pad3

from .tool_bench import Bench, bench

pytestmark = pytest.mark.gui

POINTS = np.array([[0.0, 0.0], [1, 2], [3, 2.5], [4, 0.5], [6, 1], [7, 3], [8, 0]])
EPS = np.finfo(float).eps


@pytest.fixture
def cubic() -> Iterator[Bench]:
    b = bench(Design((CurveObject("c", BSplineCurve(POINTS, 3)),)))
    yield b
    b.close()


def _scale(b: Bench) -> float:
    """Positions are good to rounding of the design's size (and the pixel arithmetic on it)."""
    return 1e3 * EPS * max(1.0, float(np.abs(b.doc.object(b.doc.ids()[0]).points3d()).max()))


def _shift(b: Bench, xy: tuple[float, float], dx: float, dy: float) -> tuple[float, float]:
    return xy[0] + dx, xy[1] + dy


def test_point_drag_follows_the_cursor_by_the_camera_s_scale_and_is_one_undo_step(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    before = b.doc.object(object_id)
    p3 = before.points3d()[3]
    tool = PointDrag(b.ctx)
    start = b.pixel(p3)
    assert tool.press(b.event(start)) and tool.drag is not None and tool.drag.key == 3
    assert b.doc.selected_id == object_id and b.doc.selected_points == (3,)
    tool.move(b.event(_shift(b, start, 10, 20)))
    moved = b.doc.object(object_id).points3d()
    np.testing.assert_allclose(moved[3], p3 + np.array([10, 20, 0]) * b.world_per_pixel(), atol=_scale(b))
    np.testing.assert_array_equal(np.delete(moved, 3, 0), np.delete(before.points3d(), 3, 0))
    tool.release(b.event(_shift(b, start, 10, 20)))
    assert b.undo.count() == 1 and b.undo.text(0) == "Move point 3"
    assert (b.quality.begun, b.quality.ended) == (1, 1)
    b.undo.undo()
    assert b.doc.object(object_id) == before


def test_point_drag_cancel_ctrl_grid_and_axis_lock(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    before = b.doc.object(object_id)
    p3 = before.points3d()[3]
    tool = PointDrag(b.ctx)
    start = b.pixel(p3)
    tool.press(b.event(start))
    tool.move(b.event(_shift(b, start, 17, 23), ctrl=True))
    step = snap_step(before.points3d())
    got = b.doc.object(object_id).points3d()[3]
    np.testing.assert_allclose(got[:2] / step, np.round(got[:2] / step), atol=1e-9)
    assert not np.allclose(got, p3)
    tool.move(b.event(_shift(b, start, 30, 40), axis=0))            # X held: only x changes
    got = b.doc.object(object_id).points3d()[3]
    assert got[1] == p3[1] and abs(got[0] - p3[0] - 30 * b.world_per_pixel()) < _scale(b)
    assert tool.cancel() and b.doc.object(object_id) == before and b.undo.count() == 0
    assert not tool.cancel()                                          # nothing left to cancel


def test_shift_wheel_over_a_point_scales_its_weight(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    tool = PointDrag(b.ctx)
    at = b.pixel(b.doc.object(object_id).points3d()[2])
    assert not tool.wheel(b.event(at), 1, False)                     # no Shift: the camera's zoom
    assert tool.wheel(b.event(at, shift=True), 1, False)
    assert b.doc.object(object_id).curve.weights[2] == pytest.approx(1.1, rel=4 * EPS)
    assert b.undo.text(0).startswith("Weight of") and b.notices[-1] == "weight 1.1"


def _drag_curve(b: Bench, keep_ends: bool, t: float) -> tuple[BSplineCurve, BSplineCurve, float, np.ndarray]:
    object_id = b.doc.ids()[0]
    curve = b.doc.object(object_id).curve
    tool = CurveDrag(b.ctx)
    tool.keep_ends = keep_ends
    start = b.pixel(pad3(curve.evaluate([t])[0]))
    assert tool.press(b.event(start)) and tool.grab is not None
    grabbed = tool.grab.t
    tool.move(b.event(_shift(b, start, 0, 30)))
    tool.release(b.event(_shift(b, start, 0, 30)))
    anchor = pad3(curve.evaluate([t])[0])           # the world point under the pressed pixel
    return curve, b.doc.object(object_id).curve, grabbed, anchor + np.array([0, 30, 0]) * b.world_per_pixel()


def test_curve_drag_keeps_a_clamped_end_and_makes_the_least_change_that_does(cubic: Bench) -> None:
    before, after, t, target = _drag_curve(cubic, True, 0.1)       # the first span: P0 is in the support
    np.testing.assert_allclose(pad3(after.evaluate([t])[0]), target, atol=_scale(cubic))
    np.testing.assert_allclose(after.control_points[0], before.control_points[0], atol=_scale(cubic))
    np.testing.assert_array_equal(after.control_points[-1], before.control_points[-1])
    rows = np.vstack([curve_basis(before, [t]), np.eye(len(POINTS))[:1]])          # C(t) = target, P0 kept
    goal = np.vstack([target[:2] - before.evaluate([t])[0], np.zeros(2)])
    np.testing.assert_allclose(after.control_points - before.control_points, np.linalg.pinv(rows) @ goal,
                               atol=_scale(cubic))


def test_curve_drag_without_keep_ends_moves_the_end_by_the_single_row_least_change(cubic: Bench) -> None:
    before, after, t, target = _drag_curve(cubic, False, 0.1)
    row = curve_basis(before, [t])
    expected = np.linalg.pinv(row) @ (target[None, :2] - before.evaluate([t]))
    np.testing.assert_allclose(after.control_points - before.control_points, expected, atol=_scale(cubic))
    assert np.linalg.norm(after.control_points[0] - before.control_points[0]) > 1e-3


def test_surface_drag_keeps_the_corners_of_a_patch() -> None:
    xs = np.linspace(0.0, 4.0, 3)
    net = np.array([[[x, y, 0.0] for y in xs] for x in xs])
    b = bench(Design((SurfaceObject("s", BSplineSurface(net, (2, 2))),)))
    try:
        object_id = b.doc.ids()[0]
        before = b.doc.object(object_id).surface
        tool = SurfaceDrag(b.ctx)
        assert not tool.press(b.event(b.pixel(before.evaluate([0.3], [0.6])[0, 0])))   # off: the camera's
        tool.enabled = True
        start = b.pixel(before.evaluate([0.3], [0.6])[0, 0])
        assert tool.press(b.event(start)) and tool.grab is not None
        u, v = tool.grab.params
        tool.move(b.event(_shift(b, start, 25, -15)))
        tool.release(b.event(_shift(b, start, 25, -15)))
        after = b.doc.object(object_id).surface
        target = before.evaluate([u], [v])[0, 0] + np.array([25, -15, 0]) * b.world_per_pixel()
        np.testing.assert_allclose(after.evaluate([u], [v])[0, 0], target, atol=_scale(b))
        corners = [(a, c) for a in (0.0, 1.0) for c in (0.0, 1.0)]
        for a, c in corners:
            np.testing.assert_allclose(after.evaluate([a], [c]), before.evaluate([a], [c]), atol=_scale(b))
        rows = np.array([surface_basis(before, a, c).ravel() for a, c in [(u, v), *corners]])
        goal = np.vstack([target - before.evaluate([u], [v])[0, 0], np.zeros((4, 3))])
        np.testing.assert_allclose(after.control_net - before.control_net,
                                   (np.linalg.pinv(rows) @ goal).reshape(net.shape), atol=_scale(b))
        assert b.undo.text(0).startswith("Drag surface at u")
    finally:
        b.close()


def test_point_pick_takes_the_asked_clicks_then_hands_them_over(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    curve = b.doc.object(object_id).curve
    tool = PointPick(b.ctx)
    got: list = []
    assert not tool.press(b.event(b.pixel(pad3(POINTS[3]))))         # not waiting: not the tool's
    tool.start(2, got.extend, lambda n: f"click {n}")
    assert tool.press(b.event(b.pixel(pad3(POINTS[3])))) and b.notices[-1] == "click 1"
    assert tool.press(b.event(b.pixel(pad3(curve.evaluate([0.55])[0])))) and not tool.waiting
    assert [p.kind for p in got] == ["control point", "curve"]
    np.testing.assert_array_equal(got[0].point, pad3(POINTS[3]))
    assert got[1].param is not None and abs(got[1].param[0] - 0.55) < 0.02
    tool.start(1, got.extend, lambda n: "again")
    assert tool.cancel() and not tool.waiting and b.notices[-1] == "Picking cancelled"


def test_ctrl_click_inserts_on_the_polygon_or_appends(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    tool = AddPoint(b.ctx)
    middle = b.pixel(pad3(0.5 * (POINTS[1] + POINTS[2])))
    assert not tool.press(b.event(middle))                            # no Ctrl
    assert tool.press(b.event(middle, ctrl=True))
    pts = b.doc.object(object_id).curve.control_points
    assert len(pts) == 8 and b.undo.text(0) == "Insert point" and b.doc.selected_points == (2,)
    np.testing.assert_allclose(pts[2], 0.5 * (POINTS[1] + POINTS[2]), atol=0.05)
    tool.press(b.event(b.pixel(pad3(np.array([9.0, 3.0]))), ctrl=True))
    assert len(b.doc.object(object_id).curve.control_points) == 9 and b.undo.text(1) == "Append point"


def test_a_click_on_empty_space_deselects_points_then_objects_and_says_so(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    tool = BandSelect(b.ctx, lambda: {})
    empty = b.pixel(np.array([4.0, 3.5, 0.0]))
    b.doc.select_points(object_id, (1, 2))
    assert tool.click(b.event(empty))
    assert b.doc.selected_ids == (object_id,) and b.doc.selected_points == ()
    assert b.notices[-1].startswith("2 points deselected")
    tool.click(b.event(empty))
    assert b.doc.selected_ids == () and b.doc.selected_id is None and b.notices[-1].startswith("Nothing selected")
    tool.click(b.event(b.pixel(pad3(BSplineCurve(POINTS, 3).evaluate([0.3])[0]))))
    assert b.doc.selected_ids == (object_id,)
    assert not tool.press(b.event(empty))                             # no Shift: no rubber band


def test_edit_point_drag_puts_the_curve_through_the_cursor_at_the_greville_abscissa(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    tool = EditPointHandles(b.ctx)
    params, points = edit_points(b.doc.object(object_id).curve)
    assert not tool.press(b.event(b.pixel(pad3(points[2]))))         # the mode is off
    tool.set_enabled(True)
    start = b.pixel(pad3(points[2]))
    assert tool.press(b.event(start))
    tool.move(b.event(_shift(b, start, -12, 18)))
    tool.release(b.event(_shift(b, start, -12, 18)))
    after = b.doc.object(object_id).curve
    target = pad3(points[2]) + np.array([-12, 18, 0]) * b.world_per_pixel()
    np.testing.assert_allclose(pad3(after.evaluate([params[2]])[0]), target, atol=_scale(b))
    for k in (0, 1, 3, 4, 5, 6):                                      # the other edit points stay
        np.testing.assert_allclose(after.evaluate([params[k]])[0], points[k], atol=_scale(b))
    assert b.undo.text(0) == "Move edit point 2"


def test_proportional_drag_carries_the_neighbours_and_the_wheel_redoes_the_step(cubic: Bench) -> None:
    b, object_id = cubic, cubic.doc.ids()[0]
    before = b.doc.object(object_id).points3d()
    tool = ProportionalDrag(b.ctx)
    tool.enabled, tool.kind, tool.radius = True, "linear", 2.5
    start = b.pixel(before[3])
    assert tool.press(b.event(start))
    tool.move(b.event(_shift(b, start, 0, 40)))
    delta = b.doc.object(object_id).points3d()[3] - before[3]
    factors = np.clip(1.0 - np.linalg.norm(before - before[3], axis=1) / 2.5, 0.0, 1.0)
    np.testing.assert_allclose(b.doc.object(object_id).points3d() - before, factors[:, None] * delta,
                               atol=_scale(b))
    assert tool.wheel(b.event(start), 1, True) and tool.radius == pytest.approx(2.5 * 1.15, rel=4 * EPS)
    factors = np.clip(1.0 - np.linalg.norm(before - before[3], axis=1) / tool.radius, 0.0, 1.0)
    np.testing.assert_allclose(b.doc.object(object_id).points3d() - before, factors[:, None] * delta,
                               atol=_scale(b))
    tool.release(b.event(_shift(b, start, 0, 40)))
    assert b.undo.count() == 1 and not tool.sketch.actors["proportional-radius"].GetVisibility()
