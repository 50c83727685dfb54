"""A press right after a click at the same place must still reach our interactor style.

pyvista takes two left presses within 0.8 s and ~6 px for a double click and re-applies its own
interactor style (chart-interaction toggle); app.scene.quick_press_fix keeps ours.
"""
from __future__ import annotations

from typing import Any, Iterator

import pytest
from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest

from app.scene import quick_press_fix

LEFT, NONE = Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier
EVENTS = ("LeftButtonPressEvent", "MouseMoveEvent", "LeftButtonReleaseEvent")
AT = QPoint(150, 150)


@pytest.fixture(params=["native", "pyvistaqt"])
def view(qtbot, request) -> Iterator[tuple[Any, Any, list[str]]]:  # type: ignore[no-untyped-def]
    """A shown view (the editor's native one, or pyvistaqt's QtInteractor it uses off X11), a
    trackball style whose observers record the mouse events."""
    import pyvista as pv
    from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera

    if request.param == "native":
        from app.scene.native_view import ViewWidget
        plotter = ViewWidget()
    else:
        from pyvistaqt import QtInteractor
        plotter = QtInteractor(auto_update=False)
    qtbot.addWidget(plotter)
    plotter.add_mesh(pv.Sphere())
    plotter.resize(300, 300)
    plotter.show()
    qtbot.waitExposed(plotter)
    style = vtkInteractorStyleTrackballCamera()
    seen: list[str] = []
    for event in EVENTS:
        style.AddObserver(event, lambda obj, name: seen.append(name))
    yield plotter, style, seen
    plotter.close()


def _drag(plotter: Any, press=QTest.mousePress) -> None:  # type: ignore[no-untyped-def]
    """Press at AT (mouseDClick: the MouseButtonDblClick X gives Qt for a quick second press),
    move twice, release."""
    press(plotter, LEFT, NONE, AT)
    QTest.mouseMove(plotter, AT + QPoint(10, 10))
    QTest.mouseMove(plotter, AT + QPoint(20, 10))
    QTest.mouseRelease(plotter, LEFT, NONE, AT + QPoint(20, 10))


def _quick_click_then_drags(plotter: Any, style: Any, seen: list[str], press) -> list[list[str]]:  # type: ignore[no-untyped-def]
    """What the style sees of: a click, an immediate drag, then another immediate drag."""
    QTest.mouseClick(plotter, LEFT, NONE, AT)
    assert seen == ["LeftButtonPressEvent", "LeftButtonReleaseEvent"]
    seen.clear()
    rounds = []
    for _ in range(2):
        _drag(plotter, press)
        rounds.append(list(seen))
        seen.clear()
    return rounds


WHOLE_DRAG = ["LeftButtonPressEvent", "MouseMoveEvent", "MouseMoveEvent", "LeftButtonReleaseEvent"]


@pytest.mark.parametrize("press", [QTest.mousePress, QTest.mouseDClick], ids=["press", "double-click-event"])
def test_quick_press_after_a_click_reaches_the_style(view, press) -> None:  # type: ignore[no-untyped-def]
    plotter, style, seen = view
    quick_press_fix.install(plotter, style)
    assert plotter.iren.interactor.GetInteractorStyle() is style
    assert _quick_click_then_drags(plotter, style, seen, press) == [WHOLE_DRAG, WHOLE_DRAG]
    assert plotter.iren.interactor.GetInteractorStyle() is style
    assert plotter.iren.style is style          # pyvista's update_style() would re-apply ours
    plotter.iren.update_style()
    assert plotter.iren.interactor.GetInteractorStyle() is style


def test_without_the_fix_pyvista_replaces_the_style(view) -> None:  # type: ignore[no-untyped-def]
    """The defect itself: if this starts failing, pyvista changed and the fix may be unneeded."""
    plotter, style, seen = view
    plotter.iren.interactor.SetInteractorStyle(style)
    assert _quick_click_then_drags(plotter, style, seen, QTest.mousePress) == [[], []]
    assert plotter.iren.interactor.GetInteractorStyle() is not style
