"""Drag speed with the mathematics overlays on (headless, under a virtual X display).

The editor benchmark's 1000-point cubic (~10^4 samples), dragged 200 steps with no overlay and
with each overlay (construction at t, curvature comb at 16 teeth per span, strong convex hull,
knot labels, local support of the dragged point, rational view), the curvature graph's tab in
front, and all of them: the median time from a mouse move to the meshes being updated, its
ratio to one render of the scene (the editor's target is <= 0.1) and to the move without
overlays, and the frames per second with rendering. The ground grid (on by default)
is switched off through View › Grid for the "no grid" rows, beside the same rows with it on.
Run: ``.venv/bin/python benchmarks/bench_overlays.py [STEPS]``.
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
os.environ["QT_QPA_PLATFORM"] = "xcb"
from scripted_drag import close_editor, drag_timings, virtual_display


def main() -> None:
    display = virtual_display()
    from PyQt6.QtCore import QSettings
    from PyQt6.QtWidgets import QApplication

    from app.main_window import MainWindow
    from app.scene.overlays import install_overlays
    from core import BSplineCurve
    from core.design.model import CurveDisplay, CurveObject, Design

    steps = int(sys.argv[1]) if len(sys.argv) > 1 else 200          # drag steps per case
    app = QApplication.instance() or QApplication(sys.argv[:1])
    from app.main import one_blas_thread

    one_blas_thread()                          # as the editor runs (app/main.py)
    window = MainWindow(QSettings("/tmp/knotwork-bench-overlays.ini", QSettings.Format.IniFormat))
    t = np.linspace(0, 20 * np.pi, 1000)
    pts = np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)])
    design = Design((CurveObject("long", BSplineCurve(pts, 3), CurveDisplay(samples_per_span=10)),))
    window.load_design(design)
    window.show()
    window.resize(1400, 900)
    app.processEvents()
    window.set_view("top")
    overlays = install_overlays(window.doc, window.viewport)
    names_all = ("construction", "comb", "strong_hull", "knot_labels", "local_support", "rational_view")
    cases = [("no overlay", ()), ("construction", ("construction",)), ("comb", ("comb",)),
             ("strong hull", ("strong_hull",)), ("knot labels", ("knot_labels",)),
             ("local support", ("local_support",)), ("rational view", ("rational_view",)),
             ("curvature tab", ("curvature graph",)), ("all", names_all + ("curvature graph",)),
             ("no grid", ("no grid",)), ("all, no grid", names_all + ("curvature graph", "no grid")),
             ("no overlay 2", ())]                                  # the first row again: the drift
    grid = window.table.action("view.grid")
    base_move = None
    print(f"{'overlays':<14} {'render ms':>10} {'move ms':>9} {'move/render':>12} {'move/plain':>11} {'fps':>7}")
    for label, names in cases:
        window.load_design(design)
        for name in names_all:
            getattr(overlays, name).set_enabled(name in names)
        if grid.isChecked() == ("no grid" in names):
            grid.trigger()
        dock = window.overlay_ui.curvature_dock if "curvature graph" in names else window.basis_plot.parentWidget()
        dock.raise_()
        app.processEvents()
        render_time, move_time, frames = drag_timings(window, pts[500], steps, process_events=True)
        base_move = base_move or move_time
        print(f"{label:<14} {render_time * 1e3:10.2f} {move_time * 1e3:9.2f} {move_time / render_time:12.3f} "
              f"{move_time / base_move:11.2f} {frames:7.1f}")
    overlays.close()
    close_editor(app, window, display)


if __name__ == "__main__":
    main()
