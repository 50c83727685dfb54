"""The colour bar of a curvature view never covers the drawing of a fitted view: the fit frames
the drawing beside the strip the bar takes (:func:`app.scene.colour_bar.reserved_width`), in 2-D
mode and in 3-D, whether the colour or the view was chosen first."""
from __future__ import annotations

import numpy as np
import pytest
from PyQt6.QtWidgets import QApplication

from app.scene.framing import MARGIN, frame_points
from core.design.io import load_design
from tests.app.conftest import EXAMPLES, save_grab
from tests.app.scene.test_framing import random_view, screen
from tests.pixels import rendered, rendered_without


@pytest.mark.parametrize("seed", range(8))
@pytest.mark.parametrize("parallel", [False, True])
@pytest.mark.parametrize("reserve", [0.15, 0.4])
def test_a_fit_with_a_reserved_strip_keeps_it_free_and_centres_the_drawing_in_the_rest(
        seed: int, parallel: bool, reserve: float) -> None:
    points, camera, aspect = random_view(seed, parallel)
    assert frame_points(camera, points, aspect, reserve=reserve)
    xy = screen(camera, points, aspect)
    low, high = xy.min(axis=0), xy.max(axis=0)
    free_right = 1 - 2 * reserve                       # the free part's right edge in [-1, 1]
    # screen coordinates are O(1); the bisection and VTK's 4x4 matrix round to a few ulps of them
    assert low[0] >= -1 - 1e-12 and high[0] <= free_right + 1e-12 and (np.abs(xy[:, 1]) <= 1 + 1e-12).all()
    np.testing.assert_allclose(1 + low[0], free_right - high[0], atol=1e-9)     # centred in the free part
    np.testing.assert_allclose(1 + low[1], 1 - high[1], atol=1e-9)
    filled = max((high[0] - low[0]) / (free_right + 1), (high[1] - low[1]) / 2)
    assert np.isclose(filled, 1 / MARGIN, rtol=1e-9), "the limiting axis fills 1 / MARGIN of the free part"


def colour_by(window, mode: str) -> None:  # type: ignore[no-untyped-def]
    """Choose ``mode`` in the Properties panel's Colour box, as a user does."""
    combo = window.surface_properties.color_mode
    assert combo.isVisible()
    combo.setCurrentIndex(combo.findData(mode))
    QApplication.processEvents()


def bar_rectangle(window) -> tuple[float, float, float, float]:  # type: ignore[no-untyped-def]
    """The colour bar's box in display pixels (x0, y0, x1, y1), from its own coordinates."""
    renderer = window.plotter.renderer
    bars = list(window.plotter.scalar_bars.values())
    assert len(bars) == 1
    x0, y0 = bars[0].GetPositionCoordinate().GetComputedDisplayValue(renderer)
    x1, y1 = bars[0].GetPosition2Coordinate().GetComputedDisplayValue(renderer)
    return float(x0), float(y0), float(x1), float(y1)


def surface_rectangle(window, view, two_d: bool) -> tuple[float, float, float, float]:  # type: ignore[no-untyped-def]
    """The surface's screen box (display pixels): of its bounding box's eight corners looking
    straight down in 2-D mode; of its mesh's points in an oblique 3-D view (where the box's
    corners stand off the surface)."""
    from app.scene.projection import world_to_display

    b = view.actors["surface"].GetBounds()
    corners = np.array([[x, y, z] for x in b[0:2] for y in b[2:4] for z in b[4:6]])
    points = corners if two_d else np.asarray(view.surface_mesh.points, float)
    xy = world_to_display(window.plotter.renderer, points)
    return float(xy[:, 0].min()), float(xy[:, 1].min()), float(xy[:, 0].max()), float(xy[:, 1].max())


