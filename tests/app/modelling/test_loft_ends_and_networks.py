"""Loft end conditions and curve networks in the editor, through the user's path: the Loft dialog's end conditions
(normal to the first section, along a typed direction at the last; the result still passes
through every section and leaves / arrives along the asked directions), the Continuity Check
overlay (markers and the figures in the view until the selection changes), and Surface ›
Continuity Check on two surfaces folded by a known angle, and on a plane tangent to a cylinder
(G1, not G2: the normal curvature jumps by 1 / r across the edge), and a Coons patch of four
circular arcs (rational boundaries reproduced, 1e-12)."""
from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from PyQt6.QtWidgets import QApplication

from app.modelling.dialog import ConstructionDialog
from core import BSplineCurve, BSplineSurface, loft, revolve
from core.design.model import CurveObject, Design, SurfaceObject
from core.geometry.points import pad3
from tests.app.conftest import notice
from tests.app.modelling.test_from_curves import load, ok, sections, trigger, type_into


def sine_to(derivative: np.ndarray, direction: np.ndarray) -> np.ndarray:
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    return np.linalg.norm(np.cross(derivative, d), axis=-1) / np.linalg.norm(derivative, axis=-1)


def test_loft_end_conditions_typed_into_the_dialog(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, sections())
    seen: dict[str, Any] = {}

    def answer(dialog: ConstructionDialog) -> None:
        seen["free"] = window.doc.preview.surface.control_points.shape[1]
        type_into(dialog, "start", "normal")
        type_into(dialog, "end", "direction")
        type_into(dialog, "end_direction", "0.3, -0.2, 1")
        type_into(dialog, "magnitude", "0.8")
        seen["ends"] = window.doc.preview.surface.control_points.shape[1]
        ok(dialog)

    trigger(window, "surface.from.loft", answer)
    assert seen == {"free": 3, "ends": 5}                 # one more control point across per end condition
    assert window.undo.count() == 1
    surface = window.doc.selected_object().surface
    curves = [window.doc.object(i).curve for i in ids]
    _, v = loft(curves, 3, with_parameters=True, start="normal", end=(0.3, -0.2, 1), magnitude=0.8)
    u = np.linspace(0, 1, 41)
    for k, c in enumerate(curves):
        np.testing.assert_allclose(surface.evaluate(u, [v[k]])[:, 0], c.evaluate(u), atol=1e-12)
    sv = surface.derivatives(u, [0.0, 1.0], 1)[0, 1]
    assert sine_to(sv[:, 0], [0, 0, 1]).max() < 1e-9 and np.all(sv[:, 0, 2] > 0)   # the sections lie in z = c
    assert sine_to(sv[:, 1], [0.3, -0.2, 1]).max() < 1e-9


def test_a_normal_end_on_a_section_that_is_not_planar_is_refused(window) -> None:  # type: ignore[no-untyped-def]
    objects = sections()
    bent = objects[0].curve
    points = pad3(bent.control_points) + np.c_[np.zeros(6), np.zeros(6), np.linspace(0, 0.5, 6) ** 2]
    objects[0] = CurveObject("bent", bent.with_control_points(points))
    ids = load(window, objects)
    seen: list[Any] = []

    def answer(dialog: ConstructionDialog) -> None:
        type_into(dialog, "start", "normal")
        seen.append((dialog.reason.text(), dialog.ok_button.isEnabled(), window.doc.preview))
        dialog.reject()

    trigger(window, "surface.from.loft", answer)
    reason, enabled, preview = seen[0]
    assert "not planar" in reason and not enabled and preview is None
    assert window.doc.ids() == ids and window.undo.count() == 0


def _close_message() -> None:
    for widget in QApplication.topLevelWidgets():
        if widget.objectName() == "continuity":
            widget.close()


def test_continuity_overlay_shows_until_the_selection_changes(window) -> None:  # type: ignore[no-untyped-def]
    a = BSplineCurve(np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0]], float), 2)
    b = BSplineCurve(np.array([[2.001, 0, 0], [2.501, 0.5, 0], [3.001, 1, 0]], float), 2)     # 1e-3 apart, 45° turned
    ids = load(window, [CurveObject("a", a), CurveObject("b", b)])
    window.table.action("curve.continuity").trigger()
    _close_message()
    checks = window.curve_checks
    assert checks.overlay_text is not None and checks.overlay_text.startswith("G0 gap 0.001 / G1 45° / G2 0 — none")
    label = checks._sketch.actors["continuity-text"]
    marks = checks._sketch.actors["continuity-ends"]
    assert label in window.plotter.renderer.actors.values() and marks.GetVisibility()
    np.testing.assert_allclose(np.asarray(marks.GetMapper().GetInput().GetPoints().GetData()),
                               [[2, 0, 0], [2.001, 0, 0]], atol=1e-12)
    window.plotter.render()
    window.doc.select_objects(ids[:1])
    assert checks.overlay_text is None and not marks.GetVisibility()
    assert "continuity-text" not in checks._sketch.actors and label not in window.plotter.renderer.actors.values()


