"""Issue 21's panel findings, checked on what a person sees at the default 1280×860 window:
widths and visibility of labels and fields, grabs of the knot ruler and the basis plot, the
dialog a bad file opens. Each test goes through the user's path (menu actions, mouse, keys)."""
from __future__ import annotations

from PyQt6.QtCore import QPoint, Qt
from PyQt6.QtTest import QTest
from PyQt6.QtWidgets import QStyle, QStyleOptionSlider


def pump(qtbot, ms: int = 30) -> None:  # type: ignore[no-untyped-def]
    qtbot.wait(ms)


def handle_rect(slider):  # type: ignore[no-untyped-def]
    """Where the slider's handle is drawn now (the style's own geometry)."""
    option = QStyleOptionSlider()
    slider.initStyleOption(option)
    style = slider.style()
    return style.subControlRect(QStyle.ComplexControl.CC_Slider, option, QStyle.SubControl.SC_SliderHandle, slider)


def fits(label) -> bool:  # type: ignore[no-untyped-def]
    """A one-line label shows its whole text."""
    return label.width() >= label.fontMetrics().horizontalAdvance(label.text())


# ---------------------------------------------------------------- minor 8: Construction at t
def test_construction_slider_handle_stays_under_the_cursor_fixed_width_value_qt(window, qtbot) -> None:
    """Dragging the slider's handle: the handle stays under the mouse at every step, because the
    value label beside it keeps one width (the widest value it can show), whatever it says."""
    window.table.action("view.construction").trigger()
    panel = window.overlay_ui.panel
    qtbot.waitUntil(panel.slider.isVisible)
    pump(qtbot)
    slider, label = panel.slider, panel.value_label
    start = handle_rect(slider).center()
    geometry, widths, texts = slider.geometry(), set(), set()
    QTest.mousePress(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
    for x in (start.x() - 120, start.x() - 7, 1, start.x() + 3, start.x() + 90, slider.width() - 1):
        pos = QPoint(max(1, min(slider.width() - 1, x)), start.y())
        QTest.mouseMove(slider, pos)
        pump(qtbot, 10)
        assert slider.geometry() == geometry                     # the slider did not move or resize
        assert handle_rect(slider).adjusted(-2, 0, 2, 0).contains(pos), (pos, handle_rect(slider))
        assert label.isVisible() and fits(label), label.text()
        widths.add(label.width())
        texts.add(label.text())
    QTest.mouseRelease(slider, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, pos)
    assert len(texts) >= 4 and len({len(t) for t in texts}) >= 2    # it showed values of different lengths
    assert widths == {label.width()}


def test_construction_fields_and_blending_text_fit_default_window_qt_scroll_area(window, qtbot) -> None:
    """At 1280×860 with the matrix of an open cubic shown: no comb field is squashed below its
    size hint and the blending text has its full wrapped height (a scroll area takes the rest)."""
    assert (window.width(), window.height()) == (1280, 860)
    window.curve_properties.mode.setCurrentText("open")          # uniform spans: the matrix is shown
    window.table.action("view.construction").trigger()
    panel = window.overlay_ui.panel
    qtbot.waitUntil(panel.blending.isVisible)
    pump(qtbot, 60)
    assert panel.blending.blend is not None
    for field in (panel.scale, panel.density, panel.play_button):
        assert field.isVisible()
        assert field.width() >= field.sizeHint().width() and field.height() >= field.minimumSizeHint().height()
    text = panel.blending
    assert text.height() >= text.heightForWidth(text.width())        # every wrapped line has its room
    assert text.width() <= panel.scroll.viewport().width()           # no line runs off to the right
    panel.scroll.ensureWidgetVisible(text, 0, 0)                     # and the user can scroll to it
    pump(qtbot)
    shown = text.visibleRegion().boundingRect()
    assert shown.height() >= min(text.height(), panel.scroll.viewport().height()) - 1
