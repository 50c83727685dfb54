"""The Python console on the open design: its verbs give the documents the GUI's commands give,
one undo step each; refusals are the same one-line errors and change nothing; completion and
history; the console is built only when first shown."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QSettings, Qt
from PyQt6.QtTest import QTest

from core.design.io import dumps

pytestmark = pytest.mark.gui


def _text(window) -> str:  # type: ignore[no-untyped-def]
    return dumps(window.doc.design())


def _gui_then_console(window, gui, line: str) -> None:  # type: ignore[no-untyped-def]
    """The GUI command and the console line give the same document, one undo step each."""
    console = window.console.show()
    start, count = _text(window), window.undo.index()
    gui()
    by_gui = _text(window)
    assert by_gui != start and window.undo.index() == count + 1
    window.undo.undo()
    assert _text(window) == start
    console.run_line(line)
    assert _text(window) == by_gui, console.text()[-600:]
    assert window.undo.index() == count + 1
    window.undo.undo()
    assert _text(window) == start


def test_the_console_is_built_only_when_first_shown(window) -> None:  # type: ignore[no-untyped-def]
    import sys

    assert window.console.widget is None and window.console.dock.isHidden()
    assert window.console.dock.widget() is None
    window.table.action("view.console").trigger()
    assert window.console.widget is not None and window.console.dock.isVisible()
    assert "knotwork" in sys.modules


@pytest.mark.parametrize("gui, line", [
    (lambda w: w.operations.insert_knot(0, 0.3, 1), 'knotwork.insert_knot("seed cubic", 0.3)'),
    (lambda w: w.operations.insert_knot(0, 0.625, 2), 'knotwork.insert_knot("seed cubic", 0.625, multiplicity=2)'),
    (lambda w: w.operations.elevate(0), 'knotwork.elevate_degree("seed cubic")'),
    (lambda w: w.operations.reverse(0), 'knotwork.reverse("seed cubic")'),
    (lambda w: w.operations.decompose(0), 'knotwork.bezier_form("seed cubic")'),
    (lambda w: w.operations.split(0, 0.4), 'knotwork.split("seed cubic", 0.4)'),
    (lambda w: w.operations.explode(0), 'knotwork.explode("seed cubic")'),
    (lambda w: w.table.action("edit.duplicate").trigger(), 'knotwork.duplicate("seed cubic")'),
    (lambda w: w.table.action("edit.delete_object").trigger(), 'knotwork.delete("seed cubic")'),
])
def test_console_and_gui_commands_give_the_same_documents(window, gui, line: str) -> None:  # type: ignore[no-untyped-def]
    _gui_then_console(window, lambda: gui(window), line)


def test_a_refusal_is_one_clear_line_and_changes_nothing(window) -> None:  # type: ignore[no-untyped-def]
    console = window.console.show()
    start, count = _text(window), window.undo.count()
    console.run_line('knotwork.insert_knot("seed cubic", 5.0)')
    console.run_line('knotwork.set_weight("seed cubic", 2, -1)')
    out = console.text()
    assert "ParameterError: value: must lie in the domain [0.0, 1.0], got 5.0" in out
    assert "WeightError: weights[2]: must be finite and > 0, got -1.0" in out
    assert "Traceback" not in out
    assert _text(window) == start and window.undo.count() == count


def test_a_console_change_is_drawn_and_undone_as_a_menu_command(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    console = window.console.show()
    object_id = window.doc.ids()[0]
    console.run_line('knotwork.move_points("seed cubic", [3], (0.5, 0, 0))')
    view = window.scene.views[object_id]
    np.testing.assert_array_equal(np.asarray(view.points_mesh.points)[3], window.doc.object(object_id).points3d()[3])
    assert window.undo.undoText() == "Move point 3"
    window.table.action("edit.undo").trigger()
    np.testing.assert_array_equal(np.asarray(view.points_mesh.points), window.doc.object(object_id).points3d())


def test_a_block_in_one_step_and_the_namespace(window) -> None:  # type: ignore[no-untyped-def]
    console = window.console.show()
    window.doc.select(window.doc.ids()[0], 2)
    console.run("with knotwork.step('two knots'):\n    knotwork.insert_knot(selection.current, 0.3)\n"
                "    knotwork.insert_knot(selection.current, 0.6)\n"
                "print(selection.points, len(doc.ids()), core.MAX_DEGREE)")
    assert window.undo.undoText() == "two knots" and window.undo.count() == 1
    assert "[2] 1 10" in console.text()
    assert window.doc.object(window.doc.ids()[0]).curve.knots.size == 11 + 2


def test_tab_completes_and_history_survives_a_restart(window, tmp_path) -> None:  # type: ignore[no-untyped-def]
    console = window.console.show()
    console.input.setText("knotwork.insert_kn")
    QTest.keyClick(console.input, Qt.Key.Key_Tab)
    assert console.input.text() == "knotwork.insert_knot("
    console.input.setText("knotwork.names()")
    QTest.keyClick(console.input, Qt.Key.Key_Return)
    assert "['seed cubic']" in console.text()
    from app.console.widget import ConsoleWidget

    settings = QSettings(window.settings.fileName(), QSettings.Format.IniFormat)
    again = ConsoleWidget({}, console.interpreter.session, settings)
    again.walk_history(-1)
    assert again.input.text() == "knotwork.names()"
    again.deleteLater()


def test_the_editors_start_loads_neither_the_console_nor_knotwork(qtbot, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Start-up does not grow: a fresh editor, built and shown, has not imported the console's
    widget, the interpreter's modules or the knotwork package (they come with F12)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    probe = ("import sys\nfrom app.main import application, build_editor\napp = application()\n"
             "window = build_editor(None)\nwindow.show()\nfor _ in range(50): app.processEvents()\n"
             "print(*(m in sys.modules for m in ('knotwork', 'app.console.widget', 'code', 'rlcompleter')))\n"
             "window.console.show()\nprint(*(m in sys.modules for m in ('knotwork', 'app.console.widget')))\n"
             "window.files.confirm_discard = lambda: True\nwindow.close()\n")
    root = Path(__file__).resolve().parents[3]
    # settings of its own: a layout saved with the console open opens it at the start, as it should
    env = dict(os.environ, QT_QPA_PLATFORM="xcb", XDG_CONFIG_HOME=str(tmp_path), XDG_DATA_HOME=str(tmp_path))
    done = subprocess.run([sys.executable, "-c", probe], cwd=root, env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split()[-6:] == ["False", "False", "False", "False", "True", "True"]
