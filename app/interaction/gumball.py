"""The gumball (issue 22 §2): three axis arrows at the selection's centre; a press on one drags the
selection along that world axis.

The arrows are drawn with a length that is a fixed share of the view's height, so they stay the same
size on screen. A press within :data:`PICK_PIXELS` of an arrow (its screen segment) takes the drag
before any control point does; each move asks for the offset ``s * axis`` where ``s`` is the
parameter of the point of the axis line nearest the cursor's ray, minus where the press met it (so
the selection does not jump); Ctrl rounds ``s`` to a step. The owner previews and commits the move
(one undo step, through :mod:`core.transforms`); this module only measures the gesture.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Callable

import numpy as np

from app.scene.projection import axis_target, world_to_display
from app.scene.sketch import Sketch

if TYPE_CHECKING:
    from .drag import PointDragger

PICK_PIXELS = 8.0
#: the arrows' length as a share of the world height the view shows at the centre
SCREEN_SHARE = 0.18
COLOURS = ("#e53935", "#43a047", "#1e88e5")
NAMES = ("gumball-x", "gumball-y", "gumball-z")


@dataclass
class GumballGrab:
    axis: int
    centre: np.ndarray
    start_s: float
    offset: np.ndarray


def segment_distance(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    """Distance from the 2-D point ``p`` to the segment ``a b``."""
    ab = b - a
    length2 = float(ab @ ab)
    s = 0.0 if length2 == 0.0 else min(max(float((p - a) @ ab) / length2, 0.0), 1.0)
    return float(np.linalg.norm(a + s * ab - p))


class Gumball:
    """The arrows of one view and their drag; ``centre()`` is the selection's centre (None: no
    selection), ``preview(offset)`` shows the selection moved, ``commit(offset)`` makes the move
    one undo step, ``restore()`` puts the selection back; ``step()`` is the Ctrl snapping step."""

    def __init__(self, dragger: "PointDragger", request_render: Callable[[], None],
                 centre: Callable[[], np.ndarray | None], preview: Callable[[np.ndarray], None],
                 commit: Callable[[np.ndarray], None], restore: Callable[[], None],
                 step: Callable[[], float]) -> None:
        self.dragger, self.request_render = dragger, request_render
        self.centre, self.preview, self.commit, self.restore, self.step = centre, preview, commit, restore, step
        self.sketch = Sketch(dragger.plotter)
        self.enabled = False
        self.grab: GumballGrab | None = None

    def length(self, centre: np.ndarray) -> float:
        """World length of an arrow at ``centre``: a share of the height the view shows there."""
        camera = self.dragger.renderer.GetActiveCamera()
        if camera.GetParallelProjection():
            height = 2.0 * camera.GetParallelScale()
        else:
            distance = float(np.linalg.norm(np.array(camera.GetPosition()) - centre))
            height = 2.0 * distance * np.tan(np.radians(camera.GetViewAngle()) / 2.0)
        return SCREEN_SHARE * height if height > 0 else 1.0

    def arrows(self) -> list[tuple[np.ndarray, np.ndarray]] | None:
        """(start, end) of the x, y, z arrows, or None when the gumball is not shown."""
        centre = self.centre() if self.enabled else None
        if centre is None:
            return None
        if self.grab is not None:
            centre = self.grab.centre + self.grab.offset
        length = self.length(centre)
        return [(centre, centre + length * np.eye(3)[k]) for k in range(3)]

    def refresh(self) -> None:
        arrows = self.arrows()
        for k, name in enumerate(NAMES):
            self.sketch.line(name, None if arrows is None else np.array(arrows[k]), color=COLOURS[k], line_width=5)
        self.request_render()

    def set_enabled(self, on: bool) -> None:
        self.enabled = bool(on)
        self.refresh()

    def hit(self, x: float, y: float) -> int | None:
        """The axis whose arrow is under display pixel (x, y), if any (the nearest)."""
        arrows = self.arrows()
        if arrows is None:
            return None
        xy = np.array([x, y], float)
        best: tuple[float, int] | None = None
        for k, (a, b) in enumerate(arrows):
            screen = world_to_display(self.dragger.renderer, np.array([a, b]))
            d = segment_distance(xy, screen[0], screen[1])
            if d <= PICK_PIXELS and (best is None or d < best[0]):
                best = (d, k)
        return None if best is None else best[1]

    def _s(self, x: float, y: float, axis: int, centre: np.ndarray) -> float:
        return float((axis_target(self.dragger.renderer, x, y, centre, axis) - centre)[axis])

    # ------------------------------------------------------------------ the drag (a dragger handle)
    def press(self, x: float, y: float) -> bool:
        axis = self.hit(x, y)
        centre = self.centre() if axis is not None else None
        if axis is None or centre is None:
            return False
        self.grab = GumballGrab(axis, centre, self._s(x, y, axis, centre), np.zeros(3))
        self.dragger.quality.begin_interaction()
        return True

    def move(self, x: float, y: float) -> None:
        grab = self.grab
        if grab is None:
            return
        s = self._s(x, y, grab.axis, grab.centre) - grab.start_s
        if self.dragger.plotter.iren.interactor.GetControlKey():
            step = self.step()
            s = float(np.round(s / step) * step)
        grab.offset = s * np.eye(3)[grab.axis]
        self.preview(grab.offset)
        self.refresh()

    def _end(self) -> GumballGrab | None:
        grab, self.grab = self.grab, None
        self.dragger.quality.end_interaction(at_once=True)
        return grab

    def release(self) -> None:
        grab = self._end()
        if grab is not None and np.any(grab.offset):
            self.commit(grab.offset)
        elif grab is not None:
            self.restore()
        self.refresh()

    def cancel(self) -> bool:
        grab = self._end()
        if grab is None:
            return False
        self.restore()
        self.refresh()
        return True
