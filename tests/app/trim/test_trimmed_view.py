"""The trimmed surface in the editor's view: the hole is seen (pixels), the trim edges are
drawn, and a control point drag moves the mesh without cutting the trim again."""
from __future__ import annotations

import numpy as np
import pytest

from core.construct.conics import circle
from core.design.model import SurfaceDisplay, SurfaceObject, TrimmedSurfaceObject, trimmed_object
from core.geometry.surface import BSplineSurface
from core.trim.model import TrimLoop, domain_loop, oriented_trim
from tests.app.trim.conftest import shown_from_above

pytestmark = pytest.mark.gui

COLOUR = "#2ca02c"


def plate() -> TrimmedSurfaceObject:
    g = np.meshgrid(np.linspace(0, 4, 4), np.linspace(0, 4, 4), indexing="ij")
    s = BSplineSurface(np.stack([g[0], g[1], np.zeros((4, 4))], -1), (3, 3))
    t = oriented_trim(s, domain_loop(s), [TrimLoop((circle(0.25, (0.5, 0.5)),))])
    return trimmed_object(SurfaceObject("plate", s, SurfaceDisplay(color=COLOUR, show_net=False, show_points=False)), t)


def shown(plotter, obj):  # type: ignore[no-untyped-def]
    scene, view = shown_from_above(plotter, obj)
    return scene, view, np.asarray(plotter.screenshot(None, return_img=True))[..., :3].astype(int)


def pixel(plotter, image: np.ndarray, world: list[float]) -> np.ndarray:  # type: ignore[no-untyped-def]
    renderer = plotter.renderer
    renderer.SetWorldPoint(*world, 1.0)
    renderer.WorldToDisplay()
    x, y, _ = renderer.GetDisplayPoint()
    return image[image.shape[0] - 1 - int(round(y)), int(round(x))]


def greenish(rgb: np.ndarray) -> bool:
    return bool(rgb[1] > rgb[0] + 40 and rgb[1] > rgb[2] + 40)


def test_the_hole_is_seen_and_its_edge_drawn(plotter) -> None:  # type: ignore[no-untyped-def]
    _, _, image = shown(plotter, plate())
    assert greenish(pixel(plotter, image, [0.6, 0.6, 0]))                 # the plate
    assert not greenish(pixel(plotter, image, [2.0, 2.0, 0]))             # the hole's centre: the background
    assert greenish(pixel(plotter, image, [3.4, 2.0, 0]))
    # the trim edge: a dark ring at radius 1 (0.25 of the 4-wide domain)
    angles = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    rim = [pixel(plotter, image, [2 + np.cos(a), 2 + np.sin(a), 0]) for a in angles]
    assert sum(int(np.max(p)) < 110 for p in rim) >= 9


def test_the_same_surface_untrimmed_covers_the_hole(plotter) -> None:  # type: ignore[no-untyped-def]
    _, _, image = shown(plotter, SurfaceObject("whole", plate().surface, plate().display))
    assert greenish(pixel(plotter, image, [2.0, 2.0, 0]))


def test_a_drag_moves_the_mesh_and_keeps_the_cut(plotter) -> None:  # type: ignore[no-untyped-def]
    obj = plate()
    scene, view, _ = shown(plotter, obj)
    cut = view._tessellation
    before = np.asarray(view.surface_mesh.points).copy()
    moved = obj.with_points([(1, 1)], [[1.3, 1.3, 0.8]])
    scene.update(0, moved, [(1, 1)])
    after = np.asarray(view.surface_mesh.points)
    assert view._tessellation is cut and after.shape == before.shape and np.abs(after[:, 2]).max() > 0.05
    # the mesh is the surface at the cut's (u, v): check against the surface itself
    uv = cut.uv[::37]
    exact = np.array([moved.surface.evaluate([a], [b])[0, 0] for a, b in uv])
    np.testing.assert_allclose(after[::37], exact, atol=1e-12)
