"""Memory between runs: a second window reading the first one's settings file gets
its size, dock layout, view toggles and last folder back; View › Reset Layout undoes a layout;
the History dock goes back to a clicked line."""
from __future__ import annotations

from pathlib import Path

import numpy as np
from PyQt6.QtCore import QSettings, Qt
from PyQt6.QtTest import QTest

from app.model.commands import ReplaceObject
from core.design.io import load_design
from tests.app.conftest import EXAMPLES


def _window(qtbot, ini: Path, tmp_path: Path):  # type: ignore[no-untyped-def]
    from app.main_window import MainWindow

    w = MainWindow(QSettings(str(ini), QSettings.Format.IniFormat), recovery_folder=tmp_path / "recovery")
    qtbot.addWidget(w)
    w.files.confirm_discard = lambda: True
    w.load_design(load_design(EXAMPLES / "seven-point-cubic.json"))
    w.show()
    qtbot.waitExposed(w)
    return w


def _dock(window, title: str):  # type: ignore[no-untyped-def]
    return next(d for d in window.docks + [window.findChild(type(window.docks[0]), "History")]
                if d is not None and d.objectName() == title)


def test_a_second_run_gets_the_layout_toggles_and_folder_back(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    ini = tmp_path / "knotwork.ini"
    first = _window(qtbot, ini, tmp_path)
    first.resize(1000, 700)
    qtbot.waitUntil(lambda: first.width() == 1000)
    _dock(first, "Basis functions").hide()
    first.table.action("view.history").trigger()              # the History dock shown
    grid = first.table.action("view.grid")
    assert grid.isChecked()                                   # the ground grid is on from the start
    grid.trigger()
    (tmp_path / "designs").mkdir()
    first.files.save_as(tmp_path / "designs" / "kept.json")
    first.close()
    assert ini.exists()

    second = _window(qtbot, ini, tmp_path)                    # a new window on that file: the next run
    qtbot.waitUntil(lambda: second.width() == 1000)
    assert (second.width(), second.height()) == (1000, 700)
    assert not _dock(second, "Basis functions").isVisible()
    assert _dock(second, "History").isVisible()
    assert not second.table.action("view.grid").isChecked() and second.viewport is not None   # kept off
    assert Path(second.files.folder()) == (tmp_path / "designs").resolve()
    second.undo.setClean()


def test_reset_layout_puts_the_docks_and_size_back(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    size = (window.width(), window.height())
    basis = _dock(window, "Basis functions")
    assert basis.isVisible()
    basis.hide()
    window.resize(1100, 760)
    qtbot.waitUntil(lambda: window.width() == 1100)
    window.table.action("view.reset_layout").trigger()
    qtbot.waitUntil(lambda: (window.width(), window.height()) == size)
    assert basis.isVisible()


def test_history_click_goes_back_to_that_line(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    start = window.doc.object(object_id).curve.control_points.copy()
    window.table.action("view.history").trigger()
    for k in range(3):                                         # three undoable moves, by the user's path
        window.doc.select(object_id, k)
        obj = window.doc.object(object_id)
        window.undo.push(ReplaceObject(window.doc, object_id, obj,
                                       obj.with_points([k], obj.points3d()[[k]] + 1.0), f"Move {k}"))
    view = window.history
    qtbot.waitUntil(view.isVisible)
    index = view.model().index(1, 0)                           # row 0 is "<opened>", row 1 the first move
    QTest.mouseClick(view.viewport(), Qt.MouseButton.LeftButton, pos=view.visualRect(index).center())
    assert window.undo.index() == 1
    now = window.doc.object(object_id).curve.control_points
    np.testing.assert_array_equal(now[1:], start[1:])
    np.testing.assert_array_equal(now[0], start[0] + 1.0)
