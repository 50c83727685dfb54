"""The editor's view on X11 is VTK's own widget in a native window (Qt no longer
composes the window around an offscreen GL texture every frame), started without pyvistaqt or
qtpy; ``KNOTWORK_VIEW=pyvistaqt`` (and other platforms) get pyvistaqt's QtInteractor. Each case
runs in a process of its own, which must build the window, draw the design, close it and exit 0
(a render window left open at exit makes Xlib end the process with an I/O error)."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[3]

PROBE = """
import sys
import numpy as np
from pathlib import Path
from PyQt6.QtCore import QSettings
from PyQt6.QtWidgets import QApplication
app = QApplication(sys.argv)
from app.main_window import MainWindow
from core.design.io import load_design
w = MainWindow(QSettings(sys.argv[1] + "/s.ini", QSettings.Format.IniFormat), recovery_folder=Path(sys.argv[1]))
w.load_design(load_design("resources/examples/seven-point-cubic.json"))
w.show()
for _ in range(20):
    app.processEvents()
image = np.asarray(w.plotter.screenshot(None, return_img=True))[..., :3]
dark = int(np.sum(image.sum(axis=-1) < 200))            # the curve, its points: drawn
print(type(w.plotter).__name__, "pyvistaqt" in sys.modules, "qtpy" in sys.modules, dark > 200)
w.close()
"""


def _run(tmp_path: Path, **env: str) -> tuple[int, list[str]]:
    full = dict(os.environ, QT_QPA_PLATFORM="xcb", **env)
    out = subprocess.run([sys.executable, "-c", PROBE, str(tmp_path)], cwd=ROOT, env=full, capture_output=True,
                         text=True, timeout=120)
    return out.returncode, out.stdout.split()


def test_on_x11_the_view_is_vtks_own_widget_and_starts_without_pyvistaqt(tmp_path: Path) -> None:
    code, words = _run(tmp_path)
    assert code == 0 and words == ["ViewWidget", "False", "False", "True"]


def test_knotwork_view_pyvistaqt_gives_pyvistaqts_interactor(tmp_path: Path) -> None:
    code, words = _run(tmp_path, KNOTWORK_VIEW="pyvistaqt")
    assert code == 0 and words == ["QtInteractor", "True", "True", "True"]


@pytest.mark.parametrize("platform, asked, native", [("xcb", "", True), ("wayland", "", False),
                                                     ("cocoa", "", False), ("xcb", "pyvistaqt", False),
                                                     ("wayland", "native", True)])
def test_the_view_is_chosen_by_platform_unless_asked(monkeypatch, platform: str, asked: str, native: bool) -> None:  # type: ignore[no-untyped-def]
    from PyQt6.QtGui import QGuiApplication

    from app.scene import native_view

    monkeypatch.setattr(QGuiApplication, "platformName", staticmethod(lambda: platform))
    monkeypatch.setenv(native_view.VIEW_VARIABLE, asked)
    assert native_view.native_view_wanted() is native


def test_the_window_draws_the_design_in_the_native_view(window) -> None:  # type: ignore[no-untyped-def]
    from app.scene.native_view import ViewWidget

    assert isinstance(window.plotter, ViewWidget)
    image = np.asarray(window.plotter.screenshot(None, return_img=True))[..., :3].astype(int)
    assert image.shape[0] > 100 and np.sum(image.sum(axis=-1) < 200) > 200
