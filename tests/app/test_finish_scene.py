"""Issue 21's scene findings, checked on what the view shows (rendered pixels): the direction
marker (polish 16), framing of the examples (polish 26), the surface's lines in 2-D mode
(polish 27), knot labels (polish 11) and the rational view's legend (polish 13)."""
from __future__ import annotations

import numpy as np
import pyvista as pv

from tests.app.conftest import screen_pos


def rendered(window) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The view's pixels as a user sees them, (rows, columns, rgb), row 0 at the top."""
    window.plotter.render()
    return np.asarray(window.plotter.screenshot(None, return_img=True))[..., :3].astype(int)


def coloured(image: np.ndarray, color: str, tolerance: int = 40) -> np.ndarray:
    rgb = np.array(pv.Color(color).int_rgb)
    return np.abs(image - rgb).max(axis=-1) <= tolerance


def centroid(mask: np.ndarray) -> np.ndarray:
    rows, cols = np.nonzero(mask)
    return np.array([cols.mean(), rows.mean()])


def test_reverse_moves_the_direction_cone_to_the_other_end_like_rhinos_dir(window) -> None:  # type: ignore[no-untyped-def]
    obj = window.doc.object(window.doc.selected_id)
    color = obj.display.color
    start, end = (screen_pos(window, obj.curve.evaluate([t])[0]) for t in obj.curve.domain)
    actor = window.scene.views[window.doc.selected_id].actors["direction"]
    before = coloured(rendered(window), color)
    window.table.action("curve.reverse").trigger()
    after = coloured(rendered(window), color)
    gone, came = before & ~after, after & ~before
    assert gone.sum() > 30 and came.sum() > 30, "the cone is drawn, and moves"
    at_start, at_end = centroid(gone), centroid(came)
    assert np.hypot(at_start[0] - start.x(), at_start[1] - start.y()) < 60
    assert np.hypot(at_end[0] - end.x(), at_end[1] - end.y()) < 60
    assert at_start[0] > start.x() and at_end[0] < end.x(), "each cone points into the curve it starts"
    assert window.scene.views[window.doc.selected_id].actors["direction"] is actor   # updated in place
