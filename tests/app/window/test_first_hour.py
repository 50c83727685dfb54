"""The finish: what a person meets in the first hour, each checked on what is visible
(a shown label and its room, a grab, the window's size), through the user's path."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from PyQt6.QtCore import QPoint, QSettings, Qt
from PyQt6.QtGui import QWheelEvent
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QMessageBox

from core.design.io import load_design, save_design
from tests.app.conftest import EXAMPLES, notice


def test_a_refusal_is_seen_in_the_status_line_whole(window) -> None:  # type: ignore[no-untyped-def]
    """Major 1: the notice has its own label with room, next to the point line (Qt's
    showMessage had none: the permanent point label took the whole bar)."""
    window.doc.select(window.doc.ids()[0], 0)
    obj = window.doc.selected_object()
    for _ in range(obj.points3d().shape[0] - 4):
        window.doc.select(window.doc.ids()[0], 0)
        window.table.action("edit.delete_points").trigger()
    window.doc.select(window.doc.ids()[0], 0)
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_Delete)          # the user's key: refused, 4 points left
    text = notice(window)
    assert "needs at least" in text
    label = window.messages.notice
    assert label.text() == text                                 # shown whole, not elided
    assert label.fontMetrics().horizontalAdvance(text) <= label.contentsRect().width()
    assert window.hover_label.isVisible() and window.hover_label.width() > 200   # both have room
    grab = label.grab().toImage()
    tint = grab.pixelColor(grab.width() - 3, grab.height() // 2)
    assert (tint.red(), tint.green(), tint.blue()) == (0xf8, 0xd7, 0xda)       # a refusal's tint


def test_a_saved_notice_names_the_file(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    window.files.save_as(tmp_path / "mine.json")
    assert "Saved" in notice(window) and "mine.json" in notice(window)


def test_the_gallery_selects_what_is_clicked_after_a_wheel_scroll(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """Major 2: a click always selects the item under it; Open stays disabled until then; nothing
    moves when the thumbnails arrive; the right column is not clipped; the description is shown."""
    from app.gallery.gallery import ExamplesGallery

    opened: list[Path] = []
    gallery = ExamplesGallery(opened.append, cache=tmp_path / "cache")
    qtbot.addWidget(gallery)
    gallery.show()
    qtbot.waitExposed(gallery)
    assert not gallery.open_button.isEnabled()
    first = [gallery.list.visualItemRect(gallery.list.item(i)) for i in range(gallery.list.count())]
    qtbot.waitUntil(gallery.thumbnails_done, timeout=60000)
    assert [gallery.list.visualItemRect(gallery.list.item(i)) for i in range(gallery.list.count())] == first
    viewport = gallery.list.viewport()
    columns = {r.left() for r in first}
    assert len(columns) == 4 and max(r.right() for r in first) < viewport.width()
    centre = viewport.rect().center()
    QApplication.sendEvent(viewport, QWheelEvent(centre.toPointF(), viewport.mapToGlobal(centre).toPointF(),
                                                 QPoint(), QPoint(0, -240), Qt.MouseButton.NoButton,
                                                 Qt.KeyboardModifier.NoModifier, Qt.ScrollPhase.NoScrollPhase,
                                                 False))
    qtbot.wait(50)
    item = gallery.list.itemAt(centre)
    assert item is not None
    QTest.mouseClick(viewport, Qt.MouseButton.LeftButton, pos=centre)
    assert gallery.list.selectedItems() == [item] and gallery.open_button.isEnabled()
    assert gallery.description.isVisible() and item.toolTip()[:20] in gallery.description.text()
    gallery.open_button.click()
    assert opened == [Path(item.data(Qt.ItemDataRole.UserRole))]


def test_an_example_opened_with_file_open_is_an_untitled_copy(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Major 3: the shipped file is never the save target, and the unsaved-changes prompt names
    the file it would write."""
    example = EXAMPLES / "weight-five.json"
    before = example.read_bytes()
    assert window.files.open(example)
    assert window.files.path is None and window.windowTitle().startswith("untitled")
    assert "untitled copy" in notice(window)
    window.undo.resetClean()
    del window.files.confirm_discard                  # the real question, as a user meets it
    seen: list[str] = []

    def answer() -> None:
        box = QApplication.activeModalWidget()
        if isinstance(box, QMessageBox):
            seen.append(box.text())
            box.button(QMessageBox.StandardButton.Cancel).click()

    from PyQt6.QtCore import QTimer
    QTimer.singleShot(100, answer)
    assert not window.files.new()
    assert seen and "(untitled)" in seen[0] and "Save As" in seen[0]
    assert example.read_bytes() == before
    window.undo.setClean()


