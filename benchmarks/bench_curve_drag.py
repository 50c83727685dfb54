"""Speed of dragging the 1000-point curve by a point ON it (move_curve_point each move),
beside the control-point drag of the same curve in the same run (bench_editor.py's case), and a
Transform-dock Apply (Move of the whole curve, one undo step). Scripted 200-step drags with a
render per step, as benchmarks/scripted_drag.py does; target 30 frames per second.

Run: ``.venv/bin/python benchmarks/bench_curve_drag.py``.
"""
from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
os.environ["QT_QPA_PLATFORM"] = "xcb"
from scripted_drag import close_editor, drag_timings, virtual_display


def curve_drag_fps(window, t: float, steps: int = 200) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """(median move -> meshes updated, frames per second) of a scripted drag of C(t)."""
    from PyQt6.QtCore import QPoint, Qt
    from PyQt6.QtTest import QTest

    from app.scene.projection import world_to_display
    from core.geometry.points import pad3

    curve = window.doc.object(window.doc.ids()[0]).curve
    xy = world_to_display(window.plotter.renderer, pad3(curve.evaluate([t])))[0]
    height, ratio = window.plotter.renderer.GetSize()[1], window.plotter.devicePixelRatioF()
    press = QPoint(int(round(xy[0] / ratio)), int(round((height - xy[1]) / ratio)))
    widget = window.plotter
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, press)
    if window.dragger.curve_drag.grab is None:
        raise SystemExit("the benchmark's press did not grab the curve")
    moves, target = [], press
    start = time.perf_counter()
    for step in range(steps):
        target = press + QPoint(int(40 * np.sin(step / 10)), int(step % 50))
        begin = time.perf_counter()
        QTest.mouseMove(widget, target)
        moves.append(time.perf_counter() - begin)
        window.plotter.render()
    frames = steps / (time.perf_counter() - start)
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, target)
    return float(np.median(moves)), frames


def main() -> None:
    display = virtual_display()
    from PyQt6.QtCore import QSettings
    from PyQt6.QtWidgets import QApplication

    from app.main_window import MainWindow
    from core import BSplineCurve
    from core.design.model import CurveDisplay, CurveObject, Design

    app = QApplication.instance() or QApplication(sys.argv[:1])
    from app.main import one_blas_thread

    one_blas_thread()                          # as the editor runs (app/main.py)
    window = MainWindow(QSettings("/tmp/knotwork-bench-22.ini", QSettings.Format.IniFormat))
    t = np.linspace(0, 20 * np.pi, 1000)
    pts = np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)])
    window.load_design(Design((CurveObject("long", BSplineCurve(pts, 3), CurveDisplay(samples_per_span=10)),)))
    window.show()
    window.resize(1400, 900)
    app.processEvents()
    window.set_view("top")
    window.fit_view()
    window.plotter.render()
    render, point_move, point_fps = drag_timings(window, pts[500])
    from core.design.model import with_display

    object_id = window.doc.ids()[0]          # 1.4 px between points: hide them, so a press grabs the line
    window.doc.set_object(object_id, with_display(window.doc.object(object_id), show_points=False))
    lo, hi = window.doc.object(object_id).curve.domain
    curve_move, curve_fps = curve_drag_fps(window, lo + 0.5037 * (hi - lo))
    assert window.undo.count() == 2
    print(f"1000-point curve, window {window.view_size()}; one render {render * 1e3:.2f} ms")
    print(f"control-point drag: move {point_move * 1e3:7.2f} ms  {point_fps:7.1f} frames/s")
    print(f"curve-point drag:   move {curve_move * 1e3:7.2f} ms  {curve_fps:7.1f} frames/s  (target 30)")
    print(f"ratio curve / point move time: {curve_move / point_move:.2f}")
    window.doc.select(window.doc.ids()[0])
    panel = window.transform_tool.panel
    panel.mode.setCurrentText("Move")
    panel.fields["dx"].setText("0.25")
    times = []
    for _ in range(20):
        begin = time.perf_counter()
        panel.apply()
        window.plotter.render()
        times.append(time.perf_counter() - begin)
    print(f"transform dock Apply (Move, 1000 points) + render: median {np.median(times) * 1e3:.2f} ms")
    close_editor(app, window, display)


if __name__ == "__main__":
    main()
