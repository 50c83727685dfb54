"""Redraw at most once per turn of the event loop — a drag's many changes cost one redraw —
and not at all while hidden: a hidden panel only remembers that it is stale and redraws when
it is shown again. Panels mix this in, define ``refresh`` and call :meth:`redrawn` at its start."""
from __future__ import annotations

from PyQt6.QtCore import QTimer


class LazyRedraw:
    shown = True                 # False while the panel's tab is behind another
    _pending = False             # a redraw is scheduled for the end of this turn
    _stale = False               # edits arrived while hidden

    def refresh(self) -> None:
        raise NotImplementedError

    def schedule(self, *_: object) -> None:
        if not self.shown:
            self._stale = True
        elif not self._pending:
            self._pending = True
            QTimer.singleShot(0, self.refresh)

    def set_shown(self, on: bool) -> None:
        """Whether the panel can be seen (a dock's ``visibilityChanged``)."""
        self.shown = bool(on)
        if self.shown and self._stale:
            self.schedule()

    def redrawn(self) -> None:
        self._pending = self._stale = False
