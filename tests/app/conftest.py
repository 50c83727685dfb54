"""Editor tests run the real window under Xvfb (pytest-xvfb) on the xcb platform: Qt's offscreen
platform cannot host the VTK view."""
from __future__ import annotations

import os

os.environ["QT_QPA_PLATFORM"] = "xcb"

from pathlib import Path
from typing import Iterator

import numpy as np
import pytest
from PyQt6.QtCore import QPoint, QSettings, Qt
from PyQt6.QtTest import QTest

from core.design.io import load_design

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "resources" / "examples"
ARTIFACTS = ROOT / "test-artifacts" / "editor"


@pytest.fixture
def window(qtbot, tmp_path: Path) -> Iterator:  # type: ignore[no-untyped-def]
    from app.main_window import MainWindow

    settings = QSettings(str(tmp_path / "settings.ini"), QSettings.Format.IniFormat)
    w = MainWindow(settings, recovery_folder=tmp_path / "recovery")
    qtbot.addWidget(w)
    w.files.confirm_discard = lambda: True          # no modal questions in tests
    w.load_design(load_design(EXAMPLES / "seven-point-cubic.json"))
    w.show()
    qtbot.waitExposed(w)
    w.activateWindow()                              # no window manager on Xvfb: activate by hand, so
    qtbot.waitUntil(w.isActiveWindow)               # shortcuts and keyboard focus work as for a user
    w.set_view("top")
    w.plotter.render()
    qtbot.waitUntil(w.plotter.renderer.GetUseFXAA, timeout=5000)   # the turn after the first frame has come
    yield w
    w.undo.setClean()


def screen_pos(window, world: np.ndarray) -> QPoint:  # type: ignore[no-untyped-def]
    """Qt widget coordinates of a world point in the window's view."""
    from app.scene.projection import world_to_display
    from core.geometry.points import pad3

    xy = world_to_display(window.plotter.renderer, pad3(np.atleast_2d(world)))[0]
    ratio = window.plotter.devicePixelRatioF()
    height = window.plotter.renderer.GetSize()[1]
    return QPoint(int(round(xy[0] / ratio)), int(round((height - xy[1]) / ratio)))


def drag(window, start: QPoint, end: QPoint, steps: int = 5, modifier=Qt.KeyboardModifier.NoModifier) -> None:  # type: ignore[no-untyped-def]
    """A left-button drag; ``modifier`` is held throughout (X servers report it on every move)."""
    from PyQt6.QtCore import QEvent, QPointF
    from PyQt6.QtGui import QMouseEvent
    from PyQt6.QtWidgets import QApplication

    widget = window.plotter
    QTest.mousePress(widget, Qt.MouseButton.LeftButton, modifier, start)
    for k in range(1, steps + 1):
        p = start + (end - start) * (k / steps)
        if modifier == Qt.KeyboardModifier.NoModifier:
            QTest.mouseMove(widget, p)
        else:
            local = QPointF(p)
            QApplication.sendEvent(widget, QMouseEvent(QEvent.Type.MouseMove, local, widget.mapToGlobal(local),
                                                       Qt.MouseButton.NoButton, Qt.MouseButton.LeftButton, modifier))
    QTest.mouseRelease(widget, Qt.MouseButton.LeftButton, modifier, end)


def save_grab(window, name: str) -> Path:  # type: ignore[no-untyped-def]
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    window.plotter.render()
    path = ARTIFACTS / f"{name}.png"
    window.grab().save(str(path))
    window.plotter.screenshot(str(ARTIFACTS / f"{name}-view.png"))
    return path


def assert_agree(window) -> None:  # type: ignore[no-untyped-def]
    """The document and the scene agree: the same objects, each view showing its object's
    current value (point counts), no colour bar without a surface coloured by curvature, and
    the hover marker only on a visible object."""
    doc, views = window.doc, window.scene.views
    assert set(views) == set(doc.ids())
    bars = set()
    for object_id in doc.ids():
        obj, view = doc.object(object_id), views[object_id]
        assert view.obj == obj
        assert view.points_mesh.n_points == obj.points3d().shape[0]
        np.testing.assert_allclose(np.asarray(view.points_mesh.points), obj.points3d())
        if hasattr(view, "knots_mesh"):             # a curve: its line and knot markers are the curve's
            from core.geometry.points import pad3
            from core.geometry.sampling import breakpoints

            np.testing.assert_allclose(np.asarray(view.curve_mesh.points), pad3(obj.curve.evaluate(view.sample_params)),
                                       atol=1e-9)
            np.testing.assert_allclose(np.asarray(view.knots_mesh.points), pad3(breakpoints(obj.curve)[1]), atol=1e-9)
        if getattr(view, "_bar_title", None):
            bars.add(view._bar_title)
    assert set(window.plotter.scalar_bars.keys()) == bars
    if window.hover_actor.GetVisibility():
        assert window.scene.hovered is not None and doc.object(window.scene.hovered[0]).display.visible


def close_modals(qtbot, interval_ms: int = 40):  # type: ignore[no-untyped-def]
    """Answer every modal dialog that opens (reject / close), as a user pressing Escape."""
    from PyQt6.QtCore import QTimer
    from PyQt6.QtWidgets import QApplication, QDialog

    def close() -> None:
        for widget in QApplication.topLevelWidgets():
            if isinstance(widget, QDialog) and widget.isVisible():
                widget.reject()

    timer = QTimer()
    timer.timeout.connect(close)
    timer.start(interval_ms)
    return timer


def menu_actions(window, path: str) -> list:  # type: ignore[no-untyped-def]
    """The actions a user finds in the menu ``path`` ("View", "Surface/In u"), submenus opened."""
    out = []
    for action in window.table.menus[path].actions():
        if action.isSeparator():
            continue
        sub = action.menu()
        out.extend(a for a in sub.actions() if not a.isSeparator()) if sub is not None else out.append(action)
    return out


def all_menu_actions(window) -> list:  # type: ignore[no-untyped-def]
    """Every action of every menu bar menu (submenus opened), in menu order."""
    return [a for path in ("File", "Edit", "Add", "Curve", "Surface", "View", "Help")
            for a in menu_actions(window, path)]


def notice(window) -> str:  # type: ignore[no-untyped-def]
    """The notice a person sees in the status line now: the label must be shown, on screen, with
    room for at least a few words (what ``currentMessage()`` never checked)."""
    label = window.messages.notice
    assert label.isVisible() and label.width() >= 200, (label.isVisible(), label.width())
    return label.full_text()


@pytest.fixture
def feature_bench(qtbot, tmp_path: Path):  # type: ignore[no-untyped-def]
    """``feature_bench(build)``: one feature on a bare editor context (tests/app/feature_bench.py),
    shown and active, so its QActions' shortcuts reach it as a user's keys would."""
    from tests.app.feature_bench import FeatureBench

    made: list = []

    def make(build):  # type: ignore[no-untyped-def]
        bench = FeatureBench(tmp_path / "bench.ini", build)
        qtbot.addWidget(bench)
        bench.show()
        qtbot.waitExposed(bench)
        bench.activateWindow()
        qtbot.waitUntil(bench.isActiveWindow)
        made.append(bench)
        return bench

    yield make
    for bench in made:
        bench.undo.setClean()
        bench.close_bench()
