"""Speed of the design loader on large and hostile files, against a bare ``json.loads`` of the
same text in the same run (ratio = load_design / json.loads; the parse is the floor).

Run: ``.venv/bin/python benchmarks/bench_io.py``. Targets: a valid 10^6-point curve
loads in <= 3 s, any file under the 64 MB limit is accepted or refused in <= 2 s.
A 100-object STEP export and import (worker process included), each timed, target < 2 s,
beside the .3dm export and import of the same design in the same run (the peer; skipped without
rhino3dm / OCP), the import by each way of starting the OCCT worker (``spawn``: a fresh Python imports OCP for
each read, as the first worker did), and the whole ``knotwork import`` command; ``--before=DIR``
adds that command run from another checkout (the code before a change) in the same run.
``--batch``: peak and resident memory over 500 renders in one process
(``knotwork render … --out DIR``'s BatchRenderer) against ``render_design`` called again and again
(a plotter per design), and renders/s against one ``knotwork render`` process per file.
"""
from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from core.design.io import DesignFileError, load_design

ROOT = Path(__file__).resolve().parents[1]
N = 10**6
RNG = np.random.default_rng(15)


def curve_file(**extra: Any) -> dict[str, Any]:
    obj = {"type": "curve", "name": "big", "degree": 3, "mode": "clamped",
           "control_points": RNG.normal(size=(N, 3)).round(6).tolist()}
    obj.update(extra)
    return {"format": "knotwork-design", "version": 2, "objects": [obj]}


