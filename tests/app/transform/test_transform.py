"""The Transform dock through the user's path: Edit › Transform › Move… (etc.) puts the keyboard
in the dock, the values are typed (arithmetic allowed) and Apply maps the selection exactly, as
one undo step; bad values say why beside the form and change nothing."""
from __future__ import annotations

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication

from core.design.io import load_design
from core.geometry.points import pad3
from tests.app.conftest import EXAMPLES


def _type_fields(window, mode: str, values: list[str]) -> None:  # type: ignore[no-untyped-def]
    """Trigger Edit › Transform › mode…, type each value into the focused field then Tab on."""
    window.table.action(f"edit.transform.{mode.lower()}").trigger()
    QApplication.processEvents()
    for k, text in enumerate(values):
        field = QApplication.focusWidget()
        assert field is not None and field.parent() is not None
        field.selectAll()
        QTest.keyClicks(field, text)
        if k + 1 < len(values):
            QTest.keyClick(field, Qt.Key.Key_Tab)


def _apply(window) -> None:  # type: ignore[no-untyped-def]
    QTest.mouseClick(window.transform_tool.panel.apply_button, Qt.MouseButton.LeftButton)


def _samples(obj) -> np.ndarray:  # type: ignore[no-untyped-def]
    g = obj.geometry
    if len(obj.directions) == 1:
        lo, hi = g.domain
        return pad3(g.evaluate(np.linspace(lo, hi, 41)))
    (u0, u1), (v0, v1) = g.domain
    return g.evaluate(np.linspace(u0, u1, 9), np.linspace(v0, v1, 7)).reshape(-1, 3)


def test_move_typed_with_arithmetic_moves_the_curve_exactly_in_one_step(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    before = window.doc.object(object_id)
    _type_fields(window, "Move", ["1/2", "sqrt(2)", "2*3"])
    assert window.transform_tool.dock.isVisible()
    _apply(window)
    after = window.doc.object(object_id)
    offset = np.array([0.5, np.sqrt(2.0), 6.0])
    np.testing.assert_allclose(_samples(after), _samples(before) + offset, atol=1e-12)
    np.testing.assert_array_equal(after.curve.weights, before.curve.weights)
    np.testing.assert_array_equal(after.curve.knots, before.curve.knots)
    assert window.undo.count() == 1
    window.undo.undo()
    assert window.doc.object(object_id) == before


def test_relative_entry_counts_from_the_last_value(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    before = window.doc.object(object_id)
    _type_fields(window, "Move", ["1", "0", "0"])
    _apply(window)
    _type_fields(window, "Move", ["+0.5"])
    _apply(window)
    assert window.transform_tool.panel.fields["dx"].text() == "1.5"
    np.testing.assert_allclose(_samples(window.doc.object(object_id))[:, 0], _samples(before)[:, 0] + 2.5,
                               atol=1e-12)
    assert window.undo.count() == 2


def test_rotate_several_objects_about_the_origin_is_one_undo_step(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "degrees-1-2-3.json"))
    ids = window.doc.ids()
    assert len(ids) >= 2
    window.doc.select_objects(ids)
    before = {i: window.doc.object(i) for i in ids}
    panel = window.transform_tool.panel
    panel.pivot.setCurrentText("Origin")
    _type_fields(window, "Rotate", ["30+15"])             # the angle field has the focus first
    _apply(window)
    c, s = np.cos(np.pi / 4), np.sin(np.pi / 4)
    rz = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    for i in ids:
        np.testing.assert_allclose(_samples(window.doc.object(i)), _samples(before[i]) @ rz.T, atol=1e-12)
    assert window.undo.count() == 1
    window.undo.undo()
    assert all(window.doc.object(i) == before[i] for i in ids)


def test_scale_selected_points_about_their_centre_moves_only_them(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select_points(object_id, (2, 3, 4))
    before = window.doc.object(object_id).curve.control_points.copy()
    _type_fields(window, "Scale", ["3"])
    _apply(window)
    after = window.doc.object(object_id).curve.control_points
    chosen = before[[2, 3, 4]]
    centre = 0.5 * (chosen.min(axis=0) + chosen.max(axis=0))
    np.testing.assert_allclose(after[[2, 3, 4]], centre + 3 * (chosen - centre), atol=1e-12)
    np.testing.assert_array_equal(np.delete(after, [2, 3, 4], 0), np.delete(before, [2, 3, 4], 0))


def test_mirror_a_surface_in_a_plane_through_a_typed_point(window) -> None:  # type: ignore[no-untyped-def]
    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    before = window.doc.object(object_id)
    panel = window.transform_tool.panel
    panel.pivot.setCurrentText("Point")
    panel.fields["pivot z"].setText("1")
    _type_fields(window, "Mirror", ["0", "0", "2"])
    _apply(window)
    expected = _samples(before) * np.array([1, 1, -1]) + np.array([0, 0, 2])
    np.testing.assert_allclose(_samples(window.doc.object(object_id)), expected, atol=1e-12)


def test_zero_scale_and_zero_normal_are_refused_beside_the_field(window) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    design = window.doc.design()
    panel = window.transform_tool.panel
    _type_fields(window, "Scale", ["2-2"])
    _apply(window)
    assert "factor" in panel.error.text() and "zero" in panel.error.text()
    assert panel.fields["factor"].styleSheet()
    _type_fields(window, "Mirror", ["0", "0", "0"])
    _apply(window)
    assert "normal" in panel.error.text() and "zero" in panel.error.text()
    _type_fields(window, "Move", ["1 +* 2"])
    _apply(window)
    assert panel.error.text().startswith("dx:")
    assert window.doc.design() == design and window.undo.count() == 0


def test_transform_actions_are_greyed_out_without_a_selection(window) -> None:  # type: ignore[no-untyped-def]
    window.doc.select(None)
    assert not window.table.action("edit.transform.move").isEnabled()
    window.doc.select(window.doc.ids()[0])
    assert window.table.action("edit.transform.move").isEnabled()
