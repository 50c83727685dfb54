"""View › Measure through the user's path: pick control points in the view (click, Shift+click),
trigger the action, read the status line; values against independent formulas."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from scipy.integrate import quad

from .conftest import screen_pos, notice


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
