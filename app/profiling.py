"""Frame timing log, for the benchmarks: ``KNOTWORK_PROFILE=path knotwork FILE`` appends one
line per event to ``path`` while the editor runs.

Each line is ``kind wall_clock seconds [extra]`` (wall clock from ``time.time()``, so that a
benchmark in another process can put the events on its own time line):

* ``window T 0`` — the main window exists (imports and window construction are done);
* ``render T D full`` — one frame of the 3-D view drawn in D seconds, ``full`` = 1 when at full
  quality (FXAA on), 0 for a cheap interactive frame; T is when the frame was finished;
* ``move T D`` — a drag step (a point, a point on an object, a gumball handle) took D seconds
  (document, scene, panels);
* ``mouse T 0`` — a mouse move reached the 3-D view (Qt event), handled or not;
* ``view T 0 x y width height ratio m00 .. m33`` — after a frame whose camera or placement
  changed: the view's top-left corner on the screen (Qt pixels), its size in device pixels, the
  device pixel ratio and the camera's world -> normalised device matrix, row by row (how a
  benchmark finds a control point on the screen).

Nothing here changes what the editor does; without the variable nothing is installed.
"""
from __future__ import annotations

import os
import time
from pathlib import Path
from typing import IO, Any

from PyQt6.QtCore import QEvent, QObject, QPoint

from app.scene.projection import world_to_clip

PROFILE_VARIABLE = "KNOTWORK_PROFILE"


class FrameLog:
    """Appends event lines to a file, line-buffered so that a killed editor loses nothing."""

    def __init__(self, path: Path) -> None:
        self._file: IO[str] = path.open("a", buffering=1)

    def write(self, kind: str, seconds: float = 0.0, extra: str = "") -> None:
        self._file.write(f"{kind} {time.time():.6f} {seconds:.6f} {extra}\n")


class _MouseMoves(QObject):
    """Counts the mouse moves the view receives (Qt's, before VTK sees them)."""

    def __init__(self, log: FrameLog) -> None:
        super().__init__()
        self.log = log

    def eventFilter(self, watched: QObject | None, event: QEvent | None) -> bool:
        if event is not None and event.type() == QEvent.Type.MouseMove:
            self.log.write("mouse")
        return False


def view_placement(plotter: Any) -> str:
    """Screen corner, size, pixel ratio and projection matrix of the view (see ``view`` above)."""
    width, height = plotter.renderer.GetSize()
    corner = plotter.mapToGlobal(QPoint(0, 0))
    numbers = [corner.x(), corner.y(), width, height, plotter.devicePixelRatioF()]
    numbers += [float(x) for x in world_to_clip(plotter.renderer).ravel()]
    return " ".join(f"{v:.9g}" for v in numbers)


def _time_renders(plotter: Any, log: FrameLog) -> None:
    started = [0.0]
    placement: list[Any] = ["", None]

    def start(_obj: Any, _event: str) -> None:
        started[0] = time.perf_counter()

    def end(_obj: Any, _event: str) -> None:
        log.write("render", time.perf_counter() - started[0], str(int(plotter.renderer.GetUseFXAA())))
        # the placement is worked out again only when the camera, the size or the place changed
        # (formatting it for every frame cost the measured editor about 1 ms a frame)
        corner = plotter.mapToGlobal(QPoint(0, 0))
        key = (plotter.renderer.GetActiveCamera().GetMTime(), plotter.renderer.GetSize(), corner.x(), corner.y())
        if key == placement[1]:
            return
        placement[1] = key
        now = view_placement(plotter)
        if now != placement[0]:
            placement[0] = now
            log.write("view", extra=now)

    plotter.ren_win.AddObserver("StartEvent", start)
    plotter.ren_win.AddObserver("EndEvent", end)


def _time_moves(dragger: Any, log: FrameLog) -> None:
    """Time every drag step of every tool of the view (a control point's, a point on a curve or
    surface's, the gumball's, the edit points'...)."""
    for tool in dragger.tools():
        handler = tool.move

        def timed(ev: Any, handler: Any = handler) -> None:
            begin = time.perf_counter()
            handler(ev)
            log.write("move", time.perf_counter() - begin)

        tool.move = timed               # the instance attribute shadows the method


def log_frames_if_requested(plotter: Any, dragger: Any) -> FrameLog | None:
    """Install the timing hooks on the view and its dragger when ``KNOTWORK_PROFILE`` names a file."""
    path = os.environ.get(PROFILE_VARIABLE)
    if not path:
        return None
    log = FrameLog(Path(path))
    log.write("window")
    _time_renders(plotter, log)
    _time_moves(dragger, log)
    mouse_moves = _MouseMoves(log)
    mouse_moves.setParent(plotter)                      # kept alive with the view
    plotter.installEventFilter(mouse_moves)
    return log
