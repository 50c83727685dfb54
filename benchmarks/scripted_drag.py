"""What the two scripted-drag benchmarks (bench_editor.py, bench_overlays.py) share: a virtual
display when none is set, the drag itself, and leaving before the display goes."""
from __future__ import annotations

import os
import time
from typing import Any

import numpy as np


def virtual_display() -> Any:
    """A started 1600x1200 virtual X display when ``DISPLAY`` is not set, else None."""
    if os.environ.get("DISPLAY"):
        return None
    from pyvirtualdisplay import Display

    display = Display(visible=False, size=(1600, 1200))
    display.start()
    return display


def drag_timings(window, world_point: np.ndarray, steps: int = 200,  # type: ignore[no-untyped-def]
                 process_events: bool = False) -> tuple[float, float, float]:
    """(median render, median move -> meshes updated, frames per second) of a scripted drag of
    the control point at ``world_point``; ``process_events`` lets the panels' coalesced redraws
    and the view's one render of the step run after every move (as the event loop would: until
    this stop a second, explicit render per step halved the frame rates of bench_overlays)."""
    from PyQt6.QtCore import QPoint, Qt
    from PyQt6.QtTest import QTest
    from PyQt6.QtWidgets import QApplication

    from app.scene.projection import world_to_display

    renders = []
    for _ in range(15):
        start = time.perf_counter()
        window.plotter.render()
        renders.append(time.perf_counter() - start)
    xy = world_to_display(window.plotter.renderer, world_point[None])[0]
    height, ratio = window.plotter.renderer.GetSize()[1], window.plotter.devicePixelRatioF()
    press = QPoint(int(xy[0] / ratio), int((height - xy[1]) / ratio))
    widget = window.plotter
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, press)
    if window.dragger.drag is None:
        raise SystemExit("the benchmark's press did not pick the control point")
    moves, target = [], press
    frame_start = time.perf_counter()
    for step in range(steps):
        target = press + QPoint(int(40 * np.sin(step / 10)), int(step % 50))
        begin = time.perf_counter()
        QTest.mouseMove(widget, target)
        moves.append(time.perf_counter() - begin)
        if process_events:
            QApplication.processEvents()                 # the editor's own (coalesced) render of the step
        else:
            window.plotter.render()                      # one frame per step
    if process_events:
        QApplication.processEvents()
    frames = steps / (time.perf_counter() - frame_start)
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, target)
    return float(np.median(renders)), float(np.median(moves)), frames


def close_editor(app: Any, window: Any, display: Any) -> None:
    """Close the window; with a virtual display, leave the process before the display goes, so
    Qt never sees it vanish."""
    window.undo.setClean()
    window.close()
    window.deleteLater()
    app.processEvents()
    if display is not None:
        os._exit(0)
