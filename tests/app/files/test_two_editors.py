"""Two editors on one file: the second to save is told the file changed on disk since it opened
it, and offered to reload it, save as another file, or overwrite; nobody's curve is lost
silently. The other editor is a second process (and, for the dialog, a second controller)."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PyQt6.QtCore import QSettings, QTimer
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QApplication, QMainWindow, QMessageBox

from app.files.controller import FileController
from app.messages import Messages
from app.model.commands import AddObject
from app.model.document import Document
from core.design.io import load_design, save_design
from core.design.model import Camera, CurveObject, Design
from core.geometry.curve import BSplineCurve

pytestmark = pytest.mark.gui
ROOT = Path(__file__).resolve().parents[3]

#: the other editor, in a process of its own: open the file, add a curve, save (as Save does)
OTHER_EDITOR = """
import sys
import numpy as np
from dataclasses import replace
from core.design.io import load_design, save_design
from core.design.model import CurveObject
from core.geometry.curve import BSplineCurve
design = load_design(sys.argv[1])
for k in range(int(sys.argv[2])):
    curve = BSplineCurve(np.array([[0.0, k], [1.0, k + 0.5], [2.0, k]]), 2)
    design = replace(design, objects=design.objects + (CurveObject(f"{sys.argv[3]} {k}", curve),))
save_design(design, sys.argv[1])
"""


class FakeView:
    def camera(self) -> Camera | None:  # type: ignore[override]
        return None

    def view_size(self) -> tuple[int, int]:
        return (100, 100)

    def screenshot(self, path: Path, scale: int, transparent: bool) -> None:
        raise OSError("no view")


def editor(tmp_path: Path, name: str) -> tuple[FileController, Document, QUndoStack, QMainWindow]:
    window = QMainWindow()
    doc, undo = Document(), QUndoStack()
    settings = QSettings(str(tmp_path / f"{name}.ini"), QSettings.Format.IniFormat)
    files = FileController(doc, undo, window, settings, FakeView(), Messages(window))
    return files, doc, undo, window


def add_curve(doc: Document, undo: QUndoStack, name: str) -> None:
    curve = BSplineCurve(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]), 2)
    undo.push(AddObject(doc, CurveObject(name, curve), f"Add {name}"))


def names(path: Path) -> list[str]:
    return [o.name for o in load_design(path).objects]


@pytest.fixture
def shared_file(tmp_path: Path) -> Path:
    path = tmp_path / "a.json"
    save_design(Design((CurveObject("first", BSplineCurve(np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 1.0]]), 2)),)),
                path)
    return path


def other_editor_saves(path: Path, curves: int, name: str) -> None:
    subprocess.run([sys.executable, "-c", OTHER_EDITOR, str(path), str(curves), name], check=True, timeout=120,
                   env=dict(os.environ, PYTHONPATH=str(ROOT)))


def test_a_save_over_a_file_another_process_saved_asks_first(qtbot, tmp_path: Path, shared_file: Path) -> None:  # type: ignore[no-untyped-def]
    files, doc, undo, window = editor(tmp_path, "one")
    assert files.open_path(shared_file)
    add_curve(doc, undo, "mine")
    other_editor_saves(shared_file, 2, "theirs")                    # the other editor saves first
    asked: list[Path] = []
    files.ask_changed_on_disk = lambda path: asked.append(path) or "cancel"    # type: ignore[method-assign]
    assert not files.save()
    assert asked == [shared_file]
    assert names(shared_file) == ["first", "theirs 0", "theirs 1"]             # their work is still there
    assert not undo.isClean()                                                  # and ours is unsaved, not lost

    files.ask_changed_on_disk = lambda path: "save_as"                         # type: ignore[method-assign]
    other = tmp_path / "mine.json"
    files.save_as = lambda path=None: files.save_to(other)                     # type: ignore[method-assign]
    assert files.save()
    assert names(other) == ["first", "mine"] and names(shared_file) == ["first", "theirs 0", "theirs 1"]


def test_reload_takes_the_other_editors_design_and_overwrite_replaces_it(qtbot, tmp_path: Path,  # type: ignore[no-untyped-def]
                                                                      shared_file: Path) -> None:
    files, doc, undo, window = editor(tmp_path, "one")
    assert files.open_path(shared_file)
    add_curve(doc, undo, "mine")
    other_editor_saves(shared_file, 1, "theirs")
    files.ask_changed_on_disk = lambda path: "reload"                          # type: ignore[method-assign]
    assert not files.save()
    assert [doc.object(i).name for i in doc.ids()] == ["first", "theirs 0"] and undo.isClean()

    add_curve(doc, undo, "mine")
    assert files.save()                                       # nothing changed since the reload: no question
    assert names(shared_file) == ["first", "theirs 0", "mine"]
    other_editor_saves(shared_file, 1, "later")
    add_curve(doc, undo, "again")
    files.ask_changed_on_disk = lambda path: "overwrite"                       # type: ignore[method-assign]
    assert files.save()
    assert names(shared_file) == ["first", "theirs 0", "mine", "again"]         # the user chose to replace it


def test_a_touched_file_with_the_same_bytes_is_not_a_change(qtbot, tmp_path: Path, shared_file: Path) -> None:  # type: ignore[no-untyped-def]
    files, doc, undo, window = editor(tmp_path, "one")
    assert files.open_path(shared_file)
    add_curve(doc, undo, "mine")
    os.utime(shared_file, ns=(1, 1))                                           # the time changes, the bytes not
    files.ask_changed_on_disk = lambda path: pytest.fail("asked about a file that did not change")  # type: ignore[method-assign]
    assert files.save()


def test_two_editors_the_second_sees_the_question_and_keeps_both(qtbot, tmp_path: Path, shared_file: Path) -> None:  # type: ignore[no-untyped-def]
    """Two controllers, as two windows: the first saves one curve, the second (with two curves
    of its own) is asked through the real dialog and saves as another file."""
    first, doc1, undo1, _ = editor(tmp_path, "one")
    second, doc2, undo2, _ = editor(tmp_path, "two")
    assert first.open_path(shared_file) and second.open_path(shared_file)
    add_curve(doc1, undo1, "one's")
    assert first.save()
    add_curve(doc2, undo2, "two's a")
    add_curve(doc2, undo2, "two's b")
    seen: list[str] = []

    def answer() -> None:
        box = QApplication.activeModalWidget()
        if isinstance(box, QMessageBox):
            seen.append(box.text())
            (button,) = [b for b in box.buttons() if b.text() == "Save As…"]
            button.click()
        else:
            QTimer.singleShot(20, answer)

    QTimer.singleShot(20, answer)
    other = tmp_path / "two.json"
    second.save_as = lambda path=None: second.save_to(other)                   # type: ignore[method-assign]
    assert second.save()
    assert seen and "a.json was changed on disk since you opened it" in seen[0]
    assert names(shared_file) == ["first", "one's"]
    assert names(other) == ["first", "two's a", "two's b"]