def rendered_alone(window, keep: list, also_hidden: tuple = ()) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The view with only the 3-D actors ``keep`` shown (2-D ones, the bar, stay unless named in
    ``also_hidden``)."""
    actors = window.plotter.renderer.GetActors()
    shown = [actors.GetItemAsObject(i) for i in range(actors.GetNumberOfItems())]
    return rendered_without(window, [a for a in shown if a.GetVisibility() and a not in keep] + list(also_hidden))


def changed(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(a - b).max(axis=-1) > 30


@pytest.mark.gui
@pytest.mark.parametrize("order", ["colour, then 2-D", "2-D, then colour", "colour, then 3-D fit"])
@pytest.mark.parametrize("size", [(1280, 860), (900, 700)])
def test_the_colour_bar_never_covers_the_surface(window, order: str, size: tuple[int, int]) -> None:  # type: ignore[no-untyped-def]
    window.resize(*size)
    design = load_design(EXAMPLES / "surface-modes.json")
    window.load_design(type(design)(design.objects[:1]))         # one surface, selected
    QApplication.processEvents()
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    QApplication.processEvents()
    view = window.scene.views[object_id]
    two_d = window.table.action("view.two_d")
    if order == "2-D, then colour":
        two_d.trigger()
        colour_by(window, "gaussian")
    elif order == "colour, then 2-D":
        colour_by(window, "gaussian")
        two_d.trigger()
    else:
        colour_by(window, "gaussian")
        window.set_view("iso")
    assert two_d.isChecked() == (order != "colour, then 3-D fit")
    shot = rendered(window)
    name = f"colour-bar-room-{order.replace(', ', '-').replace(' ', '')}-{size[0]}"
    save_grab(window, name)
    bx0, by0, bx1, by1 = bar_rectangle(window)
    sx0, sy0, sx1, sy1 = surface_rectangle(window, view, two_d.isChecked())
    overlap_x, overlap_y = min(bx1, sx1) - max(bx0, sx0), min(by1, sy1) - max(by0, sy0)
    assert overlap_x <= 0 or overlap_y <= 0, (f"bar {bx0:.0f}..{bx1:.0f} x {by0:.0f}..{by1:.0f}, "
                                              f"surface {sx0:.0f}..{sx1:.0f} x {sy0:.0f}..{sy1:.0f}")
    # the pixels: those the bar draws and those the surface draws are apart (the bar's, on an
    # empty view: hiding the bar frees its strip, and the fit, left as it was, takes it back)
    bar = next(iter(window.plotter.scalar_bars.values()))
    bar_px = changed(rendered_alone(window, []), rendered_alone(window, [], also_hidden=[bar]))
    surface_px = changed(shot, rendered_without(window, [view.actors["surface"]]))
    assert bar_px.sum() > 500 and surface_px.sum() > 5000
    assert not (bar_px & surface_px).any(), f"{int((bar_px & surface_px).sum())} pixels of the surface under the bar"
    cols = np.nonzero(surface_px.any(axis=0))[0]
    assert cols.max() < np.nonzero(bar_px.any(axis=0))[0].min()


@pytest.mark.gui
def test_the_strip_is_given_back_when_the_colour_bar_goes(window) -> None:  # type: ignore[no-untyped-def]
    from app.scene.colour_bar import reserved_width

    design = load_design(EXAMPLES / "surface-modes.json")
    window.load_design(type(design)(design.objects[:1]))
    QApplication.processEvents()
    object_id = window.doc.ids()[0]
    window.doc.select(object_id)
    QApplication.processEvents()
    view = window.scene.views[object_id]
    window.table.action("view.two_d").trigger()
    colour_by(window, "mean")
    rendered(window)
    renderer = window.plotter.renderer
    assert reserved_width(renderer) > 0
    narrow = surface_rectangle(window, view, True)
    colour_by(window, "plain")
    rendered(window)
    assert reserved_width(renderer) == 0 and not window.plotter.scalar_bars
    wide = surface_rectangle(window, view, True)
    assert wide[2] - wide[0] > narrow[2] - narrow[0] + 10, "the fit takes the whole width again"
