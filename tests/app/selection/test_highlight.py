"""Selected objects are highlighted in the view, and deselecting shows: a click on
empty space used to drop a multi-selection silently, so the next Loft was greyed out for no
visible reason. Now each selected object carries a halo in the selection colour, a click on
empty space deselects points first, then the objects, saying so, and Escape is Select None's."""
from __future__ import annotations

import numpy as np
import pytest
import pyvista as pv
from PyQt6.QtCore import Qt
from PyQt6.QtTest import QTest

from app.scene import style
from core import BSplineCurve
from core.design.model import CurveObject, Design
from tests.app.conftest import notice, screen_pos
from tests.pixels import rendered

pytestmark = pytest.mark.gui


def _two_curves(window) -> tuple[int, int]:  # type: ignore[no-untyped-def]
    low = BSplineCurve(np.array([[0.0, 0, 0], [1, 0.3, 0], [2, -0.3, 0], [3, 0, 0]]), 3)
    high = BSplineCurve(np.array([[0.0, 2, 0], [1, 2.3, 0], [2, 1.7, 0], [3, 2, 0]]), 3)
    window.load_design(Design((CurveObject("low", low), CurveObject("high", high))))
    window.set_view("top")
    window.plotter.render()
    return tuple(window.doc.ids())  # type: ignore[return-value]


def _highlighted_pixels(window) -> int:  # type: ignore[no-untyped-def]
    """Pixels of the selection colour in the rendered view."""
    image = rendered(window)
    return int(np.count_nonzero(np.abs(image - np.array(pv.Color(style.SELECTED_COLOR).int_rgb)).max(axis=-1) <= 40))


def _shown(window, object_id: int) -> bool:  # type: ignore[no-untyped-def]
    actor = window.scene.views[object_id].actors.get("highlight")
    return actor is not None and bool(actor.GetVisibility())


def test_selected_curves_carry_a_halo_that_a_click_on_empty_space_takes_away(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select_objects((first, second))
    assert _shown(window, first) and _shown(window, second)
    assert window.table.action("surface.from.loft").isEnabled()
    both = _highlighted_pixels(window)
    window.doc.select_objects((second,))
    one = _highlighted_pixels(window)
    assert not _shown(window, first) and _shown(window, second)
    assert both > 1.5 * one > 0                                        # two halos, then one
    window.doc.select_objects((first, second))
    empty = screen_pos(window, np.array([1.5, 1.0, 0.0]))               # between the curves
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, empty)
    assert window.doc.selected_ids == () and "Nothing selected" in notice(window)
    assert not _shown(window, first) and not _shown(window, second) and _highlighted_pixels(window) == 0
    assert not window.table.action("surface.from.loft").isEnabled()


def test_a_click_on_empty_space_takes_the_points_first(window) -> None:  # type: ignore[no-untyped-def]
    first, _ = _two_curves(window)
    window.doc.select_points(first, (1, 2))
    empty = screen_pos(window, np.array([1.5, 1.0, 0.0]))
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, empty)
    assert window.doc.selected_ids == (first,) and window.doc.selected_points == ()
    assert "2 points deselected" in notice(window) and _shown(window, first)
    QTest.mouseClick(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, empty)
    assert window.doc.selected_ids == () and not _shown(window, first)


def test_escape_in_the_view_is_the_select_none_action(window) -> None:  # type: ignore[no-untyped-def]
    first, second = _two_curves(window)
    window.doc.select_objects((first, second))
    triggered: list[bool] = []
    window.table.action("edit.select_none").triggered.connect(lambda *_: triggered.append(True))
    window.plotter.setFocus()
    QTest.keyClick(window.plotter, Qt.Key.Key_Escape)
    assert triggered == [True] and window.doc.selected_ids == () and not _shown(window, second)


def test_a_selected_surface_takes_the_selection_colour_as_its_ambient_colour(window) -> None:  # type: ignore[no-untyped-def]
    from core.design.io import load_design
    from tests.app.conftest import EXAMPLES

    window.load_design(load_design(EXAMPLES / "bezier-patch.json"))
    object_id = window.doc.ids()[0]
    prop = window.scene.views[object_id].actors["surface"].GetProperty()
    assert window.doc.selected_ids == (object_id,)
    np.testing.assert_allclose(prop.GetAmbientColor(), style.SELECTED_RGB)
    window.doc.select_objects(())
    np.testing.assert_allclose(prop.GetAmbientColor(), prop.GetDiffuseColor())
    assert np.any(np.abs(np.array(prop.GetDiffuseColor()) - style.SELECTED_RGB) > 0.1)
