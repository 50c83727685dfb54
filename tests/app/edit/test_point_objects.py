"""Point objects in the editor, through a person's path: drawn in the view as a dot of the
object's colour, selected by a click on it, listed in Objects (where its eye hides it), its
x, y, z typed in Properties (one undo step each), moved by Edit › Transform › Move, duplicated,
deleted, and saved and opened again as a version 4 file."""
from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from app.scene.point_view import PointView
from core.design.io import load_design
from core.design.model import PointDisplay, PointObject
from tests.app.conftest import screen_pos

pytestmark = pytest.mark.gui

LOCATION = (1.25, 0.75, 0.0)


@pytest.fixture
def with_point(window):  # type: ignore[no-untyped-def]
    design = window.files.current_design()
    point = PointObject("pt", LOCATION, PointDisplay("#d62728"))
    window.load_design(replace(design, objects=design.objects + (point,)))
    QApplication.processEvents()
    return window, window.doc.ids()[-1]


def test_the_point_is_drawn_in_its_colour_and_a_click_selects_it(with_point) -> None:  # type: ignore[no-untyped-def]
    window, pid = with_point
    view = window.scene.views[pid]
    assert isinstance(view, PointView)
    dot = view.actors["points"]
    assert dot.GetVisibility() and np.allclose(dot.GetProperty().GetColor(), (0xd6 / 255, 0x27 / 255, 0x28 / 255))
    np.testing.assert_array_equal(np.asarray(view.points_mesh.points, float), [LOCATION])
    window.doc.select_objects(())
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier,
                     screen_pos(window, np.array(LOCATION)))
    assert window.doc.selected_id == pid
    assert view.actors["halo"].GetVisibility()                       # drawn selected
    names = [window.objects_panel.list.item(r).text() for r in range(window.objects_panel.list.count())]
    assert "pt" in names
    assert window.properties.current() is window.properties.point


def test_typing_x_in_properties_is_one_undo_step(with_point) -> None:  # type: ignore[no-untyped-def]
    window, pid = with_point
    window.doc.select(pid)
    panel = window.properties.point
    assert window.properties.current() is panel
    panel.table.item(0, 0).setText("1/3")
    assert window.doc.object(pid).location == (1 / 3, 0.75, 0.0)
    assert np.allclose(window.scene.views[pid].points_mesh.points, [[1 / 3, 0.75, 0.0]])
    assert window.undo.count() == 1
    window.undo.undo()
    assert window.doc.object(pid).location == LOCATION


def test_transform_move_moves_the_point_exactly(with_point) -> None:  # type: ignore[no-untyped-def]
    window, pid = with_point
    window.doc.select(pid)
    window.table.action("edit.transform.move").trigger()
    QApplication.processEvents()
    for k, text in enumerate(["1/2", "-2", "1.5"]):
        field = QApplication.focusWidget()
        assert field is not None
        field.selectAll()
        QTest.keyClicks(field, text)
        if k < 2:
            QTest.keyClick(field, Qt.Key.Key_Tab)
    QTest.mouseClick(window.transform_tool.panel.apply_button, Qt.MouseButton.LeftButton)
    assert window.doc.object(pid).location == (LOCATION[0] + 0.5, LOCATION[1] - 2.0, LOCATION[2] + 1.5)
    assert window.undo.count() == 1
    window.undo.undo()
    assert window.doc.object(pid).location == LOCATION


def test_duplicate_hide_delete_and_undo(with_point) -> None:  # type: ignore[no-untyped-def]
    window, pid = with_point
    window.doc.select(pid)
    window.table.action("edit.duplicate").trigger()
    copy_id = window.doc.ids()[-1]
    assert window.doc.object(copy_id) == replace(window.doc.object(pid), name="pt copy")
    panel = window.objects_panel
    row = [panel.list.item(r).text() for r in range(panel.list.count())].index("pt copy")
    panel.list.item(row).setCheckState(Qt.CheckState.Unchecked)
    assert not window.doc.object(copy_id).display.visible
    assert not window.scene.views[copy_id].actors["points"].GetVisibility()
    window.doc.select(pid)
    window.doc.select_points(pid, [0])
    window.table.action("edit.delete_points").trigger()                  # Delete on its one point: the object
    assert pid not in window.doc
    window.undo.undo()
    assert window.doc.object(window.doc.ids()[-2]).name == "pt"


