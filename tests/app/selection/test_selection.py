"""Edit › Select All / None / Invert, clicks on objects and rubber bands, through the user's path:
keys on the focused window, the mouse on the view."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from core import BSplineCurve
from core.design.model import CurveObject, Design
from tests.app.conftest import drag, screen_pos

CTRL = Qt.KeyboardModifier.ControlModifier
SHIFT = Qt.KeyboardModifier.ShiftModifier


def _two_curves(window) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    """Two horizontal cubics, one above the other, in the top view."""
    low = BSplineCurve(np.array([[0.0, 0, 0], [1, 0.3, 0], [2, -0.3, 0], [3, 0, 0]]), 3)
    high = BSplineCurve(np.array([[0.0, 2, 0], [1, 2.3, 0], [2, 1.7, 0], [3, 2, 0]]), 3)
    window.load_design(Design((CurveObject("low", low), CurveObject("high", high))))
    window.set_view("top")
    window.plotter.render()
    return tuple(window.doc.ids())  # type: ignore[return-value]


def _key(window, key, modifier=Qt.KeyboardModifier.NoModifier) -> None:  # type: ignore[no-untyped-def]
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, key, modifier)


def test_ctrl_a_selects_every_point_then_every_object(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select(second, 1)
    _key(window, Qt.Key.Key_A, CTRL)
    assert window.doc.selected_id == second
    assert set(window.doc.selected_points) == set(range(4))
    _key(window, Qt.Key.Key_A, CTRL)                     # again: every object, the current one kept
    assert set(window.doc.selected_ids) == {first, second} and window.doc.selected_id == second
    assert window.doc.selected_points == ()


def test_ctrl_a_with_no_current_object_selects_every_object(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select_objects(())
    _key(window, Qt.Key.Key_A, CTRL)
    assert set(window.doc.selected_ids) == {first, second} and window.doc.selected_points == ()


def test_escape_without_a_drag_selects_nothing_and_with_a_drag_cancels_it(window) -> None:  # type: ignore[no-untyped-def]
    first, _ = _two_curves(window)
    window.doc.select(first, 2)
    _key(window, Qt.Key.Key_Escape)
    assert window.doc.selected_id is None and window.doc.selected_ids == () and window.doc.selected_points == ()
    assert not window.table.action("edit.select_none").isEnabled()
    before = window.doc.object(first)
    start = screen_pos(window, before.curve.control_points[1])
    QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    QTest.mouseMove(window.plotter, start + QPoint(25, 25))
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                       start + QPoint(25, 25))
    assert window.doc.object(first) == before and window.undo.count() == 0
    assert window.doc.selected_id == first                # the cancelled drag keeps its point selected
    assert window.doc.selected_points == (1,)


def test_select_none_from_the_objects_panel_focus(window) -> None:  # type: ignore[no-untyped-def]
    _two_curves(window)
    window.objects_panel.list.setFocus()
    QTest.keyClick(window.objects_panel.list, Qt.Key.Key_Escape)
    assert window.doc.selected_ids == ()


def test_invert_points_then_objects(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select_points(first, (0, 3))
    _key(window, Qt.Key.Key_I, CTRL | SHIFT)
    assert window.doc.selected_id == first and set(window.doc.selected_points) == {1, 2}
    window.doc.select_objects((first,))
    _key(window, Qt.Key.Key_I, CTRL | SHIFT)
    assert window.doc.selected_ids == (second,)


def _on_curve(window, object_id: int, t: float) -> QPoint:  # type: ignore[no-untyped-def]
    return screen_pos(window, window.doc.object(object_id).curve.evaluate([t])[0])


def test_click_on_a_curve_selects_it_and_shift_click_adds_and_removes(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select(first, 0)
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     _on_curve(window, second, 0.33))
    assert window.doc.selected_ids == (second,) and window.doc.selected_points == ()
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, SHIFT, _on_curve(window, first, 0.6))
    assert window.doc.selected_ids == (second, first) and window.doc.selected_id == first
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, SHIFT, _on_curve(window, second, 0.6))
    assert window.doc.selected_ids == (first,)
    rows = {item.text() for item in window.objects_panel.list.selectedItems()}
    assert rows == {"low"}


def test_click_on_empty_space_clears_the_points_and_keeps_the_object(window) -> None:  # type: ignore[no-untyped-def]
    first, _ = _two_curves(window)
    window.doc.select_points(first, (1, 2))
    empty = screen_pos(window, np.array([1.5, 1.0, 0.0]))           # between the two curves
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, empty)
    assert window.doc.selected_id == first and window.doc.selected_points == ()


def test_rubber_band_adds_points_to_the_selection(window) -> None:  # type: ignore[no-untyped-def]
    first, _ = _two_curves(window)
    window.doc.select(first, 0)
    pts = window.doc.object(first).curve.control_points
    a = screen_pos(window, pts[2] + [-0.2, -0.5, 0])
    b = screen_pos(window, pts[3] + [0.2, 0.5, 0])
    drag(window, a, b, modifier=SHIFT)
    assert set(window.doc.selected_points) == {0, 2, 3}


def test_rubber_band_with_no_current_object_selects_objects_wholly_inside(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select_objects(())
    a = screen_pos(window, np.array([-0.3, 1.4, 0]))
    b = screen_pos(window, np.array([3.3, 2.6, 0]))                    # around "high" only
    drag(window, a, b, modifier=SHIFT)
    assert window.doc.selected_ids == (second,) and window.doc.selected_points == ()


def test_objects_panel_selects_several(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    listing = window.objects_panel.list
    listing.setCurrentRow(0)
    assert window.doc.selected_ids == (first,)
    rect = listing.visualItemRect(listing.item(1))
    QTest.mouseClick(listing.viewport(), Qt.MouseButton.LeftButton, CTRL, rect.center())
    assert set(window.doc.selected_ids) == {first, second} and window.doc.selected_id == second
    window.doc.select_objects((first,))
    assert [i.text() for i in listing.selectedItems()] == ["low"]
