"""Start to first frame, as a user meets it: ``python -m app.cli`` (the seven-point example) with
``KNOTWORK_PROFILE`` set, timed from the process start to the first frame the editor logs
(``app/profiling.py``), with the bytecode compiled as an install leaves it.

To compare two builds in one run (a shared machine's load changes from minute to minute), give
other source trees with ``--against DIR``: the starts alternate between the trees and the
median, best and worst of each are printed, with the load average.

``--installed VENV`` also starts the editor of a user's install: ``VENV/bin/python -m app.cli``
from a virtual environment made with ``python -m venv VENV && VENV/bin/pip install .`` (a wheel,
compiled at install, without the test extra's tools: the development venv has mypy, which
pyvista imports at its own import when it is there, and an editable-install finder).

Run: ``.venv/bin/python benchmarks/bench_startup.py [--runs 7] [--against /tmp/old-checkout]``.
It uses the display in ``DISPLAY`` or starts Xvfb on :92 (as bench_drag.py).
"""
from __future__ import annotations

import argparse
import compileall
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_drag import ensure_display, wait_for  # noqa: E402


def start_once(tree: Path, scratch: Path, index: int) -> tuple[float, float]:
    """Seconds from the process start to the main window and to its first frame. ``tree`` is a
    source tree, or a virtual environment with Knotwork installed (it has ``bin/python``)."""
    log = scratch / f"start-{index}.log"
    home = Path(tempfile.mkdtemp(dir=scratch))                 # own settings, no recovery prompt
    env = dict(os.environ, KNOTWORK_PROFILE=str(log), QT_QPA_PLATFORM="xcb", XDG_DATA_HOME=str(home),
               XDG_CONFIG_HOME=str(home))
    installed = (tree / "bin" / "python").exists()
    if installed:
        python, folder = str(tree / "bin" / "python"), scratch
    else:
        python, folder = sys.executable, tree
        env["PYTHONPATH"] = str(tree)
    launched = time.time()
    editor = subprocess.Popen([python, "-m", "app.cli"], cwd=folder, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        lines = wait_for(log, lambda ls: any(r[0] == "render" for r in ls))
        first = min(float(r[1]) for r in lines if r[0] == "render") - launched
        window = next(float(r[1]) for r in lines if r[0] == "window") - launched
        return window, first
    finally:
        editor.kill()
        editor.wait()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7, help="starts per tree (default 7)")
    parser.add_argument("--against", action="append", default=[], metavar="DIR",
                        help="another source tree to start in turn with this one")
    parser.add_argument("--installed", action="append", default=[], metavar="VENV",
                        help="a virtual environment with Knotwork installed (pip install .)")
    args = parser.parse_args()
    trees = [ROOT] + [Path(t).resolve() for t in args.against]
    for tree in trees:
        for package in ("app", "core"):
            compileall.compile_dir(str(tree / package), quiet=1)
    trees += [Path(v).absolute() for v in args.installed]       # a venv's python is a link: not resolved
    server = ensure_display()
    print("bench_startup, load before: " + subprocess.check_output(["uptime"], text=True).strip())
    results: dict[Path, list[tuple[float, float]]] = {tree: [] for tree in trees}
    try:
        with tempfile.TemporaryDirectory() as folder:
            scratch = Path(folder)
            for run in range(args.runs):
                for k, tree in enumerate(trees):
                    results[tree].append(start_once(tree, scratch, run * len(trees) + k))
    finally:
        if server is not None:
            server.terminate()
    print(f"{'tree':40} {'window median':>13} {'1st frame median':>16} {'best':>6} {'worst':>6}")
    for tree, rows in results.items():
        window, first = (np.array(col) * 1e3 for col in zip(*rows))
        print(f"{str(tree):40} {np.median(window):11.0f}ms {np.median(first):14.0f}ms "
              f"{first.min():4.0f}ms {first.max():4.0f}ms")
    print("load after: " + subprocess.check_output(["uptime"], text=True).strip())


if __name__ == "__main__":
    main()