def _folded(angle: float) -> list[SurfaceObject]:
    s, y = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 1, 4), indexing="ij")
    a = BSplineSurface(np.dstack([s, y, 0 * s]), (2, 3))
    t, w = np.meshgrid(np.linspace(0, 1, 4), np.linspace(0, 1, 3), indexing="ij")
    b = BSplineSurface(np.dstack([1 + w * np.cos(angle), t, w * np.sin(angle)]), (3, 2))
    return [SurfaceObject("flat", a), SurfaceObject("folded", b)]


@pytest.mark.parametrize("degrees", [0.0, 30.0])
def test_surface_continuity_check_along_the_common_edge(window, degrees: float) -> None:  # type: ignore[no-untyped-def]
    window.load_design(Design(tuple(_folded(np.radians(degrees)))))
    ids = window.doc.ids()
    window.doc.select_objects(ids)
    action = window.table.action("surface.continuity")
    assert action.isEnabled()
    action.trigger()
    edge_a, edge_b, c, level = window.curve_checks.last_surfaces
    assert (edge_a, edge_b) == ("u1", "v0") and c.g0 < 1e-12
    assert c.g1 == pytest.approx(np.radians(degrees), abs=1e-12)
    assert level == ("G2" if degrees == 0 else "G0") and c.g2 < 1e-12     # planes: no curvature either side
    assert f"G1 angle {degrees:.3g}°" in notice(window)
    assert window.curve_checks.overlay_text is not None
    window.doc.select_objects(ids[:1])
    assert not action.isEnabled() and window.curve_checks.overlay_text is None


def test_surface_continuity_check_reports_g2_of_a_plane_on_a_cylinder(window) -> None:  # type: ignore[no-untyped-def]
    r = 2.0
    cylinder = revolve(BSplineCurve(np.array([[r, 0.0, 0.0], [r, 0.0, 3.0]]), 1), (0, 0, 0), (0, 0, 1), np.pi / 2)
    z, y = np.meshgrid(np.linspace(0, 3, 3), np.linspace(0, -1.5, 3), indexing="ij")
    plane = BSplineSurface(np.dstack([np.full_like(z, r), y, z]), (2, 2))
    window.load_design(Design((SurfaceObject("cylinder", cylinder), SurfaceObject("plane", plane))))
    window.doc.select_objects(window.doc.ids())
    window.table.action("surface.continuity").trigger()
    edge_a, edge_b, c, level = window.curve_checks.last_surfaces
    assert (edge_a, edge_b) == ("v0", "v0") and level == "G1"
    assert c.g2 == pytest.approx(1 / r, rel=1e-12)
    assert f"G2 normal-curvature difference {1 / r:.3g}" in notice(window) and "— G1" in notice(window)
    assert "G2 0.5" in str(window.curve_checks.overlay_text)
    boxes = [w for w in QApplication.topLevelWidgets() if w.objectName() == "surface-continuity" and w.isVisible()]
    assert len(boxes) == 1 and "G2 normal-curvature difference 0.5" in boxes[0].text()    # as for curves
    boxes[0].accept()


def test_a_coons_patch_of_four_arcs_from_the_menu_reproduces_them(window) -> None:  # type: ignore[no-untyped-def]
    """Rational boundaries: four circular arcs, selected in any order and direction."""
    from tests.core.test_network_rational import dome

    c0, c1, d0, d1 = dome()
    arcs = [c0, d1, c1.with_control_points(c1.control_points[::-1]).with_weights(c1.weights[::-1]), d0]
    load(window, [CurveObject(f"arc{k}", c) for k, c in enumerate(arcs)])
    trigger(window, "surface.from.coons", ok)
    surface = window.doc.selected_object().surface
    s = np.linspace(0, 1, 33)
    assert surface.is_rational and window.undo.count() == 1
    for got, curve in ((surface.evaluate(s, [0])[:, 0], c0), (surface.evaluate(s, [1])[:, 0], c1),
                       (surface.evaluate([0], s)[0], d0), (surface.evaluate([1], s)[0], d1)):
        np.testing.assert_allclose(got, curve.evaluate(s), atol=1e-12)
