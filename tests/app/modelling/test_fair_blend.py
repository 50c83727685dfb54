"""Curve › Curve to curve › Blend with G3 through the dialog: the bridge between two cubics
about 1.4 apart is fair (no cusp, curvature within 25 times what its ends ask for), as it was
for G1 and G2; a bulge that folds the bridge is named in the dialog's note."""
from __future__ import annotations

import numpy as np
import pytest

from core.analysis.differential import curvature
from core.design.model import CurveObject
from core.geometry.curve import BSplineCurve
from core.ops import continuity
from tests.app.conftest import save_grab
from tests.app.modelling.test_from_curves import load, ok, trigger, type_into

pytestmark = pytest.mark.gui


def _pair() -> list[CurveObject]:
    a = BSplineCurve(np.array([[-3.0, 0.6], [-2.2, -0.2], [-1.4, 0.5], [-0.7, -0.1], [0.0, 0.0]]), 3)
    b = BSplineCurve(np.array([[1.4, 0.3], [2.0, 0.9], [2.9, 0.4], [3.6, 1.1], [4.4, 0.8]]), 3)
    return [CurveObject("a", a), CurveObject("b", b)]


def _g3(dialog) -> None:  # type: ignore[no-untyped-def]
    type_into(dialog, "continuity", "G3")
    ok(dialog)


def test_g3_blend_through_the_dialog_is_fair(window) -> None:  # type: ignore[no-untyped-def]
    ids = load(window, _pair())
    trigger(window, "curve.blend", _g3)
    bridge = window.doc.selected_object().curve
    a, b = (window.doc.object(i).curve for i in ids)
    assert bridge.degree == 7
    for c in (continuity(a, "end", bridge, "start"), continuity(bridge, "end", b, "start")):
        assert c.g0 < 1e-12 and c.g1 < 1e-9 and c.g2 < 1e-9
    t = np.linspace(0, 1, 4001)
    speed = np.linalg.norm(bridge.derivatives(t, 1)[1], axis=1)
    assert speed.min() > 0.02 * speed.mean()
    gap = float(np.linalg.norm(bridge.control_points[-1] - bridge.control_points[0]))
    reference = max(curvature(a, [1.0])[0], curvature(b, [0.0])[0], 1 / gap)
    assert curvature(bridge, t).max() < 25 * reference
    window.fit_view()
    save_grab(window, "fair-g3-blend")


def test_a_bulge_that_folds_the_bridge_is_named(window) -> None:  # type: ignore[no-untyped-def]
    load(window, _pair())
    notes: list[str] = []

    def folded(dialog) -> None:  # type: ignore[no-untyped-def]
        type_into(dialog, "continuity", "G1")
        type_into(dialog, "bulge", "9")
        dialog.recompute()
        notes.append(dialog.note.text())
        dialog.reject()

    trigger(window, "curve.blend", folded)
    assert notes and notes[0].startswith("Warning: the bridge")
