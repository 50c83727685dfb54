"""The echo: every action of the action table, in every state a user meets, with its dialogs
answered both ways, appends the knotwork lines that replayed on the design it started from give
the same design byte for byte — and so do the echoed undos that take it back."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QApplication, QDialog, QFileDialog

from core import BSplineSurface
from core.design.io import load_design
from core.design.model import Design, SurfaceObject
from knotwork.echo import replay, text_of

from ..conftest import EXAMPLES, all_menu_actions

pytestmark = pytest.mark.gui


def _grid() -> SurfaceObject:
    u, v = np.meshgrid(np.arange(4.0), np.arange(5.0), indexing="ij")
    return SurfaceObject("grid", BSplineSurface(np.stack([u, v, 0.2 * u * v], axis=-1), 3))


STATES = {
    "a curve": lambda w: w.load_design(load_design(EXAMPLES / "seven-point-cubic.json")),
    "a surface": lambda w: w.load_design(Design((_grid(),))),
    "a selected point": lambda w: (w.load_design(load_design(EXAMPLES / "seven-point-cubic.json")),
                                   w.doc.select(w.doc.ids()[0], 2)),
    "two curves": lambda w: (w.load_design(load_design(EXAMPLES / "repeated-middle-knot.json")),
                             w.doc.select_objects(w.doc.ids())),
}


def _answer(accept: bool) -> QTimer:
    """Answer each dialog that opens: OK with its defaults (file dialogs: Cancel), or Cancel."""
    def answer() -> None:
        for widget in QApplication.topLevelWidgets():
            if isinstance(widget, QDialog) and widget.isVisible():
                if accept and not isinstance(widget, QFileDialog):
                    widget.accept()
                else:
                    widget.reject()

    timer = QTimer()
    timer.timeout.connect(answer)
    timer.start(40)
    return timer


def _objects(window) -> Design:  # type: ignore[no-untyped-def]
    return Design(window.doc.design().objects)


@pytest.mark.parametrize("state, accept", [(state, True) for state in STATES] + [("a curve", False)],
                         ids=[f"{state}-ok" for state in STATES] + ["a curve-cancel"])
def test_the_echo_of_every_action_replays_to_the_same_design(window, qtbot, state: str, accept: bool) -> None:  # type: ignore[no-untyped-def]
    log, specs = window.console.log, {s.id for s in window.table.specs}
    timer = _answer(accept)
    echoed: dict[str, list[str]] = {}
    try:
        for action in all_menu_actions(window):
            name = action.objectName()
            if name == "file.quit" or name not in specs:
                continue
            STATES[state](window)
            window.undo.clear()
            start, first = _objects(window), len(log.entries)
            action.trigger()
            qtbot.wait(5)
            if action.isCheckable() and action.isChecked():
                action.trigger()
            if window.modelling.dialog is not None:     # a non-modal construction dialog: its OK / Cancel
                (window.modelling.dialog.accept if accept else window.modelling.dialog.reject)()
            entries = log.entries[first:]
            if any(e.kind == "reset" for e in entries):
                continue                                # New / Open / an example: a new starting design
            lines = [line for e in entries for line in log.lines(e)]
            assert text_of(replay(start, lines)) == text_of(_objects(window)), (state, name, lines)
            if lines:
                echoed[name] = lines
            while window.undo.canUndo():
                window.undo.undo()
            lines += [line for e in log.entries[first + len(entries):] for line in log.lines(e)]
            assert text_of(replay(start, lines)) == text_of(_objects(window)), (state, name, lines)
    finally:
        timer.stop()
        for widget in QApplication.topLevelWidgets():
            if widget is not window and widget.isVisible():
                widget.close()
    verbs = {name: lines[0].split("(")[0] for name, lines in echoed.items()}
    if state == "a curve":
        for name, verb in {"curve.elevate": "knotwork.elevate_degree", "curve.reverse": "knotwork.reverse",
                           "curve.bezier": "knotwork.bezier_form", "curve.explode": "knotwork.explode",
                           "edit.duplicate": "knotwork.duplicate", "edit.delete_object": "knotwork.delete"}.items():
            assert verbs.get(name) == verb, (name, verbs)
        if accept:
            assert verbs.get("curve.insert_knot") == "knotwork.insert_knot", verbs
            assert verbs.get("curve.split") == "knotwork.split", verbs
    print(state, accept, sorted(verbs.items()))


def test_a_drag_and_a_weight_are_echoed_as_verbs(window) -> None:  # type: ignore[no-untyped-def]
    """The mouse's commands (here the same commands pushed as a drag's release pushes them)."""
    from app.model.commands import ReplaceObject

    log, doc = window.console.log, window.doc
    object_id, start, first = doc.ids()[0], _objects(window), len(window.console.log.entries)
    obj = doc.object(object_id)
    moved = obj.with_points([2, 3], obj.points3d()[[2, 3]] + np.array([0.125, -0.5, 0.0]))
    window.undo.push(ReplaceObject(doc, object_id, obj, moved, "Move 2 points"))
    weighted = moved.with_point_weights([4], [1.1])
    for _ in range(3):                                      # wheel notches merge into one step
        window.undo.push(ReplaceObject(doc, object_id, doc.object(object_id), weighted, "Weight", merge_key=("w", 4)))
        weighted = weighted.with_point_weights([4], [weighted.flat_weights()[4] * 1.1])
    lines = [line for e in log.entries[first:] for line in log.lines(e)]
    assert lines[0] == 'knotwork.move_points("seed cubic", [2, 3], (0.125, -0.5, 0.0))'
    assert lines[1].startswith('knotwork.set_weight("seed cubic", [4], ') and len(lines) == 2
    assert text_of(replay(start, lines)) == text_of(_objects(window))
