"""Level of detail while the user interacts: cheaper frames while a mouse button is down, full
quality again shortly after the release.

On software OpenGL (llvmpipe) the FXAA pass is most of a small design's frame, so every frame
during a drag or a camera move is drawn without it, and translucent meshes (the rational view's
cone, the hulls) are blended in their drawing order instead of VTK's order-independent
translucency, whose extra full-window passes are dear too. Large scenes are then still dominated by
their geometry: wide lines are drawn several times over and sphere-shaded points need a fragment
shader per pixel (1-pixel lines and flat points nearly halve a long curve's frame; the figures:
benchmarks/README.md). So when a cheap frame still takes longer than ``THIN_FRAME_SECONDS``, the
rest of the interaction also draws lines one pixel wide and points flat. A single-shot timer
restores everything and draws one still frame once the interaction has ended.
``KNOTWORK_FULL_QUALITY=1`` keeps full quality throughout (the benchmark compares both).

Large objects draw as much as the screen can show (:mod:`.screen_detail`): a view registered with
:func:`follow_detail` is told the screen and the pixel spacing to keep, with a spacing of a pixel
or so for still frames and a few pixels while the user interacts, and again whenever the camera or
the view's size changes before a still frame. Small designs keep every sample, so what a drag of
an ordinary design shows never changes.
"""
from __future__ import annotations

import os
import time
import weakref
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
from PyQt6.QtCore import QTimer

from .screen_detail import MOVING, STILL, Screen, Spacing, camera_key, screen_of

#: after the release, so that wheel notches in quick succession stay cheap; the
#: still frame then lands well inside the 150 ms a person reads as "immediately"
RESTORE_DELAY_MS = 30
#: Qt composes the whole window around the GL view for every frame (~15 ms on llvmpipe), so a
#: render slower than this cannot reach 30 frames per second
THIN_FRAME_SECONDS = 0.015
FULL_QUALITY_VARIABLE = "KNOTWORK_FULL_QUALITY"


@dataclass(frozen=True)
class Detail:
    """What a view is told: the screen (None before the first frame) and the spacing to keep."""
    screen: Screen | None
    spacing: Spacing

    @property
    def moving(self) -> bool:
        return self.spacing is MOVING


FULL_DETAIL = Detail(None, STILL)
DetailListener = Callable[[Detail], None]
_listeners: "weakref.WeakKeyDictionary[Any, list[DetailListener]]" = weakref.WeakKeyDictionary()
_told: "weakref.WeakKeyDictionary[Any, Detail]" = weakref.WeakKeyDictionary()


def follow_detail(plotter: Any, listener: DetailListener) -> Detail:
    """Call ``listener(detail)`` whenever the detail of ``plotter``'s frames changes; returns
    the detail in force now, for the view to start with."""
    _listeners.setdefault(plotter, []).append(listener)
    return _told.get(plotter, FULL_DETAIL)


def forget_detail(plotter: Any, listener: DetailListener) -> None:
    """Stop calling ``listener`` (the view is removed)."""
    listeners = _listeners.get(plotter, [])
    if listener in listeners:
        listeners.remove(listener)


def coarse_indices(count: int, step: int) -> np.ndarray:
    """Which of ``count`` samples along one direction a mesh shows: every ``step``-th and always
    the last (the curve still reaches its end, the surface its border)."""
    shown = np.arange(0, count, max(step, 1))
    return shown if shown[-1] == count - 1 else np.append(shown, count - 1)


def full_quality_forced() -> bool:
    """Whether the environment asks for full quality during interaction too."""
    return os.environ.get(FULL_QUALITY_VARIABLE, "") not in ("", "0")


