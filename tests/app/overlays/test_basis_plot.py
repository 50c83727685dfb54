"""The basis plot: exact values (scipy as the oracle), a fixed number of plot items however many
functions, and no redraw when only a control point moves."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QPoint
from scipy.interpolate import BSpline

from core import BSplineCurve
from core.design.model import CurveObject, Design
from tests.app.conftest import drag, screen_pos


def _long_curve(n: int = 1000) -> BSplineCurve:
    t = np.linspace(0, 20 * np.pi, n)
    return BSplineCurve(np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)]), 3)


def _oracle(knots: np.ndarray, degree: int, i: int, t: np.ndarray) -> np.ndarray:
    coefficients = np.zeros(len(knots) - degree - 1)
    coefficients[i] = 1.0
    return BSpline(knots, coefficients, degree, extrapolate=False)(t)


def test_plotted_functions_match_scipy_and_sum_to_one(window) -> None:  # type: ignore[no-untyped-def]
    from app.panels.basis_plot import sample_basis

    curve = BSplineCurve(np.random.default_rng(1).normal(size=(9, 3)), 4,
                         knots=[0, 0, 0, 0, 0, 0.2, 0.2, 0.5, 0.9, 1, 1, 1, 1, 1])
    lines = sample_basis(curve.direction)
    assert len(lines) == 9
    for i in range(9):
        t, y = lines[i]
        assert t.min() == curve.knots[max(i, 4)] and np.all(np.diff(t) >= 0)   # its support, in order
        inside = t < 1.0                                                       # scipy's right end is open
        np.testing.assert_allclose(y[inside], _oracle(curve.knots, 4, i, t[inside]), atol=1e-12)
    inner = ~np.isin(lines.t, curve.knots)                  # a knot is sampled on both of its spans
    params, where = np.unique(lines.t[inner], return_inverse=True)
    assert params.size > 100
    np.testing.assert_allclose(np.bincount(where, lines.y[inner]), 1.0, atol=1e-12)   # partition of unity


def test_rational_functions_are_weighted_and_normalised(window) -> None:  # type: ignore[no-untyped-def]
    from app.panels.basis_plot import sample_basis

    curve = BSplineCurve(np.random.default_rng(2).normal(size=(7, 3)), 3, weights=[1, 2, 5, 1, 0.5, 1, 3])
    lines = sample_basis(curve.direction, curve.wrapped_weights)
    t = np.linspace(0, 1, 50)[1:-1]
    plain = np.array([_oracle(curve.knots, 3, i, t) for i in range(7)])
    expected = curve.weights[:, None] * plain / (curve.weights @ plain)
    for i in range(7):
        ti, yi = lines[i]
        np.testing.assert_allclose(np.interp(t, ti, yi), expected[i], atol=2e-3)   # sampled polyline


@pytest.mark.parametrize("n", [7, 1000])
def test_plot_items_do_not_grow_with_the_number_of_functions(window, n: int) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design((CurveObject("c", _long_curve(n)),)))
    plot = window.basis_plot
    assert len(plot.lines) == n
    # 12 colour groups, the highlight, the other selected points' highlight, the knots, and the
    # construction overlay's parameter line: a fixed count, whatever the number of functions
    assert len(plot.plot.getPlotItem().items) <= 16
    plotted = sum(np.count_nonzero(np.isfinite(x)) for x in (item.getData()[0] for item in plot.groups)
                  if x is not None)
    assert plotted == plot.lines.t.size                     # every function is drawn


def test_moving_a_point_does_not_redraw_the_plot(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design((CurveObject("c", _long_curve()),)))
    window.set_view("top")
    window.plotter.render()
    plot = window.basis_plot
    object_id = window.doc.ids()[0]
    window.doc.select(object_id, 500)
    lines, highlighted = plot.lines, plot.highlight.getData()[0]
    start = screen_pos(window, window.doc.object(object_id).curve.control_points[500])
    drag(window, start, start + QPoint(0, -30))
    assert window.undo.count() == 1 and window.doc.selected_point == 500
    assert plot.lines is lines and plot.highlight.getData()[0] is highlighted
    window.doc.points_moved.emit(object_id, [500])
    assert plot.lines is lines


def test_a_weight_change_redraws_the_rational_plot(window) -> None:  # type: ignore[no-untyped-def]
    plot = window.basis_plot
    object_id = window.doc.ids()[0]
    window.doc.select(object_id, 3)
    lines = plot.lines
    window.dragger.change_weight(object_id, 3, 5.0)          # the Shift+wheel path: a points_moved edit
    assert plot.lines is not lines and plot.caption.text().startswith("R_i,3(t)")
    t, y = plot.lines[3]
    assert y.max() > lines[3][1].max()                       # heavier point, taller function


def test_opening_builds_the_plot_once(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    plot = window.basis_plot
    builds = []
    original = plot._rebuild
    monkeypatch.setattr(plot, "_rebuild", lambda *a: (builds.append(1), original(*a)))
    window.load_design(Design((CurveObject("c", _long_curve()),)))
    assert len(builds) == 1
