"""The modelling dialogs are non-modal, so their live preview follows the source curves while a
user drags them (The last editor part), through the user's path: the Loft dialog opened
from its menu QAction stays open beside the view; a control point of a source curve is dragged
with the mouse in the view; the preview is recomputed from the moved curve (it passes through
it, as an independent loft of the moved curves does, 1e-12); OK adds the surface as ONE undo
step on top of the drag's own step; Cancel takes the preview away and adds nothing; deleting a
source curve (Edit › Delete Object) closes the dialog and takes the preview away."""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from app.modelling.dialog import ConstructionDialog
from core import BSplineCurve, loft
from core.design.model import CurveObject
from tests.app.conftest import drag, notice, screen_pos
from tests.app.modelling.test_from_curves import load

U = np.linspace(0, 1, 33)


def apart() -> list[CurveObject]:
    """Three sections that do not overlap in the top view (so a press picks one of them)."""
    x = np.linspace(0, 4, 6)
    return [CurveObject(f"s{k}", BSplineCurve(np.c_[x, 1.6 * k + 0.3 * np.sin(x + k), np.full(6, 0.5 * k)], 3))
            for k in range(3)]


def open_loft(window: Any) -> ConstructionDialog:
    window.table.action("surface.from.loft").trigger()
    dialog = window.modelling.dialog
    assert isinstance(dialog, ConstructionDialog) and dialog.isVisible() and not dialog.isModal()
    return dialog


def drag_middle_point(window: Any, qtbot: Any, object_id: int) -> np.ndarray:
    """Drag control point 2 of the curve 50 px up the screen; the point's offset."""
    window.plotter.render()
    before = window.doc.object(object_id).curve.control_points[2].copy()
    start = screen_pos(window, before)
    drag(window, start, start + QPoint(0, -50), steps=6)
    qtbot.wait(20)                                         # the dialog's coalesced recompute runs
    return window.doc.object(object_id).curve.control_points[2] - before


def test_the_preview_follows_a_dragged_source_and_ok_is_one_undo_step(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, apart())
    dialog = open_loft(window)
    first = window.doc.preview.surface
    runs = dialog.recomputes
    moved = drag_middle_point(window, qtbot, ids[1])
    assert np.linalg.norm(moved) > 0.2 and window.undo.count() == 1              # the drag: its own step
    assert dialog.isVisible() and dialog.recomputes > runs
    preview = window.doc.preview.surface
    curves = [window.doc.object(i).curve for i in ids]
    reference, v = loft(curves, 3, with_parameters=True)
    np.testing.assert_allclose(preview.evaluate(U, [v[1]])[:, 0], curves[1].evaluate(U), atol=1e-12)
    np.testing.assert_allclose(preview.evaluate(U, U), reference.evaluate(U, U), atol=1e-12)
    assert np.max(np.abs(preview.evaluate(U, U) - first.evaluate(U, U))) > 0.05    # it changed with the drag
    QTest.mouseClick(dialog.ok_button, Qt.MouseButton.LeftButton)
    assert window.modelling.dialog is None and window.doc.preview is None
    assert window.undo.count() == 2 and len(window.doc.ids()) == 4                 # ONE step for the loft
    np.testing.assert_allclose(window.doc.selected_object().surface.evaluate(U, U), reference.evaluate(U, U),
                               atol=1e-12)
    window.undo.undo()
    assert window.doc.ids() == ids and window.doc.object(ids[1]).curve == curves[1]    # the drag stays
    window.undo.undo()
    assert window.doc.object(ids[1]).curve != curves[1]


def test_cancel_after_a_drag_takes_the_preview_away_and_adds_nothing(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, apart())
    dialog = open_loft(window)
    drag_middle_point(window, qtbot, ids[0])
    assert window.doc.preview is not None and window.scene.preview.actor is not None
    QTest.mouseClick(dialog.buttons.button(dialog.buttons.StandardButton.Cancel), Qt.MouseButton.LeftButton)
    assert window.modelling.dialog is None and window.doc.preview is None
    assert window.doc.ids() == ids and window.undo.count() == 1


def test_deleting_a_source_curve_closes_the_dialog(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, apart())
    dialog = open_loft(window)
    assert window.doc.preview is not None
    window.doc.select_objects([ids[2]])
    window.table.action("edit.delete_object").trigger()
    assert ids[2] not in window.doc.ids()
    assert not dialog.isVisible() and window.modelling.dialog is None and window.doc.preview is None
    assert "s2 is no longer in the design" in notice(window)
    assert window.undo.count() == 1                                              # the delete; nothing of the dialog's
    window.undo.undo()
    assert window.doc.ids() == ids and not window.undo.canUndo()


def test_a_second_command_cancels_the_open_dialog(window) -> None:  # type: ignore[no-untyped-def]
    load(window, apart())
    first = open_loft(window)
    second = open_loft(window)
    assert not first.isVisible() and second.isVisible() and window.modelling.dialog is second
    second.reject()
    assert window.doc.preview is None and window.undo.count() == 0