class RenderQuality:
    """Switches a plotter's renderer between its full quality and cheap interactive frames.

    ``render`` draws one frame (``plotter.render`` or, better, a coalescing request, so that the
    still frame and a frame already asked for are one); it is called once when full quality
    returns. Interactions nest: a camera move started inside a drag ends
    with the drag.
    """

    def __init__(self, plotter: Any, render: Callable[[], None], *, keep_full: bool | None = None) -> None:
        self.plotter = plotter
        self.render = render
        self.keep_full = full_quality_forced() if keep_full is None else keep_full
        self.interacting = False
        self.thin = False                       # lines 1 px and points flat, for heavy scenes
        self._fxaa_wanted = False
        self._oit_wanted = True
        self._thinned: list[tuple[Any, float, bool]] = []        # (property, line width, spheres)
        self._frame_began = 0.0
        self._detail_key: tuple[Any, ...] | None = None       # the camera the views were last told of
        self._restore_timer = QTimer(plotter)                    # dies with the view
        self._restore_timer.setSingleShot(True)
        self._restore_timer.setInterval(RESTORE_DELAY_MS)
        self._restore_timer.timeout.connect(self._restore)
        plotter.ren_win.AddObserver("StartEvent", self._frame_start)
        plotter.ren_win.AddObserver("EndEvent", self._frame_end)

    @property
    def full(self) -> bool:
        """True while frames are drawn at full quality."""
        return not self.interacting or self.keep_full

    def set_fxaa(self, on: bool) -> None:
        """Anti-aliasing (FXAA) for the still frames: at once, or from the next still frame when
        the user is interacting (the cheap frames go without it)."""
        if self.interacting and not self.keep_full:
            self._fxaa_wanted = bool(on)
        else:
            self.plotter.renderer.SetUseFXAA(bool(on))

    def begin_interaction(self) -> None:
        """A button went down (drag or camera): draw the following frames cheaply."""
        self._restore_timer.stop()
        if self.interacting:
            return
        renderer = self.plotter.renderer
        self._fxaa_wanted = bool(renderer.GetUseFXAA())
        self._oit_wanted = bool(renderer.GetUseOIT())
        self.interacting = True
        if not self.keep_full:
            renderer.SetUseFXAA(False)
            renderer.SetUseOIT(False)       # translucent meshes (cone, hulls) blended in order: no extra passes
            self._tell_views(moving=True)

    def end_interaction(self, at_once: bool = False) -> None:
        """The button is up: full quality and one still frame after ``RESTORE_DELAY_MS`` (camera
        gestures, which often follow one another), or ``at_once`` (a point drag has ended: its
        last frame is then already the still one)."""
        if not self.interacting:
            return
        if at_once:
            self._restore_timer.stop()
            self._restore()
        else:
            self._restore_timer.start()

    def _restore(self) -> None:
        self.interacting = False
        if self.keep_full:
            return
        self.plotter.renderer.SetUseFXAA(self._fxaa_wanted)
        self.plotter.renderer.SetUseOIT(self._oit_wanted)
        for prop, width, spheres in self._thinned:
            prop.SetLineWidth(width)
            prop.SetRenderPointsAsSpheres(spheres)
        self._thinned, self.thin = [], False
        self._tell_views(moving=False)
        self.render()

    def _tell_views(self, moving: bool) -> None:
        renderer = self.plotter.renderer
        self._detail_key = camera_key(renderer)
        detail = Detail(screen_of(renderer), MOVING if moving else STILL)
        _told[self.plotter] = detail
        for listener in list(_listeners.get(self.plotter, [])):
            listener(detail)

    def _frame_start(self, _obj: Any, _event: str) -> None:
        # a still frame after the camera or the view's size changed: the views first fit their
        # detail to the new screen (the meshes change before VTK draws them)
        still = not self.interacting or self.keep_full
        if still and camera_key(self.plotter.renderer) != self._detail_key:
            self._tell_views(moving=False)
        self._frame_began = time.perf_counter()

    def _frame_end(self, _obj: Any, _event: str) -> None:
        slow = time.perf_counter() - self._frame_began > THIN_FRAME_SECONDS
        if slow and self.interacting and not self.keep_full and not self.thin:
            self._thin_out()

    def _thin_out(self) -> None:
        """From the next frame on: every line one pixel wide, every point flat."""
        self.thin = True
        actors = self.plotter.renderer.GetActors()
        actors.InitTraversal()
        for _ in range(actors.GetNumberOfItems()):
            prop = actors.GetNextActor().GetProperty()
            self._thinned.append((prop, prop.GetLineWidth(), bool(prop.GetRenderPointsAsSpheres())))
            prop.SetLineWidth(1.0)
            prop.SetRenderPointsAsSpheres(False)

    def watch_camera(self, style: Any) -> None:
        """Follow the camera gestures of a VTK interactor style (rotate, pan, zoom, spin)."""
        style.AddObserver("StartInteractionEvent", lambda _obj, _event: self.begin_interaction())
        style.AddObserver("EndInteractionEvent", lambda _obj, _event: self.end_interaction())
