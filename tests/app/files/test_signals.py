"""SIGTERM ends a real editor process (killed by its PID) at any moment, without losing work:
during the start-up "Restore unsaved work?" question (it used to be ignored: the editor ran on,
and the dismissed question deleted the crashed editor's work) and during the unsaved-changes
question (its recovery lock used to go before the answer, so a second editor offered, and could
delete, the running editor's work)."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from core.design.io import load_design, save_design
from core.design.model import CurveObject, Design
from core.geometry.curve import BSplineCurve

pytestmark = pytest.mark.gui
ROOT = Path(__file__).resolve().parents[3]

#: the editor, with each question it asks printed first (so the test knows when to send the signal)
EDITOR = """
import sys
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QMessageBox
import app.main as main

real = QMessageBox.question
def question(*args, **kwargs):
    print("QUESTION", args[1], flush=True)
    return real(*args, **kwargs)
QMessageBox.question = question

if sys.argv[1] == "quit-with-changes":
    build = main.build_editor
    def build_and_quit(file=None):
        window = build(file)
        def change_then_quit():
            import numpy as np
            from app.model.commands import AddObject
            from core.design.model import CurveObject
            from core.geometry.curve import BSplineCurve
            curve = BSplineCurve(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0], [3.0, 1.0], [4.0, 0.0]]), 4)
            window.undo.push(AddObject(window.doc, CurveObject("unsaved", curve), "Add unsaved"))
            window.recovery.autosave()
            print("SLOT", window.recovery.path, flush=True)
            QTimer.singleShot(50, window.close)                 # as File > Quit: asks about the changes
        QTimer.singleShot(300, change_then_quit)
        return window
    main.build_editor = build_and_quit
sys.exit(main.run_editor(sys.argv[2]))
"""


def environment(tmp_path: Path) -> dict[str, str]:
    return dict(os.environ, PYTHONPATH=str(ROOT), XDG_DATA_HOME=str(tmp_path / "data"),
                XDG_CONFIG_HOME=str(tmp_path / "config"))


def recovery_folder(tmp_path: Path) -> Path:
    return tmp_path / "data" / "Knotwork" / "Knotwork" / "recovery"


def design_file(tmp_path: Path) -> Path:
    path = tmp_path / "a.json"
    save_design(Design((CurveObject("c", BSplineCurve(np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0], [4.0, 0.0]]),
                                                      3)),)), path)
    return path


def start(tmp_path: Path, mode: str, path: Path) -> subprocess.Popen[str]:
    log = open(tmp_path / f"{mode}.log", "w")           # a pipe nobody reads would fill and stop the editor
    return subprocess.Popen([sys.executable, "-c", EDITOR, mode, str(path)], env=environment(tmp_path),
                            stdout=subprocess.PIPE, stderr=log, text=True, cwd=tmp_path)


def wait_for_line(process: subprocess.Popen[str], prefix: str) -> str:
    assert process.stdout is not None
    for line in process.stdout:
        if line.startswith(prefix):
            return line.strip()
    raise AssertionError(f"the editor ended before {prefix!r}: exit status {process.wait()}")


def ended(process: subprocess.Popen[str]) -> int:
    try:
        return process.wait(timeout=60)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait()
        raise AssertionError("the editor was still running 60 s after SIGTERM") from None


def crashed_entry(tmp_path: Path) -> Path:
    """Work a crashed editor left: a recovery file and its note, no live lock."""
    folder = recovery_folder(tmp_path)
    folder.mkdir(parents=True)
    dead = subprocess.run(["true"], check=True)
    del dead
    entry = folder / "session-999999-abcdef.json"
    save_design(Design((CurveObject("crashed work", BSplineCurve(np.eye(4)[:, :3] * 2.0, 2)),)), entry, backup=False)
    (folder / "session-999999-abcdef.meta.json").write_text(json.dumps({"pid": 999999, "original": None,
                                                                         "saved_at": time.time()}))
    return entry


def test_sigterm_during_the_restore_question_ends_the_editor_and_keeps_the_crashed_work(tmp_path: Path) -> None:
    entry = crashed_entry(tmp_path)
    editor = start(tmp_path, "plain", design_file(tmp_path))
    try:
        assert wait_for_line(editor, "QUESTION") == "QUESTION Restore unsaved work?"
        editor.send_signal(signal.SIGTERM)
        ended(editor)
    finally:
        if editor.poll() is None:
            editor.kill()
            editor.wait()
    assert entry.exists() and load_design(entry).objects[0].name == "crashed work"   # not discarded
    assert list(recovery_folder(tmp_path).glob("*.lock")) == []


def test_sigterm_during_the_unsaved_question_keeps_the_lock_until_the_end_and_the_work_after(
        tmp_path: Path, qtbot) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtGui import QUndoStack

    from app.files.recovery import Recovery

    editor = start(tmp_path, "quit-with-changes", design_file(tmp_path))
    try:
        slot = Path(wait_for_line(editor, "SLOT").split(" ", 1)[1])
        assert wait_for_line(editor, "QUESTION") == "QUESTION Unsaved changes"
        other = Recovery(QUndoStack(), lambda: Design(()), lambda: None, lambda _: None, recovery_folder(tmp_path))
        assert slot not in [e.path for e in other.pending()]            # a running editor's work is not offered
        editor.send_signal(signal.SIGTERM)
        ended(editor)
    finally:
        if editor.poll() is None:
            editor.kill()
            editor.wait()
    assert slot.exists() and load_design(slot).names() == ["c", "unsaved"]          # the unsaved work, kept
    assert slot in [e.path for e in other.pending()]                                # offered at the next start
    assert list(recovery_folder(tmp_path).glob("*.lock")) == []
