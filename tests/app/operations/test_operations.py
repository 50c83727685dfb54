"""The Curve and Surface menus' operations (app.operations) driven through the QActions of their
declared table on a Document and QUndoStack (no 3-D view): dialogs are answered as a user would,
each applied operation is one undo step, a refused one changes nothing."""
from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

import numpy as np
import pytest
from PyQt6.QtCore import QTimer
from PyQt6.QtGui import QUndoStack
from PyQt6.QtWidgets import QApplication, QInputDialog, QMainWindow, QMessageBox, QWidget

from app.actions import ActionSpec, ActionTable
from app.edit.constructions import add_construction
from app.model.document import Document
from app.operations.dialogs import ValueDialog
from app.operations.feature import operation_specs
from app.operations.operations import Operations
from core import BSplineCurve
from core.construct.conics import flat_grid
from core.design.model import CurveObject, Design, SurfaceObject

SEVEN = np.array([[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 2, 0], [4, -1, 0], [5, 2, 0], [6, 0, 0]], float)


class Harness:
    def __init__(self, qtbot: Any) -> None:
        self.parent = QMainWindow()
        qtbot.addWidget(self.parent)
        self.doc = Document(Design((CurveObject("wave", BSplineCurve(SEVEN, 3)),)))
        self.undo = QUndoStack()
        self.messages: list[str] = []
        self.ops = Operations(self.doc, self.undo, self.messages.append, self.parent)
        constructions = [ActionSpec(f"add.{kind}", "Add", kind, lambda k=kind: add_construction(
            self.doc, self.undo, self.messages.append, self.parent, k)) for kind in ("natural", "hermite",
                                                                                 "catmull_rom", "four")]
        self.table = ActionTable(self.parent, self.doc, operation_specs(self.ops) + constructions)

    @property
    def curve(self) -> BSplineCurve:
        obj = self.doc.selected_object()
        assert isinstance(obj, CurveObject)
        return obj.curve

    def trigger(self, key: str, *answers: Callable[[QWidget], None]) -> None:
        """Trigger an action, answering the modal dialogs it opens in order."""
        pending = list(answers)

        def poll() -> None:
            dialog = QApplication.activeModalWidget()
            if dialog is None:
                QTimer.singleShot(5, poll)
                return
            pending.pop(0)(dialog)
            if pending:
                QTimer.singleShot(5, poll)

        if pending:
            QTimer.singleShot(0, poll)
        self.table.action(key).trigger()
        assert not pending, "a dialog that was to be answered never opened"


def number(value: float | str, times: int = 1) -> Callable[[QWidget], None]:
    """Type ``value`` into the value field (and the multiplicity), then press OK."""
    def answer(dialog: QWidget) -> None:
        assert isinstance(dialog, ValueDialog)
        dialog.field.setText(str(value))
        dialog.times.setValue(times)
        ok = dialog.buttons.button(dialog.buttons.StandardButton.Ok)
        if not ok.isEnabled():                  # refused: close it, so the test fails instead of hanging
            dialog.reject()
            raise AssertionError(dialog.reason.text())
        ok.click()
    return answer


def item(text: str) -> Callable[[QWidget], None]:
    def answer(dialog: QWidget) -> None:
        assert isinstance(dialog, QInputDialog)
        assert text in dialog.comboBoxItems()
        dialog.setTextValue(text)
        dialog.accept()
    return answer


def button(which: QMessageBox.StandardButton) -> Callable[[QWidget], None]:
    def answer(dialog: QWidget) -> None:
        assert isinstance(dialog, QMessageBox)
        dialog.button(which).click()
    return answer


OK, CANCEL = QMessageBox.StandardButton.Ok, QMessageBox.StandardButton.Cancel


@pytest.fixture
def harness(qtbot: Any) -> Iterator[Harness]:
    yield Harness(qtbot)


def same_shape(a: BSplineCurve, b: BSplineCurve) -> bool:
    u = np.linspace(*a.domain, 501)
    return bool(np.allclose(a.evaluate(u), b.evaluate(u), atol=1e-12))


def test_insert_knot_at_a_typed_value_is_one_undo_step(harness: Harness) -> None:
    before = harness.curve
    harness.trigger("curve.insert_knot", number(0.3))
    assert np.count_nonzero(harness.curve.knots == 0.3) == 1 and same_shape(before, harness.curve)
    assert harness.undo.count() == 1 and harness.undo.undoText() == "Insert knot 0.3"
    harness.undo.undo()
    assert harness.curve == before


def test_knot_removal_shows_the_deviation_and_is_refused_above_the_tolerance(harness: Harness) -> None:
    before = harness.curve
    harness.trigger("curve.remove_knot", item("0.5"), button(OK))            # warning box: refused
    assert harness.curve == before and harness.undo.count() == 0
    assert "refused" in harness.messages[-1] and "deviation" not in harness.messages[-1]
    shown = float(harness.messages[-2].split("up to ")[1].split(" ")[0])
    assert shown > harness.ops.tolerance
    harness.trigger("curve.tolerance", number(10.0))
    harness.trigger("curve.remove_knot", item("0.5"), button(CANCEL))        # asked, declined
    assert harness.curve == before and harness.undo.count() == 0
    harness.trigger("curve.remove_knot", item("0.5"), button(OK))
    after = harness.curve
    assert after.control_points.shape[0] == 6 and 0.5 not in after.knots
    u = np.linspace(0, 1, 20001)
    measured = float(np.linalg.norm(after.evaluate(u) - before.evaluate(u), axis=1).max())
    assert measured == pytest.approx(shown, rel=1e-2)
    assert harness.undo.count() == 1 and "deviation" in harness.undo.undoText()