def test_fit_frames_what_is_drawn_not_hidden_control_points(window) -> None:  # type: ignore[no-untyped-def]
    """Major 4: the wiggle example's drawn curves fill the view after opening and after F."""
    from app.scene.projection import world_to_display

    window.files.open(EXAMPLES / "polynomial-wiggle.json")

    def drawn_fraction() -> float:
        window.plotter.render()
        width, height = window.plotter.renderer.GetSize()
        parts = [v.sample_points for v in window.scene.views.values()
                 if v.obj.display.visible and v.obj.display.show_curve]
        xy = world_to_display(window.plotter.renderer, np.vstack(parts))
        span = np.ptp(xy, axis=0)
        return float(max(span[0] / width, span[1] / height))

    assert drawn_fraction() > 0.5
    window.set_view("iso")
    window.plotter.setFocus()
    QTest.keyClick(window, Qt.Key.Key_F)
    assert drawn_fraction() > 0.5


def test_file_new_is_the_seven_point_cubic(window) -> None:  # type: ignore[no-untyped-def]
    """Polish 1."""
    window.table.action("file.new").trigger()
    assert window.doc.object(window.doc.ids()[0]).points3d().shape[0] == 7


def test_the_editor_started_on_a_missing_file_starts_a_design_that_saves_there(qtbot, tmp_path: Path,  # type: ignore[no-untyped-def]
                                                                              monkeypatch) -> None:
    """Minor 17: started from a file manager on a missing path, the user sees a new design for it."""
    from app import main

    monkeypatch.setattr("app.main_window.QSettings", lambda *a: QSettings(str(tmp_path / "s.ini"),
                                                                          QSettings.Format.IniFormat))
    monkeypatch.setattr("app.files.recovery.default_folder", lambda: tmp_path / "recovery")   # no real offers
    target = tmp_path / "new.json"
    window = main.build_editor(str(target))
    qtbot.addWidget(window)
    assert window.files.path == target and "does not exist yet" in notice(window)
    window.files.save()
    assert load_design(target).objects


