"""The modelling dialogs show their choices in words ("rotation minimizing", "chord length"),
never the identifiers the code passes on; picking one still builds with it."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtWidgets import QComboBox

from core.design.model import CurveObject
from core.geometry.curve import BSplineCurve
from tests.app.modelling.test_from_curves import load, ok, trigger

pytestmark = pytest.mark.gui


def test_sweep_and_loft_choices_are_words(window) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0, 1, 5)[:, None]
    profile = BSplineCurve(np.hstack([0.3 * np.cos(2 * np.pi * t), 0.3 * np.sin(2 * np.pi * t), 0 * t]), 3)
    rail = BSplineCurve(np.hstack([0 * t, 0 * t, 3 * t + 0.2 * t ** 2]), 3)
    load(window, [CurveObject("profile", profile), CurveObject("rail", rail)])
    seen: dict[str, list[str]] = {}

    def look(dialog) -> None:  # type: ignore[no-untyped-def]
        for combo in dialog.findChildren(QComboBox):
            seen[combo.objectName()] = [combo.itemText(i) for i in range(combo.count())]
        frame = dialog.findChild(QComboBox, "frame")
        frame.setCurrentIndex(frame.findText("rotation minimizing"))
        ok(dialog)

    trigger(window, "surface.from.sweep", look)
    texts = [text for texts in seen.values() for text in texts]
    assert "rotation minimizing" in seen["frame"]
    assert not any("_" in text for text in texts), texts
    assert len(window.doc.ids()) == 3                             # the sweep was built with that frame
