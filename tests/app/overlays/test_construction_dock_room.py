"""The "Construction at t" dock at the default window (1280×860): shown from the View menu with
the blending matrix of an open cubic, every label in it can be read whole without scrolling;
the splitter above it resizes it; a drag begun on its title bar just below that splitter moves
it beside the Properties dock and never stacks the two as tabs (the Properties were hidden).
The drags are the X server's own pointer (xdotool): a dock's title-bar drag follows the real
cursor, which QTest's synthetic events do not move."""
from __future__ import annotations

import os
import shutil
import subprocess

import pytest
from PyQt6.QtCore import QPoint, QRect
from PyQt6.QtWidgets import QAbstractSpinBox, QLabel, QPushButton

pytestmark = pytest.mark.gui


def rect_in(widget, other) -> QRect:  # type: ignore[no-untyped-def]
    return QRect(widget.mapTo(other, QPoint(0, 0)), widget.size())


def show_construction(window, qtbot):  # type: ignore[no-untyped-def]
    assert (window.width(), window.height()) == (1280, 860)
    window.curve_properties.mode.setCurrentText("open")          # uniform spans: the matrix is shown
    window.table.action("view.construction").trigger()
    ui = window.overlay_ui
    qtbot.waitUntil(lambda: ui.panel.blending.isVisible() and ui.panel.blending.blend is not None)
    qtbot.wait(100)                                              # the dock has taken its room
    return ui.dock, ui.panel


def test_every_label_of_the_construction_dock_is_read_whole_at_the_default_window(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    dock, panel = show_construction(window, qtbot)
    viewport = panel.scroller.viewport()
    labels = [label for label in panel.findChildren(QLabel) if label.isVisible() and label.text()]
    assert panel.blending in labels and len(labels) >= 4          # the value, two field labels, the matrix
    for label in labels:
        need = label.heightForWidth(label.width()) if label.wordWrap() else label.sizeHint().height()
        assert label.height() >= need, (label.text()[:40], label.height(), need)
        assert label.width() >= min(label.sizeHint().width(), viewport.width() - 20) or label.wordWrap()
        assert viewport.rect().contains(rect_in(label, viewport)), (label.text()[:40], rect_in(label, viewport))
    for field in (*panel.findChildren(QAbstractSpinBox), *panel.findChildren(QPushButton)):
        assert viewport.rect().contains(rect_in(field, viewport)), field
        assert field.height() >= field.minimumSizeHint().height()
    assert window.properties_dock.isVisible() and window.properties_dock.height() >= 200    # Properties keep room


def x_drag(qtbot, start: QPoint, dy: int) -> None:  # type: ignore[no-untyped-def]
    """A left-button drag of the X pointer from ``start`` (screen coordinates) by ``dy``."""
    x, y = start.x(), start.y()
    steps = "; ".join(f"xdotool mousemove {x} {y + dy * k // 10}; sleep 0.05" for k in range(1, 11))
    script = (f"xdotool mousemove {x} {y}; sleep 0.2; xdotool mousedown 1; sleep 0.2; {steps}; sleep 0.2; "
              "xdotool mouseup 1")
    process = subprocess.Popen(["bash", "-c", script], env=dict(os.environ))
    qtbot.waitUntil(lambda: process.poll() is not None, timeout=10000)
    qtbot.wait(300)


@pytest.mark.skipif(shutil.which("xdotool") is None, reason="needs xdotool to move the X pointer")
def test_the_splitter_resizes_the_dock_and_a_title_bar_drag_never_makes_tabs(window, qtbot) -> None:  # type: ignore[no-untyped-def]
    dock, _panel = show_construction(window, qtbot)
    before, properties = dock.height(), window.properties_dock.height()
    x_drag(qtbot, dock.mapToGlobal(QPoint(dock.width() // 2, -2)), -120)     # in the splitter above it
    assert not window.tabifiedDockWidgets(dock)
    assert dock.height() >= before + 100 and window.properties_dock.height() <= properties - 100
    x_drag(qtbot, dock.mapToGlobal(QPoint(dock.width() // 2, 3)), -250)      # 3 px under it: the title bar
    assert not window.tabifiedDockWidgets(dock) and not window.tabifiedDockWidgets(window.properties_dock)
    assert window.properties_dock.isVisible() and not window.properties_dock.visibleRegion().isEmpty()
    assert dock.isVisible() and not dock.visibleRegion().isEmpty() and not dock.isFloating()