def cases() -> dict[str, str]:
    knots = np.concatenate([[0] * 3, np.linspace(0, 1, N - 2).round(9), [1] * 3]).tolist()
    bad_knots = list(knots)
    bad_knots[N // 2] = -1.0
    return {
        "valid 10^6-point curve": json.dumps(curve_file()),
        "valid 10^6-point curve, explicit knots": json.dumps(curve_file(knots=knots)),
        "10^6 knots, one decreasing": json.dumps(curve_file(knots=bad_knots)),
        "10^6 weights, all negative": json.dumps(curve_file(weights=[-1.0] * N)),
        "200,000 objects": json.dumps({"format": "knotwork-design", "version": 2, "objects": [
            {"type": "curve", "name": f"c{i}", "degree": 1, "mode": "clamped",
             "control_points": [[0, 0], [1, 1]]} for i in range(200_000)]}),
        "10^7 empty objects": "[" + ",".join(["{}"] * 10**7) + "]",
    }


def main() -> None:
    print(f"{'case':40s} {'MB':>6s} {'load':>8s} {'json':>8s} {'ratio':>6s}  outcome")
    with tempfile.TemporaryDirectory() as folder:
        for name, text in cases().items():
            path = Path(folder) / "design.json"
            path.write_text(text)
            start = time.perf_counter()
            try:
                load_design(path)
                outcome = "loaded"
            except DesignFileError as exc:
                outcome = exc.errors[0][:60]
            load = time.perf_counter() - start
            start = time.perf_counter()
            json.loads(text)
            parse = time.perf_counter() - start
            print(f"{name:40s} {len(text) / 2**20:6.1f} {load:7.2f}s {parse:7.2f}s {load / parse:6.2f}  {outcome}")


def step_design() -> Any:
    from core.design.model import CurveObject, Design, SurfaceObject
    from core.geometry.curve import BSplineCurve
    from core.geometry.surface import BSplineSurface

    rng = np.random.default_rng(24)
    objects = [CurveObject(f"curve {i}", BSplineCurve(rng.normal(size=(12, 3)), 3, None,
                                                      rng.uniform(0.5, 2, 12), ("clamped", "open", "closed")[i % 3]))
               for i in range(50)]
    objects += [SurfaceObject(f"surface {i}", BSplineSurface(rng.normal(size=(8, 7, 3)), (3, 2),
                                                             weights=rng.uniform(0.5, 2, (8, 7))))
                for i in range(50)]
    return Design(tuple(objects))


def _silenced_stdout() -> Any:
    """OCCT's writers print transfer statistics on the C stdout: send fd 1 to /dev/null, return a copy."""
    import os

    sys.stdout.flush()
    saved = os.dup(1)
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.close(null)
    return saved


def step_main() -> None:
    try:
        import OCP  # noqa: F401
    except ImportError:
        print("STEP: OCP (cadquery-ocp-novtk) not installed, skipped")
        return
    import os
    import subprocess

    from core.exchange import export_design, import_design
    from core.exchange.occt_reader import import_occt
    from core.exchange.occt_worker import METHODS, start_method

    design = step_design()
    out = os.fdopen(_silenced_stdout(), "w", buffering=1)
    out.write(f"\nload average {os.getloadavg()[0]:.2f}; worker started by {start_method()} (default here)\n")
    out.write(f"{'100 objects':40s} {'export':>8s} {'import':>8s}\n")
    with tempfile.TemporaryDirectory() as folder:
        for suffix in (".step", ".igs", ".3dm"):
            path = Path(folder) / f"d{suffix}"
            start = time.perf_counter()
            try:
                export_design(design, path)
            except Exception as exc:          # a peer library missing: say so, keep going
                out.write(f"{suffix:40s} skipped: {exc}\n")
                continue
            middle = time.perf_counter()
            back, skipped = import_design(path)
            end = time.perf_counter()
            assert len(back.objects) == 100, skipped
            size = path.stat().st_size / 2**20
            out.write(f"{suffix:40s} {middle - start:7.2f}s {end - middle:7.2f}s  ({size:.1f} MB)\n")
            if suffix == ".3dm":
                continue
            for method in METHODS:             # spawn: a fresh Python imports OCP for each read (the old worker)
                start = time.perf_counter()
                back, _ = import_occt(path, suffix.strip(".").replace("igs", "iges"), method=method)
                out.write(f"{'  import, worker by ' + method:40s} {'':8s} {time.perf_counter() - start:7.2f}s\n")
            roots = [("forkserver", ROOT)] + [("before", Path(a.split("=", 1)[1])) for a in sys.argv if
                                              a.startswith("--before=")]
            for label, root in roots:          # the whole command: interpreter start and OCP import included
                env = dict(os.environ, PYTHONPATH=str(root))
                (Path(folder) / "b.json").unlink(missing_ok=True)
                start = time.perf_counter()
                subprocess.run([sys.executable, "-m", "app.cli", "import", str(path), str(Path(folder) / "b.json")],
                               env=env, check=True, stdout=subprocess.DEVNULL, cwd=root)
                label = f"  knotwork import ({label})"
                out.write(f"{label:40s} {'':8s} {time.perf_counter() - start:7.2f}s\n")
    out.write(f"load average {os.getloadavg()[0]:.2f}\n")


BATCH_WORKER = """
import gc, os, resource, sys, time
from pathlib import Path
from core.design.io import load_design
from app.scene.batch_render import BatchRenderer
from app.scene.render import render_design
how, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
designs = [load_design(p) for p in sorted(Path('resources/examples').glob('*.json'))]
resident = lambda: int(Path('/proc/self/statm').read_text().split()[1]) * os.sysconf('SC_PAGE_SIZE') / 2**20
renderer = BatchRenderer((400, 300)) if how == 'batch' else None
start, marks = time.perf_counter(), []
for i in range(n):
    if renderer is not None:
        renderer.render(designs[i % len(designs)], out)
    else:
        render_design(designs[i % len(designs)], out, size=(400, 300)); gc.collect()
    if (i + 1) % (n // 5) == 0:
        marks.append(f"{i + 1}:{resident():.0f}")
rate = n / (time.perf_counter() - start)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(f"{rate:.2f} renders/s, peak {peak:.0f} MB, resident MB after n renders " + " ".join(marks))
"""


def batch_main(renders: int = 500, repeated: int = 100, processes: int = 10) -> None:
    """Memory and throughput of batch rendering (each case in its own process)."""
    import os
    import subprocess

    root = Path(__file__).resolve().parents[1]
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}      # headless, as on a server
    env["PYTHONPATH"] = str(root)
    print("load: " + subprocess.check_output(["uptime"], text=True).strip())
    with tempfile.TemporaryDirectory() as folder:
        out = str(Path(folder) / "x.png")
        for how, n in (("batch", renders), ("render_design", repeated)):
            result = subprocess.run([sys.executable, "-c", BATCH_WORKER, how, str(n), out], cwd=root, env=env,
                                    capture_output=True, text=True, check=True)
            print(f"{how + f' x{n}':40s} {result.stdout.strip()}")
        examples = sorted((root / "resources" / "examples").glob("*.json"))[:processes]
        start = time.perf_counter()
        for path in examples:
            subprocess.run([sys.executable, "-m", "app.cli", "render", str(path), "-o", out, "--size", "400x300"],
                           cwd=root, env=env, capture_output=True, check=True)
        print(f"{f'one process per file x{len(examples)}':40s} {len(examples) / (time.perf_counter() - start):.2f} "
              "renders/s")
    print("load: " + subprocess.check_output(["uptime"], text=True).strip())


if __name__ == "__main__":
    if "--batch" in sys.argv:
        batch_main()
    else:
        main() if "--step" not in sys.argv else None
        step_main()
