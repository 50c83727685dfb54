"""Selection in the view as a tool (the rules are :mod:`app.interaction.click_select`'s): Shift+
press off the control points draws a rubber band that adds what it encloses (a Shift+click that
did not move toggles the object under it); a plain click that the camera had (a press and
release without a turn) selects the object under it, or deselects on empty space."""
from __future__ import annotations

from typing import Any, Callable

from .click_select import CLICK_PIXELS, ClickSelect
from .rubber_band import RubberBand
from .tool import Tool, ToolContext, ViewEvent


class BandSelect(Tool):
    name = "band_select"

    def __init__(self, ctx: ToolContext, pick_actors: Callable[[], dict[Any, int]]) -> None:
        self.ctx = ctx
        self.band = RubberBand(ctx.plotter)
        self.clicks = ClickSelect(ctx.doc, lambda: ctx.renderer, pick_actors, ctx.notify)
        self._pressed: ViewEvent | None = None

    def press(self, ev: ViewEvent) -> bool:
        if not ev.shift:
            return False
        self._pressed = ev
        self.band.begin(ev.x, ev.y)
        return True

    def move(self, ev: ViewEvent) -> None:
        self.band.extend(ev.x, ev.y)

    def release(self, ev: ViewEvent) -> None:
        pressed, self._pressed = self._pressed, None
        rect = self.band.end()
        if rect is not None:
            self.clicks.band(rect)
        elif pressed is not None and max(abs(pressed.x - ev.x), abs(pressed.y - ev.y)) <= CLICK_PIXELS:
            self.clicks.click(pressed.x, pressed.y, shift=True)

    def cancel(self) -> bool:
        if self._pressed is None:
            return False
        self._pressed = None
        self.band.end()
        return True

    def click(self, ev: ViewEvent) -> bool:
        self.clicks.click(ev.x, ev.y, ev.shift)
        return True
