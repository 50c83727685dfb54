"""Started without a file, the editor reopens the design file it had open when it last closed
(the window, docks and recent files came back, the design did not); a new untitled design is
not remembered, and a remembered file that is gone gives the default design."""
from __future__ import annotations

from pathlib import Path

import pytest
from PyQt6.QtCore import QSettings

from core.design.io import load_design, save_design
from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve

pytestmark = pytest.mark.gui


@pytest.fixture
def editor(monkeypatch, tmp_path: Path):  # type: ignore[no-untyped-def]
    from app import main

    settings_file = tmp_path / "s.ini"
    monkeypatch.setattr("app.main_window.QSettings", lambda *a: QSettings(str(settings_file),
                                                                          QSettings.Format.IniFormat))
    monkeypatch.setattr("app.files.recovery.default_folder", lambda: tmp_path / "recovery")   # no real offers
    return main.build_editor


def test_the_last_design_is_reopened(editor, qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bracket.json"
    save_design(Design((CurveObject("bracket", BSplineCurve([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]], 2)),)), path)
    first = editor(str(path))
    qtbot.addWidget(first)
    first.close()
    second = editor(None)
    qtbot.addWidget(second)
    assert second.files.path == path.resolve()
    assert second.current_design().objects == load_design(path).objects
    second.table.action("file.new").trigger()                  # untitled: nothing to reopen next time
    second.files.confirm_discard = lambda: True
    second.close()
    third = editor(None)
    qtbot.addWidget(third)
    assert third.files.path is None and third.doc.object(third.doc.ids()[0]).name == "seed cubic"


def test_a_remembered_file_that_is_gone_gives_the_default(editor, qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "gone.json"
    save_design(Design((CurveObject("gone", BSplineCurve([[0.0, 0.0], [1.0, 1.0]], 1)),)), path)
    first = editor(str(path))
    qtbot.addWidget(first)
    first.close()
    path.unlink()
    second = editor(None)
    qtbot.addWidget(second)
    assert second.files.path is None and second.doc.ids()
