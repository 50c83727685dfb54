"""The gumball: handles at the selection's centre, as Rhino's: an arrow per world
axis moves the selection along it, a quarter ring rotates it about that axis through the centre,
a box on the shaft scales it along that axis (Shift at the press: uniformly); Ctrl rounds to
steps (the design's snapping step, 15°, 0.1).

The handles are drawn with a length that is a fixed share of the view's height at the centre, so
they keep their size on screen: they are redrawn when the camera moves (zoom, rotate) as well as
when the selection does. A press within a few pixels of a handle takes the drag before any control
point does; each move turns the cursor into the 4 × 4 map the handle asks for
(:mod:`app.interaction.gumball_handles`). The owner previews and commits the map (one undo step,
through :mod:`core.transforms`); this module measures the gesture and draws the handles.
"""
from __future__ import annotations

from typing import Callable

import numpy as np

from .gumball_handles import HANDLES, Gesture, Handle, View, hit, polyline
from .tool import Tool, ToolContext, ViewEvent

#: the arrows' length as a share of the world height the view shows at the centre
SCREEN_SHARE = 0.18
COLOURS = ("#e53935", "#43a047", "#1e88e5")
GRABBED = "#fdd835"
WIDTHS = {"move": 5, "rotate": 4, "scale": 3}


class Gumball(Tool):
    """The handles of one view and their drag; ``centre()`` is the selection's centre (None: no
    selection), ``preview(matrix)`` shows the selection mapped, ``commit(matrix, text)`` makes the
    map one undo step, ``restore()`` puts the selection back; ``step()`` is the Ctrl move step."""

    name = "gumball"

    def __init__(self, ctx: ToolContext, centre: Callable[[], np.ndarray | None],
                 preview: Callable[[np.ndarray], None], commit: Callable[[np.ndarray, str], None],
                 restore: Callable[[], None], step: Callable[[], float]) -> None:
        self.ctx = ctx
        self.centre, self.preview, self.commit, self.restore, self.step = centre, preview, commit, restore, step
        self.sketch = ctx.sketch()
        self.enabled = False
        self.gesture: Gesture | None = None
        self.drawn: tuple[object, ...] | None = None       # what the handles were last drawn for
        self.anchor: np.ndarray | None = None               # the selection's centre, when shown
        ctx.renderer.AddObserver("StartEvent", self._before_render)

    def length(self, centre: np.ndarray) -> float:
        """World length of an arrow at ``centre``: a share of the height the view shows there."""
        camera = self.ctx.renderer.GetActiveCamera()
        if camera.GetParallelProjection():
            height = 2.0 * camera.GetParallelScale()
        else:
            distance = float(np.linalg.norm(np.array(camera.GetPosition()) - centre))
            height = 2.0 * distance * np.tan(np.radians(camera.GetViewAngle()) / 2.0)
        return SCREEN_SHARE * height if height > 0 else 1.0

    def placement(self) -> tuple[np.ndarray, float] | None:
        """(centre, arrow length) of the handles, or None when the gumball is not shown. During
        a drag the handles ride with the selection (moved by the gesture's map). The selection's
        centre is read when the selection or the design changes (:meth:`refresh`), not per frame."""
        if self.gesture is not None:
            centre = (self.gesture.matrix() @ np.append(self.gesture.centre, 1.0))[:3]
        elif self.enabled and self.anchor is not None:
            centre = self.anchor
        else:
            return None
        return centre, self.length(centre)

    def arrows(self) -> list[tuple[np.ndarray, np.ndarray]] | None:
        """(start, end) of the x, y, z arrows, or None when the gumball is not shown."""
        placed = self.placement()
        if placed is None:
            return None
        centre, length = placed
        return [(centre, centre + length * np.eye(3)[k]) for k in range(3)]

    def handle_points(self, handle: Handle, placed: tuple[np.ndarray, float] | None = None,
                      view: View | None = None) -> np.ndarray | None:
        """The world polyline of one handle as drawn now (None: not shown in this view)."""
        placed = self.placement() if placed is None else placed
        view = View.of(self.ctx.renderer) if view is None else view
        return None if placed is None or not view.shows(handle) else polyline(handle, *placed, view)

    def _draw(self) -> None:
        """Give every handle's actor its polyline for the current camera (None hides it)."""
        grabbed = None if self.gesture is None else self.gesture.handle
        placed, view = self.placement(), View.of(self.ctx.renderer)
        for handle in HANDLES:
            colour = GRABBED if handle == grabbed else COLOURS[handle.axis]
            points = None if placed is None else self.handle_points(handle, placed, view)
            self.sketch.line(handle.name, points, color=colour, line_width=WIDTHS[handle.kind])
            actor = self.sketch.actors.get(handle.name)
            if actor is not None:                  # the colour of an existing actor (grabbed or not)
                actor.GetProperty().SetColor(*(int(colour[i:i + 2], 16) / 255 for i in (1, 3, 5)))
        self.drawn = self._layout()

    def _layout(self) -> tuple[object, ...] | None:
        placed = self.placement()
        if placed is None:
            return None
        camera = self.ctx.renderer.GetActiveCamera()
        return (round(placed[1], 9), camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp())

    def refresh(self) -> None:
        """Read the selection's centre again and redraw (the selection, the design or the
        toggle changed); during a drag the gesture moves the handles itself."""
        if self.gesture is None:
            self.anchor = self.centre() if self.enabled else None
        self._draw()
        self.ctx.request_render()

    def _before_render(self, *_: object) -> None:
        """Keep the handles' size on screen and their faces to the viewer when the camera moves
        (zoom, rotate): redrawn in place, just before the frame."""
        if self.enabled and self.gesture is None and self.drawn is not None and self._layout() != self.drawn:
            self._draw()

    def set_enabled(self, on: bool) -> None:
        self.enabled = bool(on)
        self.refresh()

    def hit(self, x: float, y: float) -> Handle | None:
        """The handle under display pixel (x, y), if any (the nearest)."""
        placed = self.placement()
        return None if placed is None else hit(self.ctx.renderer, x, y, *placed)

    # ------------------------------------------------------------------ the drag (a tool)
    def press(self, ev: ViewEvent) -> bool:
        handle = self.hit(ev.x, ev.y)
        centre = self.anchor if handle is not None else None
        if handle is None or centre is None:
            return False
        gesture = Gesture.begin(self.ctx.renderer, handle, ev.x, ev.y, np.asarray(centre, float), ev.shift)
        if gesture is None:
            return False
        gesture.step = self.step()
        self.gesture = gesture
        self.ctx.quality.begin_interaction()
        self.refresh()
        return True

    def move(self, ev: ViewEvent) -> None:
        gesture = self.gesture
        if gesture is None:
            return
        gesture.update(self.ctx.renderer, ev.x, ev.y, ev.ctrl)
        self.preview(gesture.matrix())
        self._draw()                               # the handles ride with the gesture

    def _end(self) -> Gesture | None:
        gesture, self.gesture = self.gesture, None
        self.ctx.quality.end_interaction(at_once=True)
        return gesture

    def release(self, ev: ViewEvent) -> None:
        gesture = self._end()
        if gesture is not None and not gesture.is_identity():
            self.commit(gesture.matrix(), gesture.describe())
        elif gesture is not None:
            self.restore()
        self.refresh()

    def cancel(self) -> bool:
        gesture = self._end()
        if gesture is None:
            return False
        self.restore()
        self.refresh()
        return True
