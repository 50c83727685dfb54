"""Start-up: what building the window imports, and that what it puts off still works.

Each check runs in a fresh interpreter, because the test session has imported everything already."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def run(code: str) -> str:
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=180,
                         env={"PYTHONPATH": str(ROOT), "QT_QPA_PLATFORM": "offscreen", "PATH": "/usr/bin:/bin"})
    assert out.returncode == 0, out.stderr
    return out.stdout.strip()


def test_importing_the_window_does_not_load_pyplot() -> None:
    loaded = run("import sys, app.main_window; print(sorted(m for m in sys.modules if m in "
                 "('matplotlib.figure', 'matplotlib.axes', 'matplotlib.text', 'matplotlib.backend_bases')))")
    assert loaded == "[]"


def test_the_deferred_pyplot_is_the_real_one_at_first_use() -> None:
    # pyvista's own use of pyplot (its colour cycle) and a colour map by name, as the curvature view asks
    out = run("import app.main_window, sys\n"
              "from pyvista.plotting import colors\n"
              "cycle = colors.get_default_cycler()\n"
              "import matplotlib.pyplot as plt\n"
              "cmap = colors.get_cmap_safe('coolwarm')\n"
              "from pyvista.plotting import charts\n"
              "canvas = charts.FigureCanvasAgg(plt.figure())\n"
              "print(type(cycle).__name__, plt.figure.__module__, cmap.name, type(canvas).__name__, "
              "sys.modules['matplotlib.pyplot'].__file__.endswith('pyplot.py'))")
    assert out == "Cycler matplotlib.pyplot coolwarm FigureCanvasAgg True"


def test_importing_the_window_does_not_load_pooch_and_pyvista_can_still_use_it() -> None:
    """pyvista imports the downloader pooch for files read from URLs (start-up: some 18 ms with
    ssl and ftplib); the editor puts it off, and pyvista's own call finds the real module."""
    out = run("import sys, app.main_window\n"
              "loaded = [m for m in ('pooch.core', 'ssl', 'ftplib') if m in sys.modules]\n"
              "from pyvista.core.utilities import reader_registry\n"
              "retrieve = reader_registry.pooch.retrieve\n"
              "print(loaded, retrieve.__module__, sys.modules['pooch'].__file__.endswith('__init__.py'))")
    assert out == "[] pooch.core True"
