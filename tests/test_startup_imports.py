"""Start-up: where the editor uses pyvistaqt (off X11), it skips qtpy's copying of
every Qt enum member onto its class (app/scene/deferred_imports.py). That is safe only while
pyvistaqt, the one user of qtpy, names enums scoped; these tests prove the copies are skipped
and read pyvistaqt's source for any unscoped name (a Qt class attribute PyQt6 does not have)."""
from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

ROOT = Path(__file__).resolve().parents[1]

PROBE = """
from app.scene.deferred_imports import skip_qt_enum_copies
skip_qt_enum_copies()                     # as app.scene.native_view.make_view does
import pyvistaqt
from qtpy import QtCore, QtWidgets
print(hasattr(QtCore.Qt, "AlignLeft"), hasattr(QtWidgets.QSizePolicy, "Expanding"),
      QtCore.Qt.BackgroundRole == QtCore.Qt.ItemDataRole.BackgroundRole)
"""


def test_the_editor_skips_qtpys_enum_copies_but_keeps_the_ones_qtpy_reads() -> None:
    out = subprocess.run([sys.executable, "-c", PROBE], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False", "True"]


def test_pyvistaqt_names_every_qt_enum_scoped() -> None:
    """Every ``QClass.Name`` in the pyvistaqt modules the editor runs exists on PyQt6's own class
    (an unscoped enum member, capitalised, would exist only through qtpy's copies)."""
    import pyvistaqt
    from PyQt6 import QtCore, QtGui, QtOpenGLWidgets, QtWidgets

    modules = (QtCore, QtGui, QtWidgets, QtOpenGLWidgets)
    folder = Path(pyvistaqt.__file__).parent
    missing = []
    for name in ("rwi.py", "plotting.py"):
        for match in re.finditer(r"\b(Q[A-Za-z]+|Qt)\.([A-Za-z_]+)", (folder / name).read_text()):
            owner = next((getattr(m, match[1]) for m in modules if hasattr(m, match[1])), None)
            if owner is not None and isinstance(owner, type) and match[2][0].isupper() and not hasattr(owner, match[2]):
                missing.append(f"{name}: {match[0]}")
    assert missing == []


def test_the_editor_imports_vtk_by_module_not_the_whole_package() -> None:
    """``import vtk`` loads every VTK module (0.7 s of the start measured here); the editor imports
    the modules it uses from ``vtkmodules``, and on X11 neither pyvistaqt nor qtpy."""
    probe = "import sys, app.main_window; print(*(m in sys.modules for m in ('vtk', 'pyvistaqt', 'qtpy')))"
    out = subprocess.run([sys.executable, "-c", probe], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.split() == ["False", "False", "False"]


FIRST_FRAME = """
import sys, time
from app.main import application, build_editor
from core.lazy import is_loaded
app = application()
window = build_editor(None)
frames, antialiased = [], []
window.plotter.ren_win.AddObserver("EndEvent", lambda *a: frames.append(
    ("pyqtgraph" in sys.modules, is_loaded("scipy.sparse"), "jsonschema" in sys.modules,
     window.basis_later.built)))
window.plotter.ren_win.AddObserver("EndEvent", lambda *a: antialiased.append(window.plotter.renderer.GetUseFXAA()))
while not frames:
    app.processEvents()
size = window.plotter.size()
deadline = time.time() + 10
while not (window.basis_later.built and window.overlay_ui.curvature_later.built) and time.time() < deadline:
    app.processEvents()
for _ in range(20):
    app.processEvents()
deadline = time.time() + 10
while not any(antialiased) and time.time() < deadline:
    app.processEvents()
print(*frames[0], window.basis_later.built, window.overlay_ui.basis_2d_later.built,
      window.plotter.size() == size, len(window.basis_plot.lines), antialiased[0], antialiased[-1])
window.close()
"""


def test_the_first_frame_comes_before_pyqtgraph_and_scipy_sparse_and_the_plots_follow(tmp_path) -> None:
    """Start-up: the first frame of the 3-D view is drawn before pyqtgraph is imported
    (the basis, curvature and 2-D basis plots are built on the next turn of the loop), before
    scipy.sparse is loaded (the small design's samplers combine the local basis values) and
    before jsonschema is (the default example's bytes are as shipped: ``load_shipped``), and
    without FXAA (its shader compiled later), which the still frames after it have;
    the plots are built after it, the basis plot with the design's seven functions, and the view
    keeps its size when they arrive (their docks' stand-ins are as large as they are)."""
    import os

    env = dict(os.environ, QT_QPA_PLATFORM="xcb", XDG_CONFIG_HOME=str(tmp_path), XDG_DATA_HOME=str(tmp_path))
    out = subprocess.run([sys.executable, "-c", FIRST_FRAME], cwd=ROOT, capture_output=True, text=True,
                         env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["False", "False", "False", "False", "True", "True", "True", "7", "False", "True"], \
        out.stderr


EDITOR_THREADS = """
import sys
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QApplication
from threadpoolctl import threadpool_info
from app.main import run_editor
qt = QApplication(sys.argv[:1])
before = [i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"]
def report():
    inside = [i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"]
    print(max(before), *inside)          # OpenBLAS's default (the cores) before, the editor's inside
    for window in qt.topLevelWidgets():
        if hasattr(window, "undo"):
            window.undo.setClean()
    qt.quit()
QTimer.singleShot(0, report)
raise SystemExit(run_editor(None))
"""


def test_the_running_editor_uses_one_blas_thread(tmp_path) -> None:
    """OpenBLAS's spinning workers took the core llvmpipe draws on (the 100×100 net's
    drag 22.9 -> 31.0 frames/s with one thread); the editor started as a user starts it runs its
    numpy products on one BLAS thread. (On a one-core machine there is nothing to limit.)"""
    import os

    env = dict(os.environ, QT_QPA_PLATFORM="xcb", XDG_CONFIG_HOME=str(tmp_path), XDG_DATA_HOME=str(tmp_path))
    env.pop("OPENBLAS_NUM_THREADS", None)
    out = subprocess.run([sys.executable, "-c", EDITOR_THREADS], cwd=ROOT, capture_output=True, text=True,
                         env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    _before, *inside = (int(n) for n in out.stdout.split())
    assert inside and all(n == 1 for n in inside), out.stdout
