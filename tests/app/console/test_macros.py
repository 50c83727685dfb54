"""Macros and Tools › Run Script…: the echoed lines recorded between Start and Stop replay the
session's edits on the design it started from — through Run Script as one undo step, and through
``knotwork run`` without a window; a failing script is named by its line and leaves the design
as it was."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from app.cli import main
from app.model.commands import ReplaceObject
from core.design.io import dumps, load_design, save_design
from core.design.model import Design

from ..conftest import EXAMPLES

pytestmark = pytest.mark.gui


def _objects(window) -> str:  # type: ignore[no-untyped-def]
    return dumps(Design(window.doc.design().objects))


def _edit(window) -> None:  # type: ignore[no-untyped-def]
    """A session's edits from the menus, a drag's command and a panel's rename."""
    window.operations.insert_knot(0, 0.3, 2)
    window.operations.elevate(0)
    object_id = window.doc.ids()[0]
    obj = window.doc.object(object_id)
    moved = obj.with_points([1], obj.points3d()[[1]] + np.array([0.0, 0.75, 0.0]))
    window.undo.push(ReplaceObject(window.doc, object_id, obj, moved, "Move point 1"))
    window.operations.split(0, 0.5)
    window.undo.undo()
    window.undo.redo()


def test_a_recorded_macro_replays_in_the_editor_and_from_the_command_line(window, tmp_path: Path,
                                                                          capsys: pytest.CaptureFixture[str]) -> None:  # type: ignore[no-untyped-def]
    start = load_design(EXAMPLES / "seven-point-cubic.json")
    window.console.start_recording()
    _edit(window)
    macro = tmp_path / "macro.py"
    text = window.console.stop_recording(macro)
    assert macro.read_text() == text
    assert 'knotwork.insert_knot("seed cubic", 0.3, multiplicity=2)' in text and "knotwork.undo()" in text
    assert 'knotwork.split("seed cubic", 0.5)' in text and "knotwork.move_points(" in text
    edited = _objects(window)

    save_design(start, tmp_path / "start.json")
    assert main(["run", str(macro), str(tmp_path / "start.json"), "-o", str(tmp_path / "out.json")]) == 0
    assert dumps(Design(load_design(tmp_path / "out.json").objects)) == edited

    window.load_design(start)
    window.undo.clear()
    assert window.console.run_script(macro)
    assert _objects(window) == edited
    assert window.undo.count() == 1 and window.undo.undoText() == "Run macro.py"
    window.undo.undo()
    assert _objects(window) == dumps(Design(start.objects))


def test_a_failing_script_names_its_line_and_changes_nothing(window, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    script = tmp_path / "bad.py"
    script.write_text('knotwork.insert_knot("seed cubic", 0.3)\nprint("half way")\n'
                      'knotwork.elevate_degree("seed", 2)\n')
    before, count = _objects(window), window.undo.count()
    assert not window.console.run_script(script)
    out = window.console.widget.text()
    assert "half way" in out
    assert "bad.py, line 3: ObjectNameError: object: no object named 'seed'" in out
    assert 'knotwork.elevate_degree("seed", 2)' in out
    assert _objects(window) == before and window.undo.count() == count
