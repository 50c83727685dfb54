"""View › Measure through the user's path: pick control points in the view (click, Shift+click),
trigger the action, read the status line; values against independent formulas."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from scipy.integrate import quad

from core.geometry.points import pad3
from tests.app.conftest import notice, screen_pos


def _pick(window, object_id: int, keys: list[int]) -> None:  # type: ignore[no-untyped-def]
    pts = window.doc.object(object_id).points3d()
    for n, k in enumerate(keys):
        modifier = Qt.KeyboardModifier.ShiftModifier if n else Qt.KeyboardModifier.NoModifier
        QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, modifier, screen_pos(window, pts[k]))
    assert tuple(window.doc.selected_points) == tuple(keys)


def test_distance_and_angle_of_picked_points(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    pts = window.doc.object(object_id).points3d()
    _pick(window, object_id, [1, 4])
    window.table.action("view.measure.distance").trigger()
    assert window.view_control.measure.last == np.sqrt(np.sum((pts[4] - pts[1]) ** 2))
    assert notice(window).startswith("Distance")
    _pick(window, object_id, [0, 1, 2])
    window.table.action("view.measure.angle").trigger()
    a, b = pts[0] - pts[1], pts[2] - pts[1]
    expected = np.degrees(np.arccos(a @ b / np.linalg.norm(a) / np.linalg.norm(b)))
    assert abs(window.view_control.measure.last - expected) < 1e-10


def test_curve_length_against_quadrature(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    window.table.action("view.measure.length").trigger()
    curve = window.doc.object(object_id).curve
    lo, hi = curve.domain
    knots = np.unique(curve.knots)
    speed = lambda t: float(np.linalg.norm(curve.derivatives([t], 1)[1, 0]))  # noqa: E731
    expected = sum(quad(speed, a, b, epsabs=1e-13, epsrel=1e-13)[0] for a, b in zip(knots[:-1], knots[1:]) if b > a)
    assert abs(window.view_control.measure.last - expected) < 1e-9 * expected
    assert "Length" in notice(window)


def _click(window, world: np.ndarray) -> None:  # type: ignore[no-untyped-def]
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     screen_pos(window, world))


def test_distance_by_two_clicks_on_a_curve_and_on_the_plane(window) -> None:  # type: ignore[no-untyped-def]
    """No points selected: Distance waits for two clicks, the first on the curve (between control
    points), the second on empty space (the XY plane); the picks are marked in the view."""
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    curve = window.doc.object(object_id).curve
    lo, hi = curve.domain
    on_curve = pad3(curve.evaluate([lo + 0.43 * (hi - lo)])[0])
    window.table.action("view.measure.distance").trigger()
    assert "click the first point" in notice(window)
    _click(window, on_curve)
    assert "click the second point" in notice(window)
    empty = np.array([2.5, -2.0, 0.0])
    _click(window, empty)
    picks = window.dragger.point_pick.picks
    assert [p.kind for p in picks] == ["curve", "plane"]
    a, b = picks[0].point, picks[1].point
    assert np.linalg.norm(a - on_curve) < 0.03 and np.linalg.norm(b - empty) < 0.03   # within a pixel
    np.testing.assert_allclose(a, pad3(curve.evaluate([picks[0].param[0]])[0]), atol=1e-12)
    assert window.view_control.measure.last == np.linalg.norm(b - a)
    assert notice(window).startswith("Distance") and "from curve to the plane" in notice(window)
    marks = window.dragger.point_pick.sketch.actors["pick-marks"]
    assert marks.GetVisibility() and marks.GetMapper().GetInput().GetNumberOfPoints() == 2
    assert window.undo.count() == 0 and window.doc.object(object_id).curve == curve   # nothing moved


def test_curve_piece_length_between_two_clicks_against_quadrature(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    curve = window.doc.object(object_id).curve
    lo, hi = curve.domain
    window.table.action("view.measure.piece").trigger()
    for share in (0.62, 0.18):                                   # in either order
        _click(window, pad3(curve.evaluate([lo + share * (hi - lo)])[0]))
    t0, t1 = sorted(p.param[0] for p in window.dragger.point_pick.picks)
    speed = lambda t: float(np.linalg.norm(curve.derivatives([t], 1)[1, 0]))  # noqa: E731
    knots = np.unique(curve.knots)
    cuts = np.concatenate([[t0], knots[(knots > t0) & (knots < t1)], [t1]])
    expected = sum(quad(speed, a, b, epsabs=1e-13, epsrel=1e-13)[0] for a, b in zip(cuts[:-1], cuts[1:]))
    assert abs(window.view_control.measure.last - expected) < 1e-9 * expected
    assert f"{t0:.4g}" in notice(window)


def test_escape_cancels_a_pick_and_the_next_press_turns_the_camera(window) -> None:  # type: ignore[no-untyped-def]
    window.table.action("view.measure.angle").trigger()
    _click(window, np.array([1.0, 1.0, 0.0]))
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    assert not window.dragger.point_pick.waiting and "cancelled" in notice(window)
    window.view_control.measure.last = None
    _click(window, np.array([1.0, 1.0, 0.0]))
    assert window.view_control.measure.last is None and not window.dragger.point_pick.picks
