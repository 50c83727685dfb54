"""Redraw at most once per turn of the event loop — a drag's many changes cost one redraw —
and not at all while hidden: a hidden panel only remembers that it is stale and redraws when
it is shown again. Panels mix this in, define ``refresh`` and call :meth:`redrawn` at its start.

A panel that is dear to draw sets ``min_interval_s``: a redraw then waits until that long after
the last one, so that during a drag it redraws every few frames of the 3-D view instead of every
frame (an edit at rest is shown within the interval, too short to notice)."""
from __future__ import annotations

import time

from PyQt6.QtCore import QTimer


class LazyRedraw:
    shown = True                 # False while the panel's tab is behind another
    _pending = False             # a redraw is scheduled for the end of this turn
    _stale = False               # edits arrived while hidden
    min_interval_s = 0.0         # the least time from one redraw to the next
    _last_redraw = float("-inf")

    def refresh(self) -> None:
        raise NotImplementedError

    def schedule(self, *_: object) -> None:
        if not self.shown:
            self._stale = True
        elif not self._pending:
            self._pending = True
            wait = max(0.0, self._last_redraw + self.min_interval_s - time.perf_counter())
            QTimer.singleShot(int(wait * 1000), self.refresh)

    def set_shown(self, on: bool) -> None:
        """Whether the panel can be seen (a dock's ``visibilityChanged``)."""
        self.shown = bool(on)
        if self.shown and self._stale:
            self.schedule()

    def redrawn(self) -> None:
        self._pending = self._stale = False
        self._last_redraw = time.perf_counter()
