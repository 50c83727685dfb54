"""The Document and the commands on their own (no window, no view): signals fire only on a
real change, the document works out which points moved, commands undo and redo exactly."""
from __future__ import annotations

from dataclasses import replace

from PyQt6.QtGui import QUndoStack

from app.model.commands import AddObject, RemoveObject, ReplaceObject
from app.model.document import Document
from core.design.examples import SEVEN
from core.design.model import CurveObject, Design, with_point, with_weight
from core.geometry.curve import BSplineCurve


def _recorder(doc: Document) -> list[tuple]:
    events: list[tuple] = []
    for aspect in ("geometry", "display", "name"):
        getattr(doc, f"{aspect}_changed").connect(lambda i, a=aspect: events.append(("changed", i, a)))
    doc.points_moved.connect(lambda i, keys: events.append(("moved", i, keys)))
    doc.selection_changed.connect(lambda: events.append(("selection",)))
    return events


def test_signals_fire_only_on_a_real_change_and_name_the_moved_points(qapp) -> None:  # type: ignore[no-untyped-def]
    curve = CurveObject("c", BSplineCurve(SEVEN, 3))
    doc = Document(Design((curve,)))
    (object_id,) = doc.ids()
    events = _recorder(doc)
    assert not doc.set_object(object_id, CurveObject("c", BSplineCurve(SEVEN, 3)))    # equal value
    assert events == []
    doc.set_object(object_id, with_weight(with_point(curve, 4, [1.0, 1.0, 0.0]), 6, 3.0))
    assert events == [("moved", object_id, [4, 6])]
    events.clear()
    doc.set_object(object_id, doc.object(object_id).with_geometry(doc.object(object_id).curve.with_degree(2)))
    assert events == [("changed", object_id, "geometry")]
    events.clear()
    doc.set_object(object_id, replace(doc.object(object_id), name="renamed"))
    assert events == [("changed", object_id, "name")]


def test_selection_of_several_points_is_kept_valid(qapp) -> None:  # type: ignore[no-untyped-def]
    doc = Document(Design((CurveObject("c", BSplineCurve(SEVEN, 3)),)))
    (object_id,) = doc.ids()
    doc.select(object_id, 2)
    doc.toggle_point(object_id, 6)
    doc.toggle_point(object_id, 5)
    assert doc.selected_points == (2, 6, 5) and doc.selected_point == 5
    doc.toggle_point(object_id, 6)
    assert doc.selected_points == (2, 5)
    events = _recorder(doc)
    doc.select_points(object_id, [2, 5], 5)                  # the same selection: no signal
    assert events == []
    shorter = doc.object(object_id).with_geometry(BSplineCurve(SEVEN[:5], 3))
    doc.set_object(object_id, shorter)                       # point 5 is gone: dropped from the selection
    assert doc.selected_points == (2,) and doc.selected_point == 2           # the one left is current


def test_commands_undo_and_redo_exactly(qapp) -> None:  # type: ignore[no-untyped-def]
    doc, undo = Document(Design((CurveObject("c", BSplineCurve(SEVEN, 3)),))), QUndoStack()
    (object_id,) = doc.ids()
    first = doc.design()
    old = doc.object(object_id)
    undo.push(ReplaceObject(doc, object_id, old, with_point(old, 3, [0.0, 9.0, 0.0]), "Move point 3"))
    undo.push(AddObject(doc, CurveObject("d", BSplineCurve(SEVEN[:4], 3)), "Add curve"))
    added = doc.selected_id
    undo.push(RemoveObject(doc, object_id))
    assert doc.ids() == [added]
    while undo.canUndo():
        undo.undo()
    assert doc.design() == first
    while undo.canRedo():
        undo.redo()
    assert doc.ids() == [added] and doc.object(added).name == "d"


def test_wheel_steps_on_one_weight_merge_into_one_command(qapp) -> None:  # type: ignore[no-untyped-def]
    doc, undo = Document(Design((CurveObject("c", BSplineCurve(SEVEN, 3)),))), QUndoStack()
    (object_id,) = doc.ids()
    for step in range(1, 4):
        old = doc.object(object_id)
        undo.push(ReplaceObject(doc, object_id, old, with_weight(old, 2, 1.1 ** step), "Weight of point 2",
                                merge_key=("wheel", object_id, 2)))
    assert undo.count() == 1
    undo.undo()
    assert doc.object(object_id).curve.weights[2] == 1.0


def test_several_objects_are_selected_with_the_current_one_last(qapp) -> None:  # type: ignore[no-untyped-def]
    doc = Document(Design(tuple(CurveObject(f"c{k}", BSplineCurve(SEVEN + k, 3)) for k in range(3))))
    a, b, c = doc.ids()
    assert doc.selected_ids == (a,) and doc.selected_id == a
    events = _recorder(doc)
    doc.select_objects([c, a])
    assert doc.selected_ids == (c, a) and doc.selected_id == a and events == [("selection",)]
    doc.select_objects([c, a])                       # the same selection: no signal
    assert events == [("selection",)]
    doc.select(c, 2)                                 # a point of a selected object keeps the others
    assert doc.selected_ids == (a, c) and doc.selected_point == 2
    doc.select(b, None)                              # an object outside the selection replaces it
    assert doc.selected_ids == (b,)
    doc.select_objects([a, b, c], current=b)
    doc.remove_object(a)
    assert doc.selected_ids == (c, b) and doc.selected_id == b
    doc.select_objects([])
    assert doc.selected_ids == () and doc.selected_id is None
