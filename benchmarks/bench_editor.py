"""Editor drag speed (headless, under a virtual X display).

A 1000-point cubic curve sampled at ~10^4 points: the time from one mouse-move event to the
meshes (and panels) being updated, excluding the GL render, as a ratio of one render of the
same scene (target <= 0.1); and the frames per second of a scripted 200-step drag including
rendering. Run: ``.venv/bin/python benchmarks/bench_editor.py``.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
os.environ["QT_QPA_PLATFORM"] = "xcb"
from scripted_drag import close_editor, drag_timings, virtual_display


def surface_case(app, window) -> None:  # type: ignore[no-untyped-def]
    from core.construct.conics import flat_grid
    from core.design.model import Design, SurfaceDisplay, SurfaceObject

    grid = flat_grid(40, 40, (3, 3), 40.0)
    net = grid.control_net.copy()
    net[..., 2] = np.sin(net[..., 0] / 4) * np.cos(net[..., 1] / 5) * 3
    surface = grid.with_control_net(net)
    window.load_design(Design((SurfaceObject("net 40x40", surface, SurfaceDisplay(samples_per_span=6)),)))
    app.processEvents()
    window.set_view("top")
    window.plotter.render()
    view = window.scene.views[window.doc.ids()[0]]
    u, v = view.params
    render_time, move_time, frames = drag_timings(window, net[20, 20])
    print(f"surface: 40x40 bicubic net, {len(u)}x{len(v)} samples")
    print(f"one render of the scene (median of 15):      {render_time * 1e3:8.2f} ms")
    print(f"mouse move -> meshes updated (median of 200): {move_time * 1e3:8.2f} ms")
    print(f"ratio move / render:                          {move_time / render_time:8.3f}  (target <= 0.1)")
    print(f"scripted 200-step drag with rendering:        {frames:8.1f} frames per second")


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
    window = MainWindow(QSettings("/tmp/knotwork-bench.ini", QSettings.Format.IniFormat))
    t = np.linspace(0, 20 * np.pi, 1000)
    pts = np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)])
    curve = BSplineCurve(pts, 3)
    per_span = 10                                   # 997 spans -> 9971 samples
    window.load_design(Design((CurveObject("long", curve, CurveDisplay(samples_per_span=per_span)),)))
    window.show()
    window.resize(1400, 900)
    app.processEvents()
    window.set_view("top")
    window.plotter.render()
    samples = window.scene.views[window.doc.ids()[0]].curve_mesh.n_points

    render_time, move_time, frames = drag_timings(window, pts[500])
    assert window.undo.count() == 1
    print(f"curve: 1000 control points, {samples} samples; window {window.view_size()}")
    print(f"one render of the scene (median of 15):      {render_time * 1e3:8.2f} ms")
    print(f"mouse move -> meshes updated (median of 200): {move_time * 1e3:8.2f} ms")
    print(f"ratio move / render:                          {move_time / render_time:8.3f}  (target <= 0.1)")
    print(f"scripted 200-step drag with rendering:        {frames:8.1f} frames per second")
    surface_case(app, window)
    close_editor(app, window, display)


if __name__ == "__main__":
    main()
