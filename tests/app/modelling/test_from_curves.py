"""Modelling in the editor, through the user's path: curves selected, the Surface › From Curves or
Curve-menu action triggered from the window's table, its dialog answered by typing into its
fields, OK pressed. Results are checked against exact invariants (a loft passes through its
sections, every point of a revolution lies at its profile's radius, Coons boundaries equal the
curves), each command is one undo step, Cancel and a refused input change nothing, and the live
preview is over the scene exactly while the dialog is open."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
import pytest
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QApplication, QCheckBox, QComboBox, QLineEdit, QSpinBox, QWidget

from app.modelling.dialog import ConstructionDialog
from core import BSplineCurve, closest_point, continuity, loft, reverse
from core.design.model import CurveObject, Design
from core.geometry.points import pad3
from tests.app.conftest import notice

Answer = Callable[[ConstructionDialog], None]


def sections() -> list[CurveObject]:
    x = np.linspace(0, 4, 6)
    return [CurveObject(f"s{k}", BSplineCurve(np.c_[x, 0.4 * np.sin(x + k), np.full(6, 1.5 * k)], 3))
            for k in range(3)]


def load(window: Any, objects: list[CurveObject]) -> list[int]:
    window.load_design(Design(tuple(objects)))
    window.undo.clear()
    ids = window.doc.ids()
    window.doc.select_objects(ids)
    return ids


def type_into(dialog: ConstructionDialog, key: str, text: str) -> None:
    """Replace a field's text as a person does: select it all, type."""
    widget = dialog.findChild(QWidget, key)
    assert widget is not None, key
    if isinstance(widget, QSpinBox):
        edit = widget.lineEdit()
        assert edit is not None
        edit.selectAll()
        QTest.keyClicks(widget, text)
    elif isinstance(widget, QComboBox):
        widget.setCurrentText(text)
    elif isinstance(widget, QCheckBox):
        QTest.mouseClick(widget, Qt.MouseButton.LeftButton)
    else:
        assert isinstance(widget, QLineEdit)
        widget.selectAll()
        QTest.keyClicks(widget, text)


def ok(dialog: ConstructionDialog) -> None:
    if not dialog.ok_button.isEnabled():        # refused: close it so the test fails instead of hanging
        reason = dialog.reason.text()
        dialog.reject()
        raise AssertionError(reason)
    QTest.mouseClick(dialog.ok_button, Qt.MouseButton.LeftButton)


def trigger(window: Any, action_id: str, answer: Answer) -> list[str]:
    """Trigger the action and answer the (non-modal) dialog it leaves open beside the view; a
    dialog the answer leaves open is cancelled."""
    window.table.action(action_id).trigger()
    dialog = window.modelling.dialog
    assert isinstance(dialog, ConstructionDialog) and dialog.isVisible() and not dialog.isModal(), action_id
    try:
        answer(dialog)
    finally:
        if dialog.isVisible():
            dialog.reject()
    return []


def preview_shown(window: Any) -> bool:
    return window.doc.preview is not None and window.scene.preview.actor is not None


def test_loft_passes_through_the_sections_in_one_undo_step_with_a_live_preview(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, sections())
    seen: dict[str, Any] = {}

    def answer(dialog: ConstructionDialog) -> None:
        seen["before"] = preview_shown(window), window.doc.preview.surface.degree
        type_into(dialog, "degree", "2")
        seen["after"] = window.doc.preview.surface.degree
        ok(dialog)

    trigger(window, "surface.from.loft", answer)
    assert seen["before"] == (True, (3, 2)) and seen["after"] == (3, 2)     # degree across <= sections - 1
    assert not preview_shown(window)
    assert window.undo.count() == 1 and len(window.doc.ids()) == 4
    surface = window.doc.selected_object().surface
    reference, v = loft([window.doc.object(i).curve for i in ids], 2, with_parameters=True)
    u = np.linspace(0, 1, 41)
    for k, object_id in enumerate(ids):
        np.testing.assert_allclose(surface.evaluate(u, [v[k]])[:, 0], window.doc.object(object_id).curve.evaluate(u),
                                   atol=1e-12)
    np.testing.assert_allclose(surface.evaluate(u, u), reference.evaluate(u, u), atol=1e-12)
    assert all(window.doc.object(i).display.visible for i in ids)            # the sources stay by default
    window.undo.undo()
    assert window.doc.ids() == ids


