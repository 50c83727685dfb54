"""KNOTWORK_PROFILE: the frame log the drag benchmark reads (renders, drag steps, mouse moves and
where the view is on the screen)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
from PyQt6.QtCore import QPoint

from tests.app.conftest import ROOT, drag, screen_pos


def _bench():  # type: ignore[no-untyped-def]
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import bench_drag
    finally:
        sys.path.pop(0)
    return bench_drag


def test_nothing_is_installed_without_the_variable(window, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from app.profiling import log_frames_if_requested

    monkeypatch.delenv("KNOTWORK_PROFILE", raising=False)
    assert log_frames_if_requested(window.plotter, window.dragger) is None
    assert "move_drag_to" not in vars(window.dragger)


def test_log_records_frames_drag_steps_and_the_view(window, monkeypatch, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from app.profiling import log_frames_if_requested

    log = tmp_path / "frames.log"
    monkeypatch.setenv("KNOTWORK_PROFILE", str(log))
    assert log_frames_if_requested(window.plotter, window.dragger) is not None
    point = window.doc.object(window.doc.ids()[0]).curve.control_points[3]
    window.plotter.render()
    start = screen_pos(window, point)
    drag(window, start, start + QPoint(0, -30), steps=4)
    window.plotter.render()
    lines = _bench().read_log(log)
    kinds = [row[0] for row in lines]
    assert kinds[0] == "window" and kinds.count("move") == 4 and kinds.count("mouse") >= 4
    assert {row[3] for row in lines if row[0] == "render"} <= {"0", "1"} and "render" in kinds
    view = [row for row in lines if row[0] == "view"][-1]
    corner = window.plotter.mapToGlobal(QPoint(0, 0))
    x, y = _bench().to_screen(view, np.append(point, 0.0)[:3])
    assert (x - corner.x(), y - corner.y()) == (start.x(), start.y())    # the benchmark presses where the point is
