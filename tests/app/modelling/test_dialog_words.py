"""A modelling dialog grows to show its whole refusal: the Offset beyond the radius of
curvature said why in a line cut off at the dialog's bottom."""
from __future__ import annotations

import pytest

from core.construct.conics import circle
from core.design.model import CurveObject
from tests.app.modelling.test_from_curves import load, trigger, type_into

pytestmark = pytest.mark.gui


def test_the_offset_refusal_is_shown_whole(window) -> None:  # type: ignore[no-untyped-def]
    load(window, [CurveObject("ring", circle(1.0))])
    seen: dict[str, object] = {}

    def refuse(dialog) -> None:  # type: ignore[no-untyped-def]
        type_into(dialog, "distance", "1.5")
        dialog.recompute()
        reason = dialog.reason
        seen["text"] = reason.text()
        seen["fits"] = reason.height() >= reason.heightForWidth(reason.width())
        bottom = reason.mapTo(dialog, reason.rect().bottomLeft()).y()
        seen["inside"] = bottom <= dialog.height()
        seen["ok"] = dialog.ok_button.isEnabled()
        dialog.reject()

    trigger(window, "curve.offset", refuse)
    assert "radius of curvature" in str(seen["text"])
    assert seen["fits"] and seen["inside"] and not seen["ok"]