def test_cancel_changes_nothing_and_takes_the_preview_away(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, sections())
    seen = []
    trigger(window, "surface.from.loft", lambda d: (seen.append(preview_shown(window)), d.reject()))
    assert seen == [True] and not preview_shown(window)
    assert window.doc.ids() == ids and window.undo.count() == 0


def _profile(x0: float) -> CurveObject:
    t = np.linspace(0, 1, 5)
    return CurveObject("profile", BSplineCurve(np.c_[x0 + t + 0.3 * np.sin(3 * t), np.zeros(5), 2 * t], 3))


def test_revolve_lies_at_the_profile_radius_and_can_hide_its_source(window) -> None:  # type: ignore[no-untyped-def]
    (profile_id,) = load(window, [_profile(1.0)])
    quarter: list[np.ndarray] = []

    def answer(dialog: ConstructionDialog) -> None:
        type_into(dialog, "axis_direction", "0, 0, 1")
        type_into(dialog, "angle", "90")
        quarter.append(window.doc.preview.surface.evaluate([0.5], [1.0])[0, 0])   # recomputed while open
        type_into(dialog, "angle", "360")
        type_into(dialog, "hide_sources", "")
        ok(dialog)

    trigger(window, "surface.from.revolve", answer)
    profile = window.doc.object(profile_id)
    start = pad3(profile.curve.evaluate([0.5]))[0]
    np.testing.assert_allclose(quarter[0], [-start[1], start[0], start[2]], atol=1e-12)   # 90° about z
    surface = window.doc.selected_object().surface
    u, v = np.linspace(0, 1, 31), np.linspace(0, 1, 37)
    points = surface.evaluate(u, v)
    radius = np.hypot(*pad3(profile.curve.evaluate(u))[:, :2].T)
    np.testing.assert_allclose(np.hypot(points[..., 0], points[..., 1]), radius[:, None] * np.ones(len(v)), atol=1e-12)
    assert not profile.display.visible and window.undo.count() == 1
    window.undo.undo()
    assert window.doc.object(profile_id).display.visible and window.doc.ids() == [profile_id]


def test_revolving_a_profile_across_the_axis_shows_the_reason_and_changes_nothing(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, [_profile(-1.0)])
    seen: list[Any] = []

    def answer(dialog: ConstructionDialog) -> None:
        type_into(dialog, "axis_direction", "0, 0, 1")
        seen.append((dialog.reason.text(), dialog.ok_button.isEnabled(), window.doc.preview))
        dialog.reject()

    trigger(window, "surface.from.revolve", answer)
    reason, enabled, preview = seen[0]
    assert "axis" in reason and not enabled and preview is None
    assert window.doc.ids() == ids and window.undo.count() == 0


def test_a_field_that_is_not_a_number_is_named(window) -> None:  # type: ignore[no-untyped-def]
    load(window, sections()[:1])
    seen: list[str] = []

    def answer(dialog: ConstructionDialog) -> None:
        type_into(dialog, "vector", "0, zero, 1")
        seen.append(dialog.reason.text())
        type_into(dialog, "vector", "0, 0, 2")
        ok(dialog)

    trigger(window, "surface.from.extrude", answer)
    assert seen[0].startswith("Vector:")
    s = window.doc.selected_object().surface
    u = np.linspace(0, 1, 11)
    c = window.doc.object(window.doc.ids()[0]).curve
    np.testing.assert_allclose(s.evaluate(u, [1.0])[:, 0], c.evaluate(u) + [0, 0, 2], atol=1e-12)


