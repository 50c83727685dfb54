"""The curve the editor starts with and the one File › New makes carry the same name and colour."""
from __future__ import annotations

from pathlib import Path

import pytest
from PyQt6.QtCore import QSettings

from core.design.examples import SEED_CURVE_NAME

pytestmark = pytest.mark.gui


def _only_curve(window):  # type: ignore[no-untyped-def]
    ids = window.doc.ids()
    assert len(ids) == 1
    return window.doc.object(ids[0])


def test_start_up_and_file_new_name_the_seven_point_cubic_alike(qtbot, tmp_path: Path,  # type: ignore[no-untyped-def]
                                                                 monkeypatch) -> None:
    from app import main

    monkeypatch.setattr("app.main_window.QSettings", lambda *a: QSettings(str(tmp_path / "s.ini"),
                                                                          QSettings.Format.IniFormat))
    monkeypatch.setattr("app.files.recovery.default_folder", lambda: tmp_path / "recovery")
    window = main.build_editor(None)                 # the start-up path: no file, no remembered design
    qtbot.addWidget(window)
    started = _only_curve(window)
    assert started.name == SEED_CURVE_NAME
    window.files.confirm_discard = lambda: True
    window.table.action("file.new").trigger()        # File › New, as from the menu
    made = _only_curve(window)
    assert made.name == started.name == SEED_CURVE_NAME
    assert made.display.color == started.display.color
    assert made.points3d().tolist() == started.points3d().tolist()
    window.undo.setClean()
