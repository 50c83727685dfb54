"""The rational view of a curve whose weights are all 1 (drawn without evaluating the
curve twice) and of one whose weights are all equal but not 1 (still rational in its view:
C^w = w (C, 1)), both against scipy's B-spline of the homogeneous points."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve


@pytest.mark.parametrize("weight", [1.0, 2.5])
def test_rational_view_of_equal_weights(window, weight: float) -> None:  # type: ignore[no-untyped-def]
    pts = np.array([[0, 0], [1, 2], [3, 3], [4, 0], [6, 1], [7, 3.0]])
    curve = BSplineCurve(pts, 3, weights=np.full(len(pts), weight))
    window.load_design(Design((CurveObject("plain", curve),)))
    window.doc.select(window.doc.ids()[0])
    window.table.action("view.rational_view").trigger()
    view = window.overlay_ui.overlays.rational_view
    assert view.actors
    w = curve.wrapped_weights
    oracle = BSpline(curve.knots, np.column_stack([curve.wrapped_control_points[:, :2] * w[:, None], w]),
                     curve.degree)(view.params)
    np.testing.assert_allclose(np.asarray(view.meshes["lifted"].points), oracle, atol=1e-12)
    image = np.asarray(view.meshes["image"].points)
    np.testing.assert_allclose(image[:, :2], BSpline(curve.knots, pts, 3)(view.params), atol=1e-12)
    np.testing.assert_array_equal(image[:, 2], 1.0)
    cone = np.asarray(view.meshes["cone"].points)[1:]
    np.testing.assert_allclose(cone[:, :2] / cone[:, 2:], image[:, :2], atol=1e-12)      # rays through both
    assert np.all(np.linalg.norm(cone, axis=1) >= np.linalg.norm(oracle, axis=1) - 1e-12)


def test_a_drag_updates_the_rational_view_locally_and_exactly(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """Dragging a point of a rational curve with the rational view on: the view's samplers update
    the rows the point supports (no sampler is made again during the drag), and what is drawn
    equals scipy's homogeneous B-spline of the moved curve."""
    from PyQt6.QtCore import QPoint, Qt
    from PyQt6.QtTest import QTest

    from app.scene.overlays import rational_view as module
    from tests.app.conftest import screen_pos

    pts = np.array([[0, 0], [1, 2], [2, -1], [3, 2], [4, -1], [5, 2], [6, 0.0]])
    curve = BSplineCurve(pts, 3, weights=np.array([1, 2, 0.5, 5, 1, 3, 1.0]))
    window.load_design(Design((CurveObject("rational", curve),)))
    window.doc.select(window.doc.ids()[0])
    window.set_view("top")
    window.table.action("view.rational_view").trigger()
    view = window.overlay_ui.overlays.rational_view
    made: list[object] = []
    real = module.CurveSampler
    monkeypatch.setattr(module, "CurveSampler", lambda *a: made.append(a) or real(*a))
    start = screen_pos(window, np.append(pts[2], 0.0))
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for k in range(1, 6):
        QTest.mouseMove(window.plotter, start + QPoint(6 * k, -9 * k))
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       start + QPoint(30, -45))
    moved = window.doc.object(window.doc.ids()[0]).curve
    assert not np.array_equal(moved.control_points, curve.control_points) and made == []
    w = moved.wrapped_weights
    oracle = BSpline(moved.knots, np.column_stack([moved.wrapped_control_points[:, :2] * w[:, None], w]),
                     moved.degree)(view.params)
    np.testing.assert_allclose(np.asarray(view.meshes["lifted"].points), oracle, atol=1e-12)
    image = np.asarray(view.meshes["image"].points)[:, :2]
    np.testing.assert_allclose(image, oracle[:, :2] / oracle[:, 2:], atol=1e-12)


def test_a_long_curve_s_rational_view_samples_fewer_per_span_and_stays_exact(window) -> None:  # type: ignore[no-untyped-def]
    """16 samples a span for an ordinary curve, at most MOST_SAMPLES for a long one (a
    1000-span curve's spans are about a pixel each on the screen), what is drawn still scipy's."""
    from app.scene.overlays.rational_view import MOST_SAMPLES, PER_SPAN, samples_per_span

    assert samples_per_span(4) == PER_SPAN and samples_per_span(997) == 4 and samples_per_span(10**5) == 2
    t = np.linspace(0, 20 * np.pi, 1000)
    pts = np.column_stack([t, np.sin(t) * 3])
    weights = 1 + 0.5 * (np.arange(len(t)) % 3 == 0)
    curve = BSplineCurve(pts, 3, weights=weights)
    window.load_design(Design((CurveObject("long", curve),)))
    window.doc.select(window.doc.ids()[0])
    window.table.action("view.rational_view").trigger()
    view = window.overlay_ui.overlays.rational_view
    assert view.params.size == 997 * 4 + 1 <= MOST_SAMPLES + 1
    w = curve.wrapped_weights
    oracle = BSpline(curve.knots, np.column_stack([curve.wrapped_control_points[:, :2] * w[:, None], w]),
                     curve.degree)(view.params)
    np.testing.assert_allclose(np.asarray(view.meshes["lifted"].points), oracle, atol=1e-9)