def test_the_editor_started_on_a_bad_file_shows_why_in_the_window(qtbot, tmp_path: Path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from app import main

    monkeypatch.setattr("app.main_window.QSettings", lambda *a: QSettings(str(tmp_path / "s.ini"),
                                                                          QSettings.Format.IniFormat))
    monkeypatch.setattr("app.files.recovery.default_folder", lambda: tmp_path / "recovery")   # no real offers
    bad = tmp_path / "bad.json"
    bad.write_text("{ not json")
    window = main.build_editor(str(bad))
    qtbot.addWidget(window)
    qtbot.waitUntil(lambda: isinstance(QApplication.activeModalWidget() or window.findChild(QMessageBox),
                                       QMessageBox))
    box = window.findChild(QMessageBox)
    assert box is not None and box.isVisible() and "bad.json" in box.windowTitle()
    assert window.files.path is None and window.doc.ids()              # the default design, untitled
    box.close()


def test_open_recent_names_the_folder_too(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """Polish 2: two files of one name in two folders are told apart."""
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        save_design(load_design(EXAMPLES / "seven-point-cubic.json"), tmp_path / folder / "same.json")
        window.files.open(tmp_path / folder / "same.json")
    recent = next(a.menu() for a in window.table.menus["File"].actions() if a.menu() is not None)
    texts = [a.text() for a in recent.actions()]
    assert texts[0] != texts[1] and str(tmp_path / "b") in texts[0]


def test_a_dragged_point_keeps_its_grab_offset(window) -> None:  # type: ignore[no-untyped-def]
    """Minor 4: a vertical drag in the top view changes y only; the point does not jump to the
    cursor on the first move (x stayed 1, not 0.9989)."""
    from tests.app.conftest import drag, screen_pos

    object_id = window.doc.ids()[0]
    before = window.doc.object(object_id).points3d()[1].copy()
    start = screen_pos(window, before) + QPoint(2, 1)        # pressed a little off the point's centre
    drag(window, start, start + QPoint(0, -40))
    after = window.doc.object(object_id).points3d()[1]
    assert after[0] == before[0] or abs(after[0] - before[0]) < 1e-9 * max(1.0, abs(before[0]))
    assert after[1] > before[1] + 0.1


def test_showing_the_2d_basis_does_not_widen_the_window(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Minor 1: no panel may grow the window (it went from 1280 to 1505 px)."""
    window.resize(1280, 860)
    qtbot.wait(50)
    width = window.width()
    window.load_design(load_design(EXAMPLES / "surface-modes.json"))
    window.table.action("view.basis_2d").trigger()
    qtbot.waitUntil(lambda: window.overlay_ui.basis_2d.shown)
    qtbot.wait(50)
    assert window.width() == width and window.overlay_ui.basis_2d_dock.isVisible()


def test_a_cell_takes_arithmetic_and_names_what_is_not_a_number(window) -> None:  # type: ignore[no-untyped-def]
    """Minor 3: "2*3" typed in a cell is 6; "2*" is refused as not a number (not "nan")."""
    from tests.app.panels.test_table_editing import press_return, start_typing

    table = window.curve_properties.table
    object_id = window.doc.selected_id
    editor = start_typing(table, 1, 0, "2*3")
    press_return(editor)
    assert window.doc.object(object_id).points3d()[1][0] == 6.0
    editor = start_typing(table, 2, 0, "2*")
    press_return(editor)
    error = window.curve_properties.error
    assert error.isVisible() and "not a number" in error.text() and "nan" not in error.text()
    assert window.doc.object(object_id).points3d()[2][0] == 2.0


def test_a_weight_of_zero_is_refused_with_the_reason(window) -> None:  # type: ignore[no-untyped-def]
    """Minor 2: the Weight field puts a weight <= 0 back and says why."""
    window.doc.select(window.doc.selected_id, 3)
    spin = window.curve_properties.weight.spin
    QTest.mouseClick(spin.lineEdit(), Qt.MouseButton.LeftButton)
    spin.setFocus()
    QTest.keyClick(spin, Qt.Key.Key_A, Qt.KeyboardModifier.ControlModifier)
    QTest.keyClicks(spin, "0")
    QTest.keyClick(spin, Qt.Key.Key_Return)
    error = window.curve_properties.error
    assert error.isVisible() and "> 0" in error.text()
    assert window.doc.selected_object().flat_weights()[3] == 1.0


def test_the_hover_line_goes_after_an_edit_that_renumbers_points(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Minor 5: after Elevate Degree the old hovered index names another point: it is cleared."""
    object_id = window.doc.selected_id
    window.scene.hover(object_id, 3)
    assert window.hover_label.full_text().startswith("hover")
    window.table.action("curve.elevate").trigger()
    qtbot.wait(20)
    assert window.scene.hovered is None and not window.hover_label.full_text().startswith("hover")


def test_approximation_unticks_closed_instead_of_keeping_it_hidden(window) -> None:  # type: ignore[no-untyped-def]
    """Minor 10: with Approximate on, Closed is unticked (not ticked and greyed), so unticking
    Approximate later does not make a closed curve nobody asked for; N = every point interpolates."""
    import numpy as np

    from app.fit.fit_settings import FitSettings, fit_points

    panel = window.fit_tool.panel
    panel.closed.setChecked(True)
    panel.approximate.setChecked(True)
    assert not panel.closed.isChecked() and not panel.closed.isEnabled()
    panel.approximate.setChecked(False)
    assert not panel.closed.isChecked() and not panel.settings().closed
    data = np.array([[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 2, 0], [4, 0, 0]], float)
    fit = fit_points(data, FitSettings(3, n_control=5))
    assert fit.max_residual is None and fit.curve == fit_points(data, FitSettings(3)).curve   # the interpolant
