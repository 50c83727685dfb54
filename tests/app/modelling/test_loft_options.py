"""The Loft options, through the user's path (menu QAction, typed fields, OK):
Start = "tangent" leaves the design's surface that the first section lies on tangentially (the
note states the measured tangency, and an independent measure agrees: sine <= 2e-3 on a bicubic,
the core's stated tolerance), or says why not when no surface is under the section; Surface ›
From Curves › Loft with Guides makes the Gordon surface through the sections and the guide
(1e-12), as one undo step."""
from __future__ import annotations

import numpy as np

from app.modelling.dialog import ConstructionDialog
from core import BSplineCurve
from core.construct.loft_tangent import end_tangency
from core.design.model import CurveObject, SurfaceObject
from tests.app.conftest import notice
from tests.app.modelling.test_from_curves import load, ok, trigger, type_into
from tests.core.test_loft_tangent_guides import bicubic, bulging_guide, iso

U = np.linspace(0, 1, 33)


def test_a_loft_leaves_the_surface_under_its_first_section_tangentially(window) -> None:  # type: ignore[no-untyped-def]
    base = bicubic()
    section = iso(base, 0.35, 1)
    above = [BSplineCurve(section.control_points + shift, 3, knots=section.knots)
             for shift in ([0.3, -0.5, 1.2], [0.5, -1.2, 2.0])]
    objects = [SurfaceObject("base", base)] + [CurveObject(f"s{k}", c) for k, c in enumerate([section, *above])]
    load(window, objects)
    seen: dict[str, str] = {}

    def answer(dialog: ConstructionDialog) -> None:
        type_into(dialog, "start", "tangent")
        seen["note"] = dialog.note.text()
        ok(dialog)

    trigger(window, "surface.from.loft", answer)
    assert "start tangent to the surface within a sine of" in seen["note"]
    surface = window.doc.selected_object().surface
    measured = end_tangency(surface, "start", base)
    assert measured < 2e-3 and f"{measured:.2g}" in seen["note"]
    np.testing.assert_allclose(surface.evaluate(U, [0])[:, 0], section.evaluate(U), atol=1e-12)
    assert window.undo.count() == 1 and "Loft of s0, s1, s2" in notice(window)


def test_tangent_without_a_surface_under_the_section_says_why(window) -> None:  # type: ignore[no-untyped-def]
    section = iso(bicubic(), 0.35, 1)
    load(window, [CurveObject("a", section), CurveObject("b", BSplineCurve(section.control_points + [0, 0, 1], 3,
                                                                           knots=section.knots))])
    seen: dict[str, object] = {}

    def answer(dialog: ConstructionDialog) -> None:
        type_into(dialog, "end", "tangent")
        seen["reason"], seen["ok"] = dialog.reason.text(), dialog.ok_button.isEnabled()
        dialog.reject()

    trigger(window, "surface.from.loft", answer)
    assert seen["ok"] is False and "End: 'tangent' needs a surface in the design that the last section" in \
        str(seen["reason"])
    assert window.undo.count() == 0 and window.doc.preview is None


def test_loft_with_guides_passes_through_sections_and_guide_in_one_step(window) -> None:  # type: ignore[no-untyped-def]
    vs = [0.0, 0.3, 0.7, 1.0]
    sections = [iso(bicubic(), v, 1) for v in vs]
    guide = bulging_guide(0.6, vs, 0.15)
    ids = load(window, [CurveObject(f"s{k}", c) for k, c in enumerate(sections)] + [CurveObject("guide", guide)])
    action = window.table.action("surface.from.loft_guided")
    assert action.isEnabled()
    trigger(window, "surface.from.loft_guided", ok)
    surface = window.doc.selected_object().surface
    for v, c in zip(vs, sections):
        np.testing.assert_allclose(surface.evaluate(U, [v])[:, 0], c.evaluate(U), atol=1e-12)
    np.testing.assert_allclose(surface.evaluate([0.6], U)[0], guide.evaluate(U), atol=1e-12)
    assert window.undo.count() == 1 and "a Gordon surface (P&T 10.5) of 4 sections and 1 guide" in notice(window)
    window.doc.select_objects(ids[:2])
    assert not action.isEnabled()                                       # two curves: no guide to follow