def test_coons_patch_of_four_curves_picked_in_any_order_and_direction(window) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0, 1, 4)[:, None]
    c0 = BSplineCurve(np.hstack([t * 3, 0 * t, 0.5 * np.sin(np.pi * t)]), 3)
    c1 = BSplineCurve(np.hstack([t * 3, 0 * t + 2, 0 * t]), 3)
    d0 = BSplineCurve(np.hstack([0 * t, 2 * t, 0.3 * t * (1 - t)]), 2)
    d1 = BSplineCurve(np.hstack([0 * t + 3, 2 * t, 0 * t]), 3)
    given = [c0, reverse(d1), c1, d0]              # shuffled, one turned the other way
    load(window, [CurveObject(f"b{k}", c) for k, c in enumerate(given)])
    trigger(window, "surface.from.coons", ok)
    s = window.doc.selected_object().surface
    u = np.linspace(0, 1, 21)
    for curve, rows in ((c0, s.evaluate(u, [0.0])[:, 0]), (c1, s.evaluate(u, [1.0])[:, 0]),
                        (d0, s.evaluate([0.0], u)[0]), (d1, s.evaluate([1.0], u)[0])):
        np.testing.assert_allclose(rows, curve.evaluate(u), atol=1e-12)


def _two_arcs() -> list[CurveObject]:
    a = BSplineCurve(np.array([[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, 0.5, 0]], float), 3)
    b = BSplineCurve(np.array([[4, 0, 0], [5, -1, 0], [6, 0, 0], [7, 1, 0]], float), 3)
    return [CurveObject("a", a), CurveObject("b", b)]


def test_g2_blend_matches_curvature_at_both_ends(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, _two_arcs())
    trigger(window, "curve.blend", ok)          # the nearest ends (a's end, b's start) by default
    bridge = window.doc.selected_object().curve
    a, b = (window.doc.object(i).curve for i in ids)
    into, out = continuity(a, "end", bridge, "start"), continuity(bridge, "end", b, "start")
    for c in (into, out):
        assert c.g0 < 1e-12 and c.g1 < 1e-9 and c.g2 < 1e-9
    assert window.undo.count() == 1


def test_join_is_one_step_and_evaluates_as_its_pieces(window) -> None:  # type: ignore[no-untyped-def]
    a = BSplineCurve(np.array([[0, 0, 0], [1, 1, 0], [2, 0, 0]], float), 2)
    b = BSplineCurve(np.array([[2, 0, 0], [3, -1, 0], [4, 0, 0], [5, 2, 0]], float), 3)
    ids = load(window, [CurveObject("a", a), CurveObject("b", b)])
    window.table.action("curve.join").trigger()
    (joined_id,) = window.doc.ids()
    joined = window.doc.object(joined_id).curve
    assert joined.degree == 3 and window.undo.count() == 1
    u = np.linspace(0, 1, 21)
    for piece in (a, b):
        for p in piece.evaluate(u):
            assert closest_point(joined, p)[2] < 1e-12
    window.undo.undo()
    assert window.doc.ids() == ids


def test_intersect_lists_and_marks_the_points_until_the_selection_changes(window) -> None:  # type: ignore[no-untyped-def]
    a = BSplineCurve(np.array([[0, 0, 0], [4, 4, 0]], float), 1)
    b = BSplineCurve(np.array([[0, 3, 0], [4, -1, 0]], float), 1)
    ids = load(window, [CurveObject("a", a), CurveObject("b", b)])
    window.table.action("curve.intersect").trigger()
    assert "1 intersection" in notice(window)
    assert "(1.5, 1.5, 0)" in notice(window)
    np.testing.assert_allclose(window.curve_checks.marked, [[1.5, 1.5, 0]], atol=1e-12)
    actor = window.curve_checks._sketch.actors["intersections"]
    assert actor.GetVisibility()
    window.doc.select_objects(ids[:1])
    assert window.curve_checks.marked is None and not actor.GetVisibility()


def test_continuity_check_reports_the_nearest_ends(window) -> None:  # type: ignore[no-untyped-def]
    a = BSplineCurve(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float), 2)
    b = BSplineCurve(np.array([[3, 1, 0], [2.5, 0.5, 0], [2, 0, 0]], float), 2)      # meets a's end with its end
    load(window, [CurveObject("a", a), CurveObject("b", b)])
    window.table.action("curve.continuity").trigger()
    end_a, end_b, c, level = window.curve_checks.last
    assert (end_a, end_b, level) == ("end", "end", "G0")
    assert c.g0 < 1e-15 and c.g1 == pytest.approx(np.pi / 4, abs=1e-12)
    assert "G0 gap" in notice(window)
    for widget in QApplication.topLevelWidgets():
        if widget.objectName() == "continuity":
            widget.close()


