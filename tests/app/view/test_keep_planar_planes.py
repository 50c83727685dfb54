"""Keep Planar remembers the plane of the curve it last dragged (fitting a plane to every
control point at each drag step was 40 % of a 1000-point drag): a drag of another planar curve,
in another plane, must stay in that curve's own plane, never the remembered one."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint

from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve
from tests.app.conftest import drag, screen_pos

# two planar curves: x + 2y + 4z = 4 and z = 1 + x / 2 (neither faces the iso camera)
TILTED = np.array([[4, 0, 0], [0, 2, 0], [0, 0, 1], [1, 1, 0.25], [2, 0, 0.5]])
SLOPE = np.array([[-3, -3, -0.5], [-2, -1, 0.0], [-1, -3, 0.5], [0, -2, 1.0]])


def test_each_curve_is_dragged_in_its_own_plane(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design((CurveObject("tilted", BSplineCurve(TILTED, 3)),
                               CurveObject("slope", BSplineCurve(SLOPE, 3)))))
    window.set_view("iso")
    window.plotter.render()
    tilted, slope = window.doc.ids()
    for _ in range(2):                   # tilted, slope, tilted, slope: the remembered plane alternates
        start = screen_pos(window, window.doc.object(tilted).curve.control_points[3])
        drag(window, start, start + QPoint(25, -30))
        moved = window.doc.object(tilted).curve.control_points
        np.testing.assert_allclose(moved @ [1.0, 2.0, 4.0], 4.0, atol=1e-12)
        start = screen_pos(window, window.doc.object(slope).curve.control_points[1])
        drag(window, start, start + QPoint(-20, 25))
        moved = window.doc.object(slope).curve.control_points
        np.testing.assert_allclose(moved[:, 2] - moved[:, 0] / 2, 1.0, atol=1e-12)
    assert np.abs(window.doc.object(tilted).curve.control_points - TILTED).max() > 0.05
    assert np.abs(window.doc.object(slope).curve.control_points - SLOPE).max() > 0.05