def test_save_and_open_again(with_point, tmp_path) -> None:  # type: ignore[no-untyped-def]
    window, pid = with_point
    path = tmp_path / "with point.json"
    assert window.files.save_as(path)
    assert json.loads(path.read_text(encoding="utf-8"))["version"] == 4
    assert load_design(path).objects[-1] == window.doc.object(pid)
    window.files.new()
    assert window.files.open(path)
    reopened = window.doc.object(window.doc.ids()[-1])
    assert reopened == PointObject("pt", LOCATION, PointDisplay("#d62728"))
    assert isinstance(window.scene.views[window.doc.ids()[-1]], PointView)


def test_dragging_the_dot_moves_the_point_in_the_view_plane(with_point) -> None:  # type: ignore[no-untyped-def]
    from tests.app.conftest import drag

    window, pid = with_point
    start = screen_pos(window, np.array(LOCATION))
    end = screen_pos(window, np.array(LOCATION) + [0.5, 0.25, 0.0])
    drag(window, start, end)
    moved = window.doc.object(pid).location
    assert moved != LOCATION and moved[2] == LOCATION[2]               # the top view's plane z = 0
    # the press and release land on whole pixels: each end within half a pixel's world size
    pixel = np.hypot(0.5, 0.25) / np.hypot(end.x() - start.x(), end.y() - start.y())
    assert np.hypot(moved[0] - LOCATION[0] - 0.5, moved[1] - LOCATION[1] - 0.25) <= 2 * pixel
    assert window.undo.count() == 1


def test_the_gumball_moves_a_selected_point_along_its_x_arrow(with_point) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtCore import QPoint

    from tests.app.conftest import drag

    window, pid = with_point
    window.doc.select_objects([pid])
    window.table.action("edit.gumball").trigger()
    arrows = window.shaping.gumball.arrows()
    assert arrows is not None
    a, b = arrows[0]
    np.testing.assert_allclose(a, LOCATION, atol=1e-12)            # the arrows start at the point
    start = screen_pos(window, a + 0.7 * (b - a))
    drag(window, start, start + QPoint(60, 25))
    moved = window.doc.object(pid).location
    assert moved[0] > LOCATION[0] and moved[1:] == LOCATION[1:]    # along x only
    assert window.undo.count() == 1
    window.undo.undo()
    assert window.doc.object(pid).location == LOCATION


def test_a_proportional_drag_moves_the_point_alone(with_point) -> None:  # type: ignore[no-untyped-def]
    from tests.app.conftest import drag

    window, pid = with_point
    curve_id = window.doc.ids()[0]
    curve_before = window.doc.object(curve_id)
    window.table.action("edit.proportional").trigger()
    start = screen_pos(window, np.array(LOCATION))
    end = screen_pos(window, np.array(LOCATION) + [0.0, 0.5, 0.0])
    drag(window, start, end)
    assert window.doc.object(pid).location[1] > LOCATION[1]
    assert window.doc.object(curve_id) == curve_before          # another object's points stay


def test_the_status_line_says_where_the_point_is(with_point) -> None:  # type: ignore[no-untyped-def]
    from app.panels.status import describe_object

    window, pid = with_point

    assert describe_object(window.doc.object(pid)) == "point 'pt' at (1.25, 0.75, 0)"


def test_choosing_a_colour_recolours_the_dot_in_one_step(with_point) -> None:  # type: ignore[no-untyped-def]
    window, pid = with_point
    window.doc.select(pid)
    combo = window.properties.point.colour
    index = combo.findData("#2ca02c")
    combo.setCurrentIndex(index)
    combo.activated.emit(index)                                   # what a pick from the list sends
    assert window.doc.object(pid).display.color == "#2ca02c"
    dot = window.scene.views[pid].actors["points"]
    assert np.allclose(dot.GetProperty().GetColor(), (0x2c / 255, 0xa0 / 255, 0x2c / 255))
    assert window.undo.count() == 1
    window.undo.undo()
    assert np.allclose(dot.GetProperty().GetColor(), (0xd6 / 255, 0x27 / 255, 0x28 / 255))
