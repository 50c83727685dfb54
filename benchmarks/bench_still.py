"""Still frames: how long one full-quality frame of each bench_drag design takes, as
the editor draws it at rest — a redraw with the camera unchanged (an edit, an expose) and the
first frame after the camera moved (the views first fit their detail to the new screen) — with
what FXAA and the dearest actors cost of it (each measured by hiding it).

The editor is built in this process the way ``knotwork FILE`` builds it (``app.main``: one BLAS
thread, the window 1400×900), each frame is drawn by the view's own ``render()`` and waited for
(``WaitForCompletion``), and the median of 12 frames is printed.

Run: ``.venv/bin/python benchmarks/bench_still.py [--only NAME]`` (Xvfb on :92 unless DISPLAY is set).
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT))

from bench_drag import WINDOW_SIZE, ensure_display, make_designs  # noqa: E402


def frames(plotter, turn: bool, count: int = 12) -> float:  # type: ignore[no-untyped-def]
    """Median milliseconds of ``count`` still frames (the camera turned by 0.01° before each)."""
    window = plotter.ren_win
    times = []
    for _ in range(count):
        if turn:
            plotter.renderer.GetActiveCamera().Azimuth(0.01)
        start = time.perf_counter()
        plotter.render()
        window.WaitForCompletion()
        times.append(time.perf_counter() - start)
    return float(np.median(times) * 1e3)


def measure(path: Path) -> tuple[float, float, float, list[tuple[str, float]]]:
    from app.main import application, build_editor, one_blas_thread

    app = application()
    one_blas_thread()
    window = build_editor(str(path))
    window.resize(*WINDOW_SIZE)
    began = time.time()
    while time.time() - began < 2.0:                     # the window laid out, the plots built
        app.processEvents()
    plotter = window.plotter
    redraw, turned = frames(plotter, False), frames(plotter, True)
    plotter.renderer.SetUseFXAA(False)
    fxaa = redraw - frames(plotter, False)
    plotter.renderer.SetUseFXAA(True)
    view = next(iter(window.scene.scene.views.values()))
    parts = []
    for key, actor in view.actors.items():
        if actor.GetVisibility():
            actor.SetVisibility(False)
            parts.append((key, redraw - frames(plotter, False)))
            actor.SetVisibility(True)
    window.undo.setClean()
    window.close()
    return redraw, turned, fxaa, sorted(parts, key=lambda kv: -kv[1])[:3]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--only", default="", help="run only designs whose name contains this")
    args = parser.parse_args()
    server = ensure_display()
    os.environ.setdefault("QT_QPA_PLATFORM", "xcb")
    print("bench_still, load: " + subprocess.check_output(["uptime"], text=True).strip())
    try:
        with tempfile.TemporaryDirectory() as folder:
            home = Path(folder) / "home"
            os.environ.update(XDG_CONFIG_HOME=str(home), XDG_DATA_HOME=str(home))
            print(f"{'design':22} {'redraw':>8} {'after camera':>13} {'FXAA':>6}  dearest actors (ms saved by hiding)")
            for case in make_designs(Path(folder)):
                if args.only and args.only not in case.name:
                    continue
                redraw, turned, fxaa, parts = measure(case.path)
                dearest = ", ".join(f"{key} {ms:.1f}" for key, ms in parts)
                print(f"{case.name:22} {redraw:6.1f}ms {turned:11.1f}ms {fxaa:4.1f}ms  {dearest}", flush=True)
    finally:
        if server is not None:
            server.terminate()


if __name__ == "__main__":
    main()
