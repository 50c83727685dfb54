"""Large designs: the points table formats only what is on screen, the knot ruler
draws stacks per pixel column with their multiplicity. Nothing is timed: what is counted is
work done (cells formatted) and what is checked is what the user sees (pixels, texts)."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtGui import QColor

from app.panels import points_model
from app.panels.knot_ruler import KnotRuler, knot_columns
from app.panels.number_field import VALUE_ROLE
from app.panels.points_table import PointsTable
from core import BSplineCurve
from core.design.model import CurveDisplay, CurveObject, Design

BLUE, GREY, RED, BACKGROUND = QColor("#1f4e79"), QColor("#9a9a9a"), QColor("#d62728"), QColor("#fafafa")


def _rows(n: int) -> np.ndarray:
    rng = np.random.default_rng(7)
    return np.column_stack([rng.normal(size=(n, 3)) * 100, rng.uniform(0.1, 5, n)])


@pytest.fixture
def table(qtbot):  # type: ignore[no-untyped-def]
    widget = PointsTable(["x", "y", "z", "w"])
    qtbot.addWidget(widget)
    widget.resize(400, 300)
    widget.show()
    qtbot.waitExposed(widget)
    return widget


def test_a_fill_of_ten_thousand_points_formats_only_the_cells_on_screen(table, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    formatted: list[float] = []
    real = points_model.cell_text
    monkeypatch.setattr(points_model, "cell_text", lambda value, *rest: formatted.append(value) or real(value, *rest))
    rows = _rows(10_000)
    table.fill(rows)
    table.grab()                                           # paints what is visible
    assert table.rowCount() == 10_000 and formatted
    visible_rows = table.viewport().height() // table.verticalHeader().defaultSectionSize() + 2
    assert len(formatted) <= 4 * 4 * visible_rows           # a few passes over the visible cells at most
    assert len(formatted) < rows.size / 100


def test_cells_show_short_text_and_hold_the_exact_value(table) -> None:  # type: ignore[no-untyped-def]
    rows = _rows(10_000)
    rows[17, 2] = np.nan                                   # a cell with nothing to show
    table.fill(rows)
    for r, c in ((0, 0), (9999, 3), (5000, 1)):
        cell = table.item(r, c)
        assert float(cell.text()) == pytest.approx(rows[r, c], rel=1e-5)
        assert cell.data(VALUE_ROLE) == rows[r, c]         # bit for bit, for the exact editor
    assert table.item(17, 2).text() == ""
    assert table.item(10_000, 0) is None
    assert table.model().headerData(9999, Qt.Orientation.Vertical) == "9999"


def test_update_rows_changes_those_rows_only(table, qtbot) -> None:  # type: ignore[no-untyped-def]
    rows = _rows(1000)
    table.fill(rows)
    moved = rows[500] + 1.0
    with qtbot.assertNotEmitted(table.cell_edited):
        table.update_rows({500: moved})
    np.testing.assert_array_equal(table.points.values[500], moved)
    np.testing.assert_array_equal(np.delete(table.points.values, 500, 0), np.delete(rows, 500, 0))
    assert float(table.item(500, 0).text()) == pytest.approx(moved[0], rel=1e-5)


def test_update_rows_of_many_rows_is_one_signal_and_shows_every_row(table, qtbot) -> None:  # type: ignore[no-untyped-def]
    """A whole curve moved (a gumball drag of every point): one dataChanged over the moved span,
    the other rows kept, the shown text the new values."""
    rows = _rows(1000)
    table.fill(rows)
    moved = {r: rows[r] + 2.5 for r in range(100, 900)}
    signals: list[tuple[int, int]] = []
    table.points.dataChanged.connect(lambda a, b, *_: signals.append((a.row(), b.row())))
    table.update_rows(moved)
    assert signals == [(100, 899)]
    np.testing.assert_array_equal(table.points.values[100:900], rows[100:900] + 2.5)
    np.testing.assert_array_equal(table.points.values[:100], rows[:100])
    assert float(table.item(899, 1).text()) == pytest.approx(rows[899, 1] + 2.5, rel=1e-5)


def test_set_text_is_a_user_edit_and_restore_shows_the_stored_value(table, qtbot) -> None:  # type: ignore[no-untyped-def]
    rows = _rows(20)
    table.fill(rows, editable=[True, True, False, True])
    with qtbot.waitSignal(table.cell_edited) as edited:
        table.item(3, 1).setText("4,5")                    # a comma is a decimal mark
    assert edited.args == [3, 1, 4.5]
    table.restore(3, 1)                                     # refused: the stored value is shown again
    assert float(table.item(3, 1).text()) == pytest.approx(rows[3, 1], rel=1e-5)
    assert not table.model().flags(table.model().index(3, 2)) & Qt.ItemFlag.ItemIsEditable
    assert table.model().flags(table.model().index(3, 1)) & Qt.ItemFlag.ItemIsEditable


def test_selecting_rows_in_a_large_table_scrolls_to_the_current_one(table) -> None:  # type: ignore[no-untyped-def]
    table.fill(_rows(10_000))
    table.select_rows([9000, 9001], 9001)
    assert {c.row() for c in table.selectedItems()} == {9000, 9001}
    assert table.currentRow() == 9001
    assert table.viewport().rect().intersects(table.visualItemRect(table.item(9001, 0)))


def test_a_ten_thousand_point_design_fills_the_editor_table(window) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0, 20 * np.pi, 10_000)
    points = np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)])
    window.load_design(Design((CurveObject("big", BSplineCurve(points, 3), CurveDisplay(samples_per_span=10)),)))
    table = window.curve_properties.table
    assert table.rowCount() == 10_000
    assert float(table.item(9999, 0).text()) == pytest.approx(points[-1, 0], rel=1e-5)
    window.doc.select(window.doc.ids()[0], 9998)
    assert table.currentRow() == 9998


# ---------------------------------------------------------------------- the knot ruler
@pytest.fixture
def ruler(qtbot):  # type: ignore[no-untyped-def]
    widget = KnotRuler()
    qtbot.addWidget(widget)
    widget.resize(300, 58)
    return widget


def _colour_at(ruler: KnotRuler, value: float, level: int) -> QColor:
    image = ruler.grab().toImage()
    y = int(round(ruler.height() - 16 - 9 - 9 * level))
    return image.pixelColor(int(round(ruler.x_of(value))), y)


def test_the_ruler_stacks_a_repeated_knot_as_high_as_its_multiplicity(ruler) -> None:  # type: ignore[no-untyped-def]
    ruler.set_knots(np.array([0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1.0]), (0.0, 1.0))
    for value, multiplicity in ((0.0, 4), (0.5, 2), (1.0, 4)):
        assert all(_colour_at(ruler, value, level) == BLUE for level in range(multiplicity))
    assert _colour_at(ruler, 0.5, 2) == BACKGROUND                  # (a fifth level is above the strip)
    assert _colour_at(ruler, 0.25, 0) == BACKGROUND


def test_knots_outside_the_domain_are_grey_and_a_dragged_knot_red(ruler) -> None:  # type: ignore[no-untyped-def]
    knots = np.linspace(0, 1, 9)                          # unclamped cubic: domain [knots[3], knots[5]]
    ruler.set_knots(knots, (knots[3], knots[5]))
    assert _colour_at(ruler, knots[1], 0) == GREY and _colour_at(ruler, knots[4], 0) == BLUE
    ruler._dragging = 4
    assert _colour_at(ruler, knots[4], 0) == RED


def test_ten_thousand_knots_share_pixel_columns_without_piling_up(ruler) -> None:  # type: ignore[no-untyped-def]
    knots = np.concatenate([[0.0] * 3, np.linspace(0, 1, 9998), [1.0] * 3])     # 10,000 cubic points, clamped
    ruler.set_knots(knots, (0.0, 1.0))
    columns, height, inside = knot_columns(knots, (0.0, 1.0), ruler.x_of)
    assert columns.size <= ruler.width() and inside.all()
    # distinct knots in one pixel column are not a repeated knot: only the clamped ends stack
    assert height[0] == 4 and height[-1] == 4 and set(height[1:-1]) == {1}
    assert _colour_at(ruler, 0.5, 0) == BLUE and _colour_at(ruler, 0.5, 1) == BACKGROUND
    assert _colour_at(ruler, 1.0, 3) == BLUE
