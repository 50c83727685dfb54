"""Level of detail while the user interacts: cheaper frames while a mouse button is down, full
quality again shortly after the release.

On software OpenGL (llvmpipe under Xvfb) the FXAA pass costs about 19 of the 24 ms of a
seven-point curve's frame, so frames during a drag or a camera move are drawn without it; a
single-shot timer restores it and draws one still frame once the interaction has ended. Setting
``KNOTWORK_FULL_QUALITY=1`` keeps full quality throughout (the benchmark compares both).
"""
from __future__ import annotations

import os
from typing import Any, Callable

from PyQt6.QtCore import QTimer

#: after the release, so that wheel notches in quick succession stay cheap; the
#: still frame then lands well inside the 150 ms a person reads as "immediately"
RESTORE_DELAY_MS = 50
FULL_QUALITY_VARIABLE = "KNOTWORK_FULL_QUALITY"


def full_quality_forced() -> bool:
    """Whether the environment asks for full quality during interaction too."""
    return os.environ.get(FULL_QUALITY_VARIABLE, "") not in ("", "0")


class RenderQuality:
    """Switches a plotter's renderer between its full quality and a cheap interactive mode.

    ``render`` draws one frame (``plotter.render`` or a coalescing request); it is called once
    when full quality returns. Interactions nest: a camera move started inside a drag ends
    with the drag.
    """

    def __init__(self, plotter: Any, render: Callable[[], None], *, keep_full: bool | None = None) -> None:
        self.plotter = plotter
        self.render = render
        self.keep_full = full_quality_forced() if keep_full is None else keep_full
        self.interacting = False
        self._fxaa_wanted = False
        self._restore_timer = QTimer()
        self._restore_timer.setSingleShot(True)
        self._restore_timer.setInterval(RESTORE_DELAY_MS)
        self._restore_timer.timeout.connect(self._restore)

    @property
    def full(self) -> bool:
        """True while frames are drawn at full quality."""
        return not self.interacting or self.keep_full

    def begin_interaction(self) -> None:
        """A button went down (drag or camera): draw the following frames cheaply."""
        self._restore_timer.stop()
        if self.interacting:
            return
        renderer = self.plotter.renderer
        self._fxaa_wanted = bool(renderer.GetUseFXAA())
        self.interacting = True
        if not self.keep_full:
            renderer.SetUseFXAA(False)

    def end_interaction(self) -> None:
        """The button is up: full quality and one still frame after ``RESTORE_DELAY_MS``."""
        if self.interacting:
            self._restore_timer.start()

    def _restore(self) -> None:
        self.interacting = False
        if not self.keep_full:
            self.plotter.renderer.SetUseFXAA(self._fxaa_wanted)
            self.render()

    def watch_camera(self, style: Any) -> None:
        """Follow the camera gestures of a VTK interactor style (rotate, pan, zoom, spin)."""
        style.AddObserver("StartInteractionEvent", lambda _obj, _event: self.begin_interaction())
        style.AddObserver("EndInteractionEvent", lambda _obj, _event: self.end_interaction())
