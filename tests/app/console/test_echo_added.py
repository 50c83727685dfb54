"""The echo of the commands that add objects is a verb, not the exact data: each kind of the Add
menu (its QAction, as a person picks it) echoes as ``knotwork.add_curve`` / ``add_surface``;
Edit › Paste of objects copied in this editor echoes as ``knotwork.duplicate(original, name=…,
index=…)``, a paste of design text from elsewhere as the add verbs with the data, x y z lines
as ``append_points`` or a new curve; each replays on the starting design to the same design."""
from __future__ import annotations

import pytest
from PyQt6.QtCore import QTimer
from PyQt6.QtGui import QAction, QGuiApplication
from PyQt6.QtWidgets import QApplication, QDialog

from core.design.io import load_design
from core.design.model import Design
from knotwork.echo import replay, text_of

from ..conftest import EXAMPLES, menu_actions

pytestmark = pytest.mark.gui


def _objects(window) -> Design:  # type: ignore[no-untyped-def]
    return Design(window.doc.design().objects)


def _echo(window, qtbot, run) -> tuple[Design, list[str]]:  # type: ignore[no-untyped-def]
    window.undo.clear()
    start, first = _objects(window), len(window.console.log.entries)
    run()
    qtbot.wait(5)
    log = window.console.log
    lines = [line for e in log.entries[first:] for line in log.lines(e)]
    assert text_of(replay(start, lines)) == text_of(_objects(window)), lines
    return start, lines


def _accept_dialogs() -> QTimer:
    def answer() -> None:
        for widget in QApplication.topLevelWidgets():
            if isinstance(widget, QDialog) and widget.isVisible():
                widget.accept()

    timer = QTimer()
    timer.timeout.connect(answer)
    timer.start(40)
    return timer


def test_every_kind_of_the_add_menu_echoes_an_add_verb(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    timer = _accept_dialogs()
    seen: dict[str, str] = {}
    try:
        for action in menu_actions(window, "Add"):
            name = action.objectName()
            if not name.startswith("add."):
                continue
            _, lines = _echo(window, qtbot, action.trigger)
            assert lines, name
            assert all("add_object" not in line and "replace_object" not in line for line in lines), (name, lines)
            seen[name] = lines[0].split("(")[0]
    finally:
        timer.stop()
    assert seen["add.curve"] == "knotwork.add_curve"
    assert any(verb == "knotwork.add_surface" for verb in seen.values()), seen
    assert len(seen) >= 8, seen


def test_a_paste_of_an_object_copied_here_is_a_duplicate(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    doc = window.doc
    doc.select_objects(doc.ids()[:1])
    window.findChild(QAction, "edit.copy").trigger()
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.paste").trigger)
    assert lines == ['knotwork.duplicate("seed cubic", name="seed cubic 2")'], lines      # lands right after it
    window.load_design(load_design(EXAMPLES / "repeated-middle-knot.json"))
    first, second = (doc.object(i).name for i in doc.ids())
    doc.select_objects(doc.ids())
    window.findChild(QAction, "edit.copy").trigger()
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.paste").trigger)
    assert lines == ['with knotwork.step("Paste 2 objects"):',
                     f'    knotwork.duplicate("{first}", name="{first} 2", index=2)',
                     f'    knotwork.duplicate("{second}", name="{second} 2", index=3)'], lines


def test_a_paste_of_design_text_from_elsewhere_is_the_add_verb(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    """Another program's (or another editor's) objects: their data is the only source."""
    from app.clipboard.feature import objects_text
    from core import BSplineCurve
    from core.design.model import CurveObject

    text = objects_text([CurveObject("foreign", BSplineCurve([[0.0, 0.0, 1.0], [1.0, 2.0, 0.5], [3.0, 0.25, 0.0]], 2))])
    QGuiApplication.clipboard().setText(text)
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.paste").trigger)
    assert len(lines) == 1 and lines[0].startswith(
        'knotwork.add_curve([[0.0, 0.0, 1.0], [1.0, 2.0, 0.5], [3.0, 0.25, 0.0]], 2, name="foreign"'), lines


def test_pasted_points_are_appended_points_or_a_new_curve(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    doc = window.doc
    QGuiApplication.clipboard().setText("4.5 1 0\n5.5 -0.25 0\n")
    doc.select_objects(doc.ids()[:1])
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.paste").trigger)
    assert lines == ['knotwork.append_points("seed cubic", [[4.5, 1.0, 0.0], [5.5, -0.25, 0.0]])'], lines
    doc.select_objects([])
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.paste").trigger)
    assert len(lines) == 1 and lines[0].startswith("knotwork.add_curve("), lines


def test_deleting_or_cutting_control_points_echoes_delete_points(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    doc = window.doc
    object_id = doc.ids()[0]
    doc.select(object_id, 2)
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.delete_points").trigger)
    assert lines == ['knotwork.delete_points("seed cubic", [2])'], lines
    doc.select(object_id, 3)
    _, lines = _echo(window, qtbot, window.findChild(QAction, "edit.cut").trigger)
    assert lines == ['knotwork.delete_points("seed cubic", [3])'], lines
