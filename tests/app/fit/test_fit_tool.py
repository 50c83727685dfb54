"""The "Curve through points" tool and "Fit points from file…" driven through real clicks on
the view. The live curve is checked against the data it must pass through, at the
parameters of the NURBS Book's eqs. 9.3 / 9.5 / 9.6 computed here independently."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QPushButton

from tests.app.conftest import notice, screen_pos

DATA = np.array([[0.5, 0.5, 0.0], [2.0, 3.0, 0.0], [3.5, 1.0, 0.0], [5.0, 3.5, 0.0], [6.0, 1.5, 0.0]])


def parameters(points: np.ndarray, kind: str, closed: bool = False) -> np.ndarray:
    """Eq. 9.3 / 9.5 / 9.6, written out again (not core's code)."""
    ends = np.vstack([points, points[:1]]) if closed else points
    chords = np.sqrt(((ends[1:] - ends[:-1]) ** 2).sum(axis=1))
    steps = {"uniform": np.ones_like(chords), "chord_length": chords, "centripetal": np.sqrt(chords)}[kind]
    total = np.concatenate([[0.0], np.cumsum(steps)])
    u = total / total[-1]                                   # the last exactly 1
    return u[:len(points)]


def passes_through(curve, points: np.ndarray, kind: str, closed: bool = False) -> float:  # type: ignore[no-untyped-def]
    low, high = curve.domain
    at = curve.evaluate(low + (high - low) * parameters(points, kind, closed))
    return float(np.abs(at - points[:, :at.shape[1]]).max())


@pytest.fixture
def tool(window):  # type: ignore[no-untyped-def]
    tool = window.fit_tool
    window.table.action("curve.through_points").trigger()           # Curve › Curve Through Points
    assert tool.action.isChecked()
    return tool


def click(window, world: np.ndarray) -> QPoint:  # type: ignore[no-untyped-def]
    pos = screen_pos(window, world)
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, pos)
    return pos


def place(window, tool, points: np.ndarray = DATA) -> None:  # type: ignore[no-untyped-def]
    count = len(tool.points)
    for world in points:
        click(window, world)
    assert len(tool.points) == count + len(points)


def test_the_action_is_in_the_curve_menu(window, tool) -> None:  # type: ignore[no-untyped-def]
    from tests.app.conftest import menu_actions

    menu = menu_actions(window, "Curve")
    assert tool.action in menu and tool.file_fit.action in menu
    assert tool.dock.isVisible()


def test_clicks_place_points_in_z0_under_the_cursor_and_the_curve_follows(window, tool) -> None:  # type: ignore[no-untyped-def]
    before, steps = window.current_design(), window.undo.count()
    for count, world in enumerate(DATA, start=1):
        assert tool.panel.create_button.isEnabled() == (count > 2)
        pos = click(window, world)
        assert len(tool.points) == count
        assert tool.points[-1, 2] == 0.0
        assert (screen_pos(window, tool.points[-1]) - pos).manhattanLength() <= 1
        if count >= 2:                                   # updated after every click
            assert tool.fit.curve.control_points.shape[0] == count
            assert tool.fit.curve.degree == min(3, count - 1)
            assert passes_through(tool.fit.curve, tool.points, "chord_length") <= 1e-9
    assert tool.fit.curve.dimension == 2                 # placed in the plane z = 0
    np.testing.assert_allclose(tool.points[:, :2], DATA[:, :2], atol=0.05)   # a pixel in world units
    assert tool.panel.degree.maximum() == 4
    curve_mesh = tool.sketch.actors["curve"].GetMapper().GetInput()
    np.testing.assert_allclose(np.asarray(curve_mesh.GetPoint(0)), tool.points[0], atol=1e-12)
    assert window.current_design() == before and window.undo.count() == steps


def test_switching_settings_refits_on_the_fly(window, tool) -> None:  # type: ignore[no-untyped-def]
    place(window, tool)
    chord = tool.fit.curve
    for index, kind in enumerate(["uniform", "chord_length", "centripetal"]):
        tool.panel.parameterization.setCurrentIndex(index)
        assert passes_through(tool.fit.curve, tool.points, kind) <= 1e-9
    assert not np.allclose(tool.fit.curve.knots, chord.knots)
    tool.panel.closed.setChecked(True)
    assert tool.fit.curve.mode == "closed"
    assert passes_through(tool.fit.curve, tool.points, "centripetal", closed=True) <= 1e-9
    tool.panel.degree.setValue(2)
    assert tool.fit.curve.degree == 2 and tool.fit.curve.mode == "closed"
    tool.panel.closed.setChecked(False)
    tool.panel.approximate.setChecked(True)
    tool.panel.control_count.setValue(4)
    fit = tool.fit
    assert fit.curve.control_points.shape[0] == 4 and fit.max_residual > 1e-3
    distances = np.abs(fit.curve.evaluate(parameters(tool.points, "centripetal")) - tool.points[:, :2])
    assert fit.max_residual == pytest.approx(np.sqrt((distances ** 2).sum(axis=1)).max(), rel=1e-12)
    assert f"{fit.max_residual:.4g}" in tool.panel.result.text()


def test_backspace_removes_the_last_point_and_the_degree_comes_back(window, tool) -> None:  # type: ignore[no-untyped-def]
    tool.panel.degree.setValue(4)
    place(window, tool, DATA[:3])
    assert tool.fit.curve.degree == 2
    QTest.keyClick(window.plotter, Qt.Key.Key_Backspace)
    assert len(tool.points) == 2 and tool.fit.curve.degree == 1
    place(window, tool, DATA[2:])
    assert len(tool.points) == 5 and tool.fit.curve.degree == 4


