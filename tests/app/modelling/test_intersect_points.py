"""Curve › Intersect, Make Points through the menu action: a point object at each crossing of the
two selected curves, named "intersection 1", ..., in one undo step (one Ctrl+Z takes them all);
the crossings against exact values, and the design with them saved as a version 4 file."""
from __future__ import annotations

import json
from fractions import Fraction
from typing import Any

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest

from core import BSplineCurve, closest_point
from core.design.io import load_design
from core.design.model import CurveObject, Design, PointObject

pytestmark = pytest.mark.gui
EPS = np.finfo(float).eps


def load(window: Any, objects: list[Any]) -> list[int]:
    window.load_design(Design(tuple(objects)))
    window.undo.clear()
    ids = window.doc.ids()
    window.doc.select_objects([i for i in ids if isinstance(window.doc.object(i), CurveObject)])
    return ids


def _points(window: Any) -> list[PointObject]:
    return [o for o in (window.doc.object(i) for i in window.doc.ids()) if isinstance(o, PointObject)]


def test_a_parabola_and_a_line_give_two_point_objects_in_one_undo_step(window) -> None:  # type: ignore[no-untyped-def]
    # y = 4 t (1 - t), x = 2 t: the parabola y = 2x - x^2; with y = 3/4, x^2 - 2x + 3/4 = 0: x = 1/2 and 3/2
    parabola = BSplineCurve(np.array([[0, 0, 0], [1, 2, 0], [2, 0, 0]], float), 2)
    line = BSplineCurve(np.array([[-1, 0.75, 0], [3, 0.75, 0]], float), 1)
    ids = load(window, [CurveObject("parabola", parabola), CurveObject("line", line)])
    window.table.action("curve.intersect_points").trigger()
    points = _points(window)
    assert [p.name for p in points] == ["intersection 1", "intersection 2"]
    exact = [(Fraction(1, 2), Fraction(3, 4)), (Fraction(3, 2), Fraction(3, 4))]
    found = sorted(p.location for p in points)
    scale = 2.0                                     # the size of the curves' coordinates
    for (x, y), (fx, fy, fz) in zip(exact, found):
        # a transversal crossing of two well-conditioned curves: to a few ulps of the coordinates
        assert abs(fx - float(x)) <= 64 * EPS * scale and abs(fy - float(y)) <= 64 * EPS * scale and fz == 0.0
    assert window.undo.count() == 1 and window.undo.text(0) == "Add 2 intersection points"
    assert set(window.doc.selected_ids) == set(window.doc.ids()) - set(ids)      # the new points selected
    assert "added as intersection 1 … intersection 2" in window.results.text.toPlainText()
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert _points(window) == [] and window.doc.ids() == ids
    redo = Qt.KeyboardModifier.ControlModifier | Qt.KeyboardModifier.ShiftModifier
    QTest.keyClick(window.plotter, Qt.Key.Key_Z, redo)
    assert [p.name for p in _points(window)] == ["intersection 1", "intersection 2"]


def test_the_points_lie_on_both_curves_and_names_already_taken_are_skipped(window, tmp_path) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(3)
    xs = np.linspace(0, 6, 7)
    wave = BSplineCurve(np.column_stack([xs, rng.uniform(-1, 1, 7), np.zeros(7)]), 3)
    across = BSplineCurve(np.array([[0, 0.05, 0], [6, -0.05, 0]], float), 1)
    taken = PointObject("intersection 1", (9.0, 9.0, 9.0))
    load(window, [CurveObject("wave", wave), CurveObject("across", across), taken])
    window.table.action("curve.intersect_points").trigger()
    added = [p for p in _points(window) if p != taken]
    assert added and [p.name for p in added] == [f"intersection {k}" for k in range(2, len(added) + 2)]
    for p in added:
        for curve in (wave, across):
            # the crossing is on each curve to the intersection's tolerance (relative to the curves' size)
            assert closest_point(curve, np.array(p.location))[2] <= 1e-9 * 6.0
    path = tmp_path / "crossings.json"
    assert window.files.save_as(path)
    assert json.loads(path.read_text(encoding="utf-8"))["version"] == 4
    assert [o for o in load_design(path).objects if isinstance(o, PointObject)] == _points(window)


def test_plain_intersect_adds_nothing(window) -> None:  # type: ignore[no-untyped-def]
    a = BSplineCurve(np.array([[0, 0, 0], [4, 4, 0]], float), 1)
    b = BSplineCurve(np.array([[0, 3, 0], [4, -1, 0]], float), 1)
    load(window, [CurveObject("a", a), CurveObject("b", b)])
    window.table.action("curve.intersect").trigger()
    assert _points(window) == [] and window.undo.count() == 0
