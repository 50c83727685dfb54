"""File › Import… reads off the GUI thread: the window answers (a drag moves a point) while OCCT
loops on a hostile IGES file, the progress dialog is not modal and its Cancel stops the read at
once (the reader's process is killed). File › Export… leaves no dialog behind once written."""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, QTimer
from PyQt6.QtWidgets import QApplication, QProgressDialog, QPushButton

from tests.app.conftest import drag, screen_pos

pytestmark = pytest.mark.gui
HOSTILE = Path(__file__).resolve().parents[2] / "data" / "hostile"
DATA = Path(__file__).resolve().parents[2] / "data" / "occt"


def visible_progress() -> list[QProgressDialog]:
    return [w for w in QApplication.topLevelWidgets() if isinstance(w, QProgressDialog) and w.isVisible()]


def live_children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and fields[0] != "Z":
                found.append(int(entry.name))
    return found


def test_an_endless_import_leaves_the_window_usable_and_cancel_stops_it(window, qtbot, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    from core.exchange import occt_reader, occt_worker

    # the importer refuses this file at once (its real 1.0D400 overflows); without that check OCCT
    # loops on it for ever, which is the read this test needs
    monkeypatch.setattr(occt_reader, "precheck", lambda path, fmt: None)

    object_id = window.doc.selected_id
    before = window.doc.object(object_id)
    run = window.exchange.start_import(HOSTILE / "iges-line-real-1D400-over60s.igs")
    assert run is not None
    qtbot.waitUntil(lambda: bool(visible_progress()), timeout=10_000)
    (progress,) = visible_progress()
    assert not progress.isModal() and QApplication.activeModalWidget() is None
    server = occt_worker.SERVER.pid
    qtbot.waitUntil(lambda: server is not None and bool(live_children(server)), timeout=60_000)
    reader = live_children(server)
    assert not run.finished                                      # OCCT is still looping on the file

    start = screen_pos(window, before.curve.control_points[3])
    window.activateWindow()
    drag(window, start, start + QPoint(0, -60))                  # the view answers meanwhile
    moved = window.doc.object(object_id).curve.control_points[3]
    assert moved[1] > before.curve.control_points[3][1] + 0.1
    assert not run.finished

    (button,) = progress.findChildren(QPushButton)
    assert button.text() == "Cancel"
    button.click()
    qtbot.waitUntil(lambda: run.finished, timeout=10_000)
    assert not visible_progress()
    assert all(pid not in live_children(server) for pid in reader)   # the reader's process was killed
    assert "cancelled" in window.messages.notice.full_text()
    assert list(window.doc.ids()) == [object_id]                  # nothing imported
    assert window.undo.undoText() != "Import iges-line-real-1D400-over60s.igs"


def test_a_refused_import_says_one_plain_line(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    ids = list(window.doc.ids())
    assert window.exchange.import_path(HOSTILE / "empty.igs") == 0
    text = window.messages.notice.full_text()
    assert "not a readable IGES file" in text and "\n" not in text and "OpenCASCADE" not in text
    assert list(window.doc.ids()) == ids


def test_an_import_while_another_runs_is_refused_and_the_first_still_lands(window, qtbot, tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    first = window.exchange.start_import(DATA / "circle.igs")
    assert first is not None
    assert window.exchange.start_import(DATA / "line.igs") is None
    assert "still being read" in window.messages.notice.full_text()
    assert first.wait(60_000)
    assert len(list(window.doc.ids())) == 2 and window.undo.undoText() == "Import circle.igs"


@pytest.mark.parametrize("suffix", [".3dm", ".step", ".igs"])
def test_an_export_through_the_menu_leaves_no_dialog_on_screen(window, qtbot, monkeypatch, tmp_path, suffix) -> None:  # type: ignore[no-untyped-def]
    if suffix != ".3dm":
        pytest.importorskip("OCP")
    else:
        pytest.importorskip("rhino3dm")
    from app.exchange import dialogs

    out = tmp_path / f"design{suffix}"
    monkeypatch.setattr(dialogs, "ask_export_path", lambda parent, folder: (str(out), ""))
    window.table.action("file.export").trigger()
    assert out.exists()
    end = time.monotonic() + 1.5                                  # past the dialog's 400 ms minimum duration
    while time.monotonic() < end:
        QApplication.processEvents()
        time.sleep(0.02)
    assert not visible_progress()
    assert QApplication.activeModalWidget() is None
    assert np.isfinite(window.doc.object(window.doc.selected_id).curve.control_points).all()


def test_a_long_export_runs_off_the_gui_thread_and_cancel_keeps_the_older_file(  # type: ignore[no-untyped-def]
        window, qtbot, monkeypatch, tmp_path) -> None:
    """A slow writer (its progress reported, its file written atomically): the progress bar
    follows it, the window answers meanwhile, and Cancel leaves the older file as it was."""
    from app.exchange import dialogs
    from core.exchange.common import write_atomically

    out = tmp_path / "design.stl"
    out.write_text("older")
    steps: list[float] = []

    def slow_export(design, path, name=None, tolerance=None, svg=None, progress=None):  # type: ignore[no-untyped-def]
        for k in range(2000):
            steps.append(k / 2000)
            if progress is not None and not progress(k / 2000):
                break
            time.sleep(0.01)
        write_atomically(Path(path), lambda tmp: tmp.write_text("newer"))
        raise AssertionError("not reached: the write is cancelled")

    monkeypatch.setattr(dialogs, "export_design", slow_export)
    run = window.exchange.start_export(out)
    assert run is not None
    qtbot.waitUntil(lambda: bool(visible_progress()) and visible_progress()[0].value() > 0, timeout=20_000)
    (progress,) = visible_progress()
    assert not progress.isModal() and progress.maximum() == 100
    ticks: list[int] = []
    timer = QTimer()
    timer.timeout.connect(lambda: ticks.append(1))
    timer.start(10)
    qtbot.waitUntil(lambda: len(ticks) >= 20, timeout=20_000)      # the GUI thread's own timer runs meanwhile
    timer.stop()
    assert not run.finished
    (button,) = progress.findChildren(QPushButton)
    button.click()
    qtbot.waitUntil(lambda: run.finished, timeout=20_000)
    assert out.read_text() == "older" and not list(tmp_path.glob(".knotwork-*"))
    assert "cancelled" in window.messages.notice.full_text() and not visible_progress()
