"""The Weight field shows a weight of 17 significant digits whole (1.1^5 = 1.6105100000000006
after five Shift+wheel notches was cut to "1.6105100000000")."""
from __future__ import annotations

import pytest

from core.design.model import with_weight

pytestmark = pytest.mark.gui


def test_a_seventeen_digit_weight_is_shown_whole(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    object_id = window.doc.ids()[0]
    obj = window.doc.object(object_id)
    weight = 1.1 ** 5
    assert repr(weight) == "1.6105100000000006"
    window.doc.set_object(object_id, with_weight(obj, 3, weight))
    window.doc.select_points(object_id, (3,), 3)
    window.properties_dock.show()
    spin = window.curve_properties.weight.spin
    qtbot.waitUntil(lambda: spin.text() == "1.6105100000000006")
    edit = spin.lineEdit()
    assert edit.width() >= edit.fontMetrics().horizontalAdvance(spin.text())
