"""Crash recovery with short intervals: autosave after idle (bounded by a deadline), one slot per
running editor, a killed editor's work offered and restored, the offer kept while the question
is open, two editors side by side."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from PyQt6.QtGui import QUndoCommand, QUndoStack

from app.files.recovery import Recovery
from core.design.examples import EXAMPLES
from core.design.io import DesignFileError, load_design
from core.design.model import Design

ROOT = Path(__file__).resolve().parents[3]
HELIX = EXAMPLES["helix.json"]()
CUBIC = EXAMPLES["seven-point-cubic.json"]()

CHILD = textwrap.dedent("""
    import os, sys
    from pathlib import Path
    os.environ["QT_QPA_PLATFORM"] = "offscreen"
    from PyQt6.QtGui import QGuiApplication, QUndoCommand, QUndoStack
    app = QGuiApplication([])
    from app.files.recovery import Recovery
    from core.design.examples import EXAMPLES
    undo = QUndoStack()
    recovery = Recovery(undo, EXAMPLES["helix.json"], lambda: Path(sys.argv[2]), print, Path(sys.argv[1]),
                        idle_ms=20, max_delay_ms=100)
    undo.push(QUndoCommand("change"))
    app.exec()
""")


def make_recovery(folder: Path, design: Design = CUBIC, path: Path | None = None,
                  idle_ms: int = 30, max_delay_ms: int = 150) -> tuple[Recovery, QUndoStack, list[str]]:
    undo = QUndoStack()
    notes: list[str] = []
    recovery = Recovery(undo, lambda: design, lambda: path, notes.append, folder, idle_ms=idle_ms,
                        max_delay_ms=max_delay_ms)
    return recovery, undo, notes


def start_child(folder: Path, original: Path) -> subprocess.Popen[bytes]:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.Popen([sys.executable, "-c", CHILD, str(folder), str(original)], cwd=ROOT, env=env)


def wait_for_file(qtbot, folder: Path, suffix: str = ".json") -> Path:  # type: ignore[no-untyped-def]
    """The first file of the folder named ``session-*<suffix>`` (the design file by default)."""
    def found() -> list[Path]:
        return [p for p in folder.glob(f"session-*{suffix}") if suffix != ".json" or not p.name.endswith(".meta.json")]
    qtbot.waitUntil(lambda: bool(found()), timeout=30_000)
    return found()[0]


def test_autosave_follows_changes_and_a_clean_stack_removes_it(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    recovery, undo, _ = make_recovery(tmp_path)
    assert not recovery.autosave() and not recovery.path.exists()            # nothing unsaved
    undo.push(QUndoCommand("change"))
    assert not recovery.path.exists()                                        # not at once: after idle
    qtbot.waitUntil(recovery.path.exists, timeout=5_000)
    assert load_design(recovery.path) == CUBIC
    undo.undo()                                                              # clean again
    assert not recovery.path.exists()


def test_a_steady_stream_of_changes_is_still_saved_by_the_deadline(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    recovery, undo, _ = make_recovery(tmp_path, idle_ms=400, max_delay_ms=100)
    pushes = 0
    while not recovery.path.exists() and pushes < 500:
        undo.push(QUndoCommand("change"))                                    # each restarts the idle timer
        pushes += 1
        qtbot.wait(10)
    assert recovery.path.exists()             # the idle timer alone would never have fired


def test_killed_editor_is_offered_with_its_file_name_and_restored(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    folder = tmp_path / "recovery"
    child = start_child(folder, tmp_path / "my-design.json")
    try:
        wait_for_file(qtbot, folder, ".meta.json")
        recovery, _, _ = make_recovery(folder)
        assert recovery.pending() == []                                      # its editor still runs
    finally:
        child.send_signal(signal.SIGKILL)
        child.wait()
    (entry,) = recovery.pending()
    assert entry.pid == child.pid and entry.name == "my-design.json"
    design, original = recovery.claim(entry)
    assert design == HELIX and original == (tmp_path / "my-design.json").resolve()
    assert recovery.pending() == [] and recovery.path.exists()               # now this editor's slot


def test_the_offer_survives_a_slow_answer_and_declining_deletes_it(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    folder = tmp_path / "recovery"
    child = start_child(folder, tmp_path / "a.json")
    wait_for_file(qtbot, folder, ".meta.json")
    child.send_signal(signal.SIGKILL)
    child.wait()
    recovery, undo, _ = make_recovery(folder)
    (entry,) = recovery.pending()
    undo.push(QUndoCommand("change"))                                        # the user works meanwhile
    qtbot.wait(600)                                                          # several idle and deadline periods
    undo.undo()
    qtbot.wait(100)
    assert entry.path.exists() and recovery.pending() == [entry]
    recovery.discard(entry)                                                  # the answer: No
    assert recovery.pending() == [] and not entry.path.exists()
    assert not list(folder.glob(f"session-{child.pid}-*"))


def test_an_editor_that_died_clean_leaves_nothing_behind(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    folder = tmp_path / "recovery"
    child = start_child(folder, tmp_path / "a.json")
    path = wait_for_file(qtbot, folder)
    child.send_signal(signal.SIGKILL)
    child.wait()
    path.unlink()                                                            # as if it had been clean
    recovery, _, _ = make_recovery(folder)
    assert recovery.pending() == []
    assert not list(folder.glob(f"session-{child.pid}-*"))                  # its lock and note removed


def test_two_running_editors_never_offer_each_others_work(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    first, undo_a, _ = make_recovery(tmp_path, HELIX)
    second, undo_b, _ = make_recovery(tmp_path, CUBIC)
    undo_a.push(QUndoCommand("a"))
    undo_b.push(QUndoCommand("b"))
    qtbot.waitUntil(lambda: first.path.exists() and second.path.exists(), timeout=5_000)
    assert first.path != second.path
    assert first.pending() == [] and second.pending() == []
    assert load_design(first.path) == HELIX and load_design(second.path) == CUBIC
    first.close()
    assert not first.path.exists() and second.path.exists()


def test_an_unreadable_recovery_is_kept_when_it_cannot_be_restored(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    stale = tmp_path / "session-999999999-abcdef.json"
    stale.write_text("{ not json")
    recovery, _, _ = make_recovery(tmp_path)
    (entry,) = recovery.pending()
    with pytest.raises(DesignFileError):
        recovery.claim(entry)
    assert stale.exists()


def test_failed_autosave_is_reported_not_raised(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    blocker = tmp_path / "file"
    blocker.write_text("")
    recovery, undo, notes = make_recovery(blocker / "recovery")              # a folder inside a file
    undo.push(QUndoCommand("change"))
    assert not recovery.autosave()
    assert notes and notes[0].startswith("Autosave failed")


def test_the_window_keeps_unsaved_work_until_it_is_saved(window, qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    recovery = window.recovery
    recovery.idle.setInterval(30)
    window.curve_properties.degree.setValue(2)
    qtbot.waitUntil(recovery.path.exists, timeout=5_000)
    assert load_design(recovery.path).objects == window.doc.design().objects
    window.files.save_as(tmp_path / "saved.json")                            # saving clears the copy
    assert not recovery.path.exists()


def test_an_editor_ended_by_sigterm_keeps_its_work_and_leaves_no_lock(qtbot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """``terminate()`` (the SIGTERM handler) writes the unsaved work for the next
    start (its recovery file stays) and removes the lock."""
    folder = tmp_path / "recovery"
    recovery, undo, _ = make_recovery(folder)
    undo.push(QUndoCommand("change"))
    recovery.autosave()
    lock = recovery.own.companion(".lock")
    assert lock.exists()
    recovery.terminate()
    assert not lock.exists() and recovery.path.exists() and load_design(recovery.path) == CUBIC