def test_elevate_and_reduce_degree(harness: Harness) -> None:
    before = harness.curve
    harness.trigger("curve.elevate")
    assert harness.curve.degree == 4 and same_shape(before, harness.curve)
    harness.trigger("curve.reduce")            # back to 3: no deviation, applied without a question
    assert harness.curve.degree == 3 and same_shape(before, harness.curve)
    assert harness.undo.count() == 2
    harness.trigger("curve.reduce", button(OK))                  # a real reduction: above 1e-3, refused
    assert harness.curve.degree == 3 and harness.undo.count() == 2


def test_split_makes_two_objects_in_one_undo_step(harness: Harness) -> None:
    before = harness.curve
    harness.trigger("curve.split", number(0.4))
    ids = harness.doc.ids()
    assert len(ids) == 2 and harness.undo.count() == 1
    left = harness.doc.object(ids[0])
    right = harness.doc.object(ids[1])
    assert isinstance(left, CurveObject) and isinstance(right, CurveObject)
    assert left.curve.domain == (0.0, 0.4) and right.curve.domain == (0.4, 1.0)
    assert right.name != left.name
    u = np.linspace(0.4, 1.0, 101)
    np.testing.assert_allclose(right.curve.evaluate(u), before.evaluate(u), atol=1e-12)
    harness.undo.undo()
    assert len(harness.doc.ids()) == 1 and harness.curve == before


def test_decompose_and_reverse_keep_the_shape(harness: Harness) -> None:
    before = harness.curve
    harness.trigger("curve.bezier")
    assert harness.curve.control_points.shape[0] == 4 * 3 + 1 and same_shape(before, harness.curve)
    harness.trigger("curve.reverse")
    u = np.linspace(0, 1, 101)
    np.testing.assert_allclose(harness.curve.evaluate(u), before.evaluate(1 - u), atol=1e-12)
    assert harness.undo.count() == 2


@pytest.mark.parametrize("key", ["add.natural", "add.hermite", "add.catmull_rom", "add.four"])
def test_add_constructions_pass_through_the_selected_points(harness: Harness, key: str) -> None:
    harness.trigger(key)
    assert len(harness.doc.ids()) == 2 and harness.undo.count() == 1
    added = harness.doc.selected_object()
    assert isinstance(added, CurveObject) and added.name != "wave"
    through = SEVEN[:4] if key == "add.four" else SEVEN
    distances = np.linalg.norm(added.curve.evaluate(np.linspace(0, 1, 20001))[:, None] - through[None], axis=2)
    assert distances.min(axis=0).max() < 1e-3                   # every data point lies on the curve
    harness.undo.undo()
    assert len(harness.doc.ids()) == 1


def test_curve_actions_are_disabled_for_a_surface(harness: Harness) -> None:
    harness.doc.load(Design((SurfaceObject("grid", flat_grid()),)))
    assert not harness.table.action("curve.insert_knot").isEnabled()
    assert harness.table.action("surface.insert_knot.u").isEnabled()
    assert harness.table.action("curve.tolerance").isEnabled()
    harness.table.action("curve.insert_knot").trigger()              # greyed out: does nothing
    assert harness.undo.count() == 0


def test_insert_knot_takes_a_multiplicity_and_keeps_the_typed_value_exactly(harness: Harness) -> None:
    """1/3 typed is the float 1/3, not 0.333333."""
    before = harness.curve
    harness.trigger("curve.insert_knot", number("1/3", times=2))
    assert np.count_nonzero(harness.curve.knots == 1 / 3) == 2 and same_shape(before, harness.curve)
    assert harness.undo.count() == 1


def test_surface_knot_work_in_u_and_v_is_one_step_each(harness: Harness) -> None:
    """Insert (with multiplicity), remove and reduce along u or v, from the menu."""
    harness.doc.load(Design((SurfaceObject("grid", flat_grid()),)))
    surface = harness.doc.selected_object().surface
    harness.trigger("surface.insert_knot.v", number(0.25, times=2))
    after = harness.doc.selected_object().surface
    assert np.count_nonzero(after.directions[1].knots == 0.25) == 2
    u = np.linspace(0, 1, 7)
    np.testing.assert_allclose(after.evaluate(u, u), surface.evaluate(u, u), atol=1e-12)
    harness.trigger("surface.remove_knot.v", item("0.25"))          # exact: applied without asking
    again = harness.doc.selected_object().surface
    assert np.count_nonzero(again.directions[1].knots == 0.25) == 1
    harness.trigger("surface.elevate.u")
    harness.trigger("surface.reduce.u")
    assert harness.doc.selected_object().surface.directions[0].degree == surface.directions[0].degree
    assert harness.undo.count() == 4


def test_explode_makes_one_object_per_bezier_segment_in_one_step(harness: Harness) -> None:
    """The segments as separate objects, each its own colour."""
    before = harness.curve
    harness.trigger("curve.explode")
    ids = harness.doc.ids()
    assert len(ids) == 4 and harness.undo.count() == 1
    pieces = [harness.doc.object(i) for i in ids]
    assert len({p.display.color for p in pieces}) == 4
    for piece in pieces:
        low, high = piece.curve.domain
        u = np.linspace(low, high, 21)
        assert piece.curve.degree == 3 and piece.curve.control_points.shape[0] == 4
        np.testing.assert_allclose(piece.curve.evaluate(u), before.evaluate(u), atol=1e-12)
    harness.undo.undo()
    assert len(harness.doc.ids()) == 1 and harness.curve == before