def test_create_is_one_undo_step_and_ends_the_mode(window, tool) -> None:  # type: ignore[no-untyped-def]
    before, steps = window.current_design(), window.undo.count()
    place(window, tool)
    expected = tool.fit.curve
    QTest.mouseClick(tool.panel.create_button, Qt.MouseButton.LeftButton)
    assert window.undo.count() == steps + 1
    added = window.doc.object(window.doc.selected_id)
    assert added.name == "fitted curve"
    u = np.linspace(*expected.domain, 50)
    np.testing.assert_array_equal(added.curve.evaluate(u), expected.evaluate(u))
    assert not tool.action.isChecked() and not tool.sketch.actors and not tool.dock.isVisible()
    click(window, DATA[0])                                   # the mode is over: no point placed
    assert len(tool.points) == 0 and window.undo.count() == steps + 1
    window.undo.undo()
    assert window.current_design() == before


@pytest.mark.parametrize("how", ["escape", "cancel", "uncheck", "new design"])
def test_ending_without_create_leaves_the_document_unchanged(window, tool, how: str) -> None:  # type: ignore[no-untyped-def]
    before, steps = window.current_design(), window.undo.count()
    point = window.doc.object(window.doc.ids()[0]).points3d()[2]
    place(window, tool, np.vstack([DATA[:3], point]))       # a click on a control point too
    actors = list(tool.sketch.actors.values())
    assert all(actor in window.plotter.renderer.actors.values() for actor in actors)
    if how == "escape":
        QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    elif how == "cancel":
        QTest.mouseClick(tool.panel.cancel_button, Qt.MouseButton.LeftButton)
    elif how == "uncheck":
        tool.action.setChecked(False)
    else:
        window.load_design(before)
    assert not tool.action.isChecked()
    assert not any(actor in window.plotter.renderer.actors.values() for actor in actors)
    assert window.current_design() == before and window.undo.count() == steps


def test_in_a_3d_view_points_go_in_the_plane_through_the_last_facing_the_camera(window, tool) -> None:  # type: ignore[no-untyped-def]
    from app.scene.projection import view_normal

    window.set_view("iso")
    window.plotter.render()
    click(window, DATA[1])
    for world in DATA[2:]:
        pos = click(window, world)
        assert (screen_pos(window, tool.points[-1]) - pos).manhattanLength() <= 1
    normal = view_normal(window.plotter.renderer)
    assert abs(normal[2]) < 0.99
    np.testing.assert_allclose((tool.points[1:] - tool.points[0]) @ normal, 0.0, atol=1e-9)
    assert tool.fit.curve.dimension == 3
    assert passes_through(tool.fit.curve, tool.points, "chord_length") <= 1e-9


def test_a_drag_places_no_point_and_leaves_the_camera(window, tool) -> None:  # type: ignore[no-untyped-def]
    from tests.app.conftest import drag

    camera = window.plotter.camera.position
    drag(window, screen_pos(window, DATA[0]), screen_pos(window, DATA[1]))
    assert len(tool.points) == 0 and window.plotter.camera.position == camera


def test_closing_stops_a_running_file_fit(qtbot, window, tool, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "line.txt"
    path.write_text("\n".join(f"{i} {i % 7}" for i in range(20_000)))
    before, steps = window.current_design(), window.undo.count()
    job = tool.file_fit.start(path)
    tool.close()
    assert job.isFinished() and tool.file_fit.job is None and not tool.action.isChecked()
    qtbot.wait(50)                                          # the queued finished signal is harmless
    assert window.current_design() == before and window.undo.count() == steps


# ---------------------------------------------------------------------- fitting a file
def run_file_fit(qtbot, tool, path: Path):  # type: ignore[no-untyped-def]
    job = tool.file_fit.start(path)
    assert job is not None
    qtbot.waitUntil(lambda: tool.file_fit.job is None, timeout=20000)
    return job


def test_a_file_fit_is_one_command_through_its_points(qtbot, window, tool, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0.0, 6 * np.pi, 12_000)
    points = np.column_stack([np.cos(t) * (1 + t), np.sin(t) * (1 + t), 0.1 * t])
    path = tmp_path / "spiral.csv"
    path.write_text("# x, y, z\n" + "\n".join(f"{float(x)!r},{float(y)!r},{float(z)!r}" for x, y, z in points) + "\n")
    steps = window.undo.count()
    run_file_fit(qtbot, tool, path)
    assert notice(window).startswith("Fitted spiral: 12000 points")
    assert window.undo.count() == steps + 1
    added = window.doc.object(window.doc.selected_id)
    assert added.name == "spiral" and added.curve.control_points.shape[0] == 12_000
    assert passes_through(added.curve, points, "chord_length") <= 1e-9


def test_a_bad_line_is_refused_naming_it(qtbot, window, tool, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.txt"
    path.write_text("0 0\n1 1\n\n2 x\n3 3\n")
    before, steps = window.current_design(), window.undo.count()
    run_file_fit(qtbot, tool, path)
    assert notice(window) == "bad.txt: line 4: 'x' is not a number"
    assert window.current_design() == before and window.undo.count() == steps


def test_a_cancelled_file_fit_changes_nothing(qtbot, window, tool, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "many.txt"
    rng = np.random.default_rng(11)
    path.write_text("\n".join(f"{x} {y}" for x, y in np.cumsum(rng.random((50_000, 2)), axis=0)))
    before, steps = window.current_design(), window.undo.count()
    tool.file_fit.start(path)
    dialog = tool.file_fit.dialog
    dialog.show()
    QTest.mouseClick(dialog.findChild(QPushButton), Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: tool.file_fit.job is None, timeout=20000)
    assert "cancelled" in notice(window)
    assert window.current_design() == before and window.undo.count() == steps