def test_offset_of_a_line_is_at_the_typed_distance(window) -> None:  # type: ignore[no-untyped-def]
    line = BSplineCurve(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]], float), 3)
    load(window, [CurveObject("line", line)])
    trigger(window, "curve.offset", lambda d: (type_into(d, "distance", "0.5"), ok(d)))
    result = window.doc.selected_object().curve
    points = pad3(result.evaluate(np.linspace(*result.domain, 21)))
    np.testing.assert_allclose(points[:, 1], 0.5, atol=1e-9)              # to the left of +x about +z
    np.testing.assert_allclose(points[:, 2], 0, atol=1e-12)


def test_translational_sweep_is_the_profile_moved_along_the_rail(window) -> None:  # type: ignore[no-untyped-def]
    profile = BSplineCurve(np.array([[0, 0, 0], [1, 1, 0], [2, 0, 0], [3, 1, 0]], float), 3)
    rail = BSplineCurve(np.array([[0, 0, 0], [0, 1, 1], [0, 2, 0], [0, 3, 2]], float), 2)
    load(window, [CurveObject("profile", profile), CurveObject("rail", rail)])
    trigger(window, "surface.from.sweep", lambda d: (type_into(d, "frame", "translation"), ok(d)))
    s = window.doc.selected_object().surface
    u = np.linspace(0, 1, 17)
    expected = profile.evaluate(u)[:, None, :] + (rail.evaluate(u) - rail.evaluate([0.0]))[None, :, :]
    np.testing.assert_allclose(s.evaluate(u, u), expected, atol=1e-12)


def test_gordon_network_interpolates_its_curves(window) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0, 1, 4)[:, None]
    height = lambda x, y: 0.3 * x * y                                       # noqa: E731 - a bilinear sheet
    us = [BSplineCurve(np.hstack([3 * t, 0 * t + y, height(3 * t, y)]), 1) for y in (0.0, 2.0)]
    vs = [BSplineCurve(np.hstack([0 * t + x, 2 * t, height(x, 2 * t)]), 1) for x in (0.0, 3.0)]
    load(window, [CurveObject(f"n{k}", c) for k, c in enumerate(us + vs)])
    trigger(window, "surface.from.gordon", ok)                              # 2 in u (the default), 2 in v
    s = window.doc.selected_object().surface
    u = np.linspace(0, 1, 11)
    np.testing.assert_allclose(s.evaluate(u, [0.0])[:, 0], us[0].evaluate(u), atol=1e-12)
    np.testing.assert_allclose(s.evaluate(u, [1.0])[:, 0], us[1].evaluate(u), atol=1e-12)
    np.testing.assert_allclose(s.evaluate([1.0], u)[0], vs[1].evaluate(u), atol=1e-12)


def test_extend_by_a_line_and_match_change_the_first_curve_in_one_step(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, _two_arcs())
    a = window.doc.object(ids[0]).curve
    window.doc.select_objects(ids[:1])
    trigger(window, "curve.extend", lambda d: (type_into(d, "length", "0.5"), type_into(d, "kind", "line"), ok(d)))
    longer = window.doc.object(ids[0]).curve
    end, tangent = a.derivatives([1.0], 1)[:, 0]
    np.testing.assert_allclose(longer.evaluate([longer.domain[1]])[0], end + 0.5 * tangent / np.linalg.norm(tangent),
                               atol=1e-9)
    assert window.undo.count() == 1 and window.doc.ids() == ids
    window.undo.undo()
    window.doc.select_objects(ids)
    trigger(window, "curve.match", lambda d: (type_into(d, "continuity", "G1"), ok(d)))
    matched, b = window.doc.object(ids[0]).curve, window.doc.object(ids[1]).curve
    c = continuity(matched, "end", b, "start")
    assert c.g0 < 1e-12 and c.g1 < 1e-9
    np.testing.assert_allclose(matched.evaluate([0.0]), a.evaluate([0.0]), atol=1e-12)    # the other end stays
