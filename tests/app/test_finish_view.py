"""Issue 21's view findings, checked on what the view shows (rendered pixels): the colour bar's
title (polish 9), the view behind File › Export (polish 22) and a large curve's line during a
drag (minor 15)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from PyQt6.QtWidgets import QApplication

from core.design.io import load_design
from tests.app.conftest import EXAMPLES, save_grab


def rendered(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The view's pixels as a user sees them, (rows, columns, rgb), row 0 at the top."""
    window.plotter.render()
    return np.asarray(window.plotter.screenshot(None, return_img=True))[..., :3].astype(int)


def colour_by(window, mode: str) -> None:  # type: ignore[no-untyped-def]
    """Choose ``mode`` in the Properties panel's Colour box, as a user does."""
    combo = window.surface_properties.color_mode
    assert combo.isVisible()
    combo.setCurrentIndex(combo.findData(mode))
    QApplication.processEvents()


def bar_pixels(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Where the colour bar (strip, labels, title) is drawn: the pixels that change when only the
    bar is hidden."""
    bars = list(window.plotter.scalar_bars.values())
    assert len(bars) == 1
    with_bar = rendered(window)
    bars[0].SetVisibility(False)
    try:
        without = rendered(window)
    finally:
        bars[0].SetVisibility(True)
    return np.abs(with_bar - without).max(axis=-1) > 30


def assert_bar_whole(window, name: str, title_lines: list[str]) -> None:  # type: ignore[no-untyped-def]
    from app.scene.colour_bar import text_width

    bar = next(iter(window.plotter.scalar_bars.values()))
    drawn = bar_pixels(window)
    rows, cols = np.nonzero(drawn)
    height, width = drawn.shape
    if cols.max() >= width - 3:
        save_grab(window, name)
    assert cols.max() < width - 3 and cols.min() > 2, f"texts at the edge: {cols.min()}..{cols.max()}"
    assert rows.min() > 2 and rows.max() < height - 3
    assert bar.GetTitle().split("\n") == title_lines
    dpi = window.plotter.render_window.GetDPI()
    widest = max(text_width(bar.GetTitleTextProperty(), line, dpi) for line in title_lines)
    assert cols.max() - cols.min() + 1 >= 0.95 * widest, "the whole title is drawn"


@pytest.mark.parametrize("size", [(1280, 860), (900, 700)])
def test_the_colour_bar_keeps_its_title_and_labels_inside_the_view_like_paraviews_legend(
        window, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    window.resize(*size)
    window.load_design(load_design(EXAMPLES / "surface-modes.json"))
    QApplication.processEvents()
    name = window.doc.object(window.doc.selected_id).name
    colour_by(window, "gaussian")
    assert_bar_whole(window, f"colour-bar-{size[0]}", ["Gaussian curvature K", name])


def test_a_long_surface_name_is_elided_in_the_colour_bar_title(window) -> None:  # type: ignore[no-untyped-def]
    design = load_design(EXAMPLES / "surface-modes.json")
    long_name = "a surface with a name far too long for the corner of the view it is shown in"
    first = dataclasses.replace(design.objects[0], name=long_name)
    window.load_design(dataclasses.replace(design, objects=(first,) + design.objects[1:]))
    window.resize(900, 700)
    QApplication.processEvents()
    colour_by(window, "mean")
    bar = next(iter(window.plotter.scalar_bars.values()))
    rendered(window)
    heading, shown = bar.GetTitle().split("\n")
    assert heading == "Mean curvature H"
    assert shown.endswith("...") and long_name.startswith(shown[:-3]) and len(shown) > 10
    assert_bar_whole(window, "colour-bar-long-name", [heading, shown])
