"""Loft of 10 sections x 100 control points and revolve of a 100-point profile, each against
OpenCASCADE on the same input (The target: under 50 ms each). Run:
    PYTHONPATH=. python benchmarks/bench_modelling.py (beside bench_ops.py, which times the knot
operations against scipy).

``--preview`` (needs a display: ``xvfb-run -a``) times the editor's live preview instead: a
loft's and a revolve's options dialog open over the real window while a source curve's control
point moves in a scripted loop; each frame is the construction recomputed, the preview mesh
rebuilt and the view rendered (frames/s, target 30).

``--drag`` (also under a display) is the user's path: the Loft dialog opened from its menu
QAction stays open (non-modal) while the mouse drags a control point of a source curve in the
view (Qt mouse events into the view widget, one event-loop pass per move, as X delivers them);
it reports the moves handled, the dialog's recomputes, the frames the view rendered and the
time of each part, with the load average (the machine is shared). ``--drag --x`` sends the
drag as real X events (xdotool, 100 Hz) to the window instead."""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from core import BSplineCurve, loft, revolve
from tests.core.occt_oracle import occt_curve


def best(fn, repeat: int = 5) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times) * 1e3


def main() -> None:
    from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeWire
    from OCP.BRepOffsetAPI import BRepOffsetAPI_ThruSections
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeRevol
    from OCP.gp import gp_Ax1, gp_Dir, gp_Pnt

    rng = np.random.default_rng(0)
    x = np.linspace(0, 10, 100)
    sections = [BSplineCurve(np.c_[x, rng.uniform(-0.2, 0.2, 100), np.full(100, k)], 3) for k in range(10)]
    profile = BSplineCurve(np.c_[1 + 0.5 * np.sin(x), np.zeros(100), x], 3)
    ours_loft = best(lambda: loft(sections, 3))
    ours_rev = best(lambda: revolve(profile))
    occ_sections = [occt_curve(c) for c in sections]

    def occ_loft() -> None:
        maker = BRepOffsetAPI_ThruSections(False, False)
        for c in occ_sections:
            maker.AddWire(BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(c).Edge()).Wire())
        maker.Build()

    occ_profile = occt_curve(profile)
    axis = gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1))
    theirs_loft = best(occ_loft, 3)
    theirs_rev = best(lambda: BRepPrimAPI_MakeRevol(BRepBuilderAPI_MakeEdge(occ_profile).Edge(), axis).Shape())
    print(f"loft 10 x 100:   knotwork {ours_loft:8.2f} ms   OCCT ThruSections {theirs_loft:8.2f} ms   "
          f"ratio {ours_loft / theirs_loft:.2f}   target < 50 ms: {'ok' if ours_loft < 50 else 'MISSED'}")
    print(f"revolve 100 pts: knotwork {ours_rev:8.2f} ms   OCCT MakeRevol     {theirs_rev:8.2f} ms   "
          f"ratio {ours_rev / theirs_rev:.2f}   target < 50 ms: {'ok' if ours_rev < 50 else 'MISSED'}")


def preview_fps(frames: int = 60) -> None:
    import os
    import tempfile

    os.environ.setdefault("QT_QPA_PLATFORM", "xcb")
    from PyQt6.QtCore import QSettings
    from PyQt6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication([])
    from app.main_window import MainWindow
    from app.modelling.dialog import ConstructionDialog
    from app.modelling.surface_families import FAMILIES
    from core.design.model import CurveObject, Design, SurfaceObject

    folder = Path(tempfile.mkdtemp())
    window = MainWindow(QSettings(str(folder / "s.ini"), QSettings.Format.IniFormat), recovery_folder=folder / "r")
    window.files.confirm_discard = lambda: True
    window.show()
    rng = np.random.default_rng(1)

    def sections(count: int, points: int) -> list[BSplineCurve]:
        x = np.linspace(0, 10, points)
        return [BSplineCurve(np.c_[x, rng.uniform(-0.2, 0.2, points), np.full(points, k)], 3) for k in range(count)]

    def profile(points: int) -> list[BSplineCurve]:
        x = np.linspace(0, 10, points)
        return [BSplineCurve(np.c_[1 + 0.5 * np.sin(x), np.zeros(points), x], 3)]

    cases = [("loft", "3 sections x 8 points", sections(3, 8)), ("loft", "10 sections x 100 points", sections(10, 100)),
             ("revolve", "8-point profile", profile(8)), ("revolve", "100-point profile", profile(100))]
    for key, what, curves in cases:
        family = FAMILIES[key]
        window.load_design(Design(tuple(CurveObject(f"c{k}", c) for k, c in enumerate(curves))))
        window.fit_view()
        live = list(curves)

        def build(values: dict, family=family, live=live):  # type: ignore[no-untyped-def]
            from app.modelling.dialog import Outcome
            surface, note = family.make(live, values)
            return Outcome(SurfaceObject("preview", surface), note)

        dialog = ConstructionDialog(window, key, family.fields(live), build, window.modelling.preview)
        dialog.show()
        app.processEvents()
        moved = live[0].control_points.copy()
        update = render = 0.0
        for frame in range(frames):             # the drag: one control point of the first curve moves
            moved[len(moved) // 2, 1] = 0.5 * np.sin(frame / 5)
            start = time.perf_counter()
            live[0] = live[0].with_control_points(moved.copy())
            dialog.recompute()                  # the construction, the document's preview, the preview mesh
            middle = time.perf_counter()
            window.plotter.render()
            update, render = update + middle - start, render + time.perf_counter() - middle
        app.processEvents()
        bare = best(window.plotter.render, frames) / 1e3    # the peer: the same view rendered, nothing changed
        assert dialog.outcome is not None, dialog.reason.text()
        dialog.reject()
        window.modelling.preview.close()
        fps, frame_fps = frames / update, frames / (update + render)
        print(f"live preview {key:8s} {what:26s} recompute+preview {fps:7.1f} /s (target 30: "
              f"{'ok' if fps >= 30 else 'MISSED'})   with render {frame_fps:6.1f} /s   "
              f"render alone {1 / bare:6.1f} /s")
    window.undo.setClean()
    window.close()


def drag_fps(moves: int = 120, real: bool = False) -> None:
    import os
    import tempfile

    os.environ.setdefault("QT_QPA_PLATFORM", "xcb")
    from PyQt6.QtCore import QPoint, QSettings, Qt
    from PyQt6.QtTest import QTest
    from PyQt6.QtWidgets import QApplication

    app = QApplication.instance() or QApplication([])
    from app.main_window import MainWindow
    from core.design.model import CurveObject, Design
    from tests.app.conftest import screen_pos

    folder = Path(tempfile.mkdtemp())
    window = MainWindow(QSettings(str(folder / "s.ini"), QSettings.Format.IniFormat), recovery_folder=folder / "r")
    window.files.confirm_discard = lambda: True
    window.resize(1400, 900)
    window.show()
    spent = {"recompute": 0.0, "render": 0.0, "frames": 0}
    render = window.plotter.render

    def timed_render() -> None:
        begin = time.perf_counter()
        render()
        spent["render"] += time.perf_counter() - begin
        spent["frames"] += 1

    window.plotter.render = timed_render                    # type: ignore[method-assign]

    def x_gesture(start: QPoint) -> float:
        """The same circle as real X events (xdotool at 100 Hz) while the event loop runs: seconds."""
        import subprocess

        origin = window.plotter.mapToGlobal(start)
        chain: list[str] = ["mousemove", str(origin.x()), str(origin.y()), "mousedown", "1", "sleep", "0.2"]
        for k in range(moves):
            angle = 2 * np.pi * k / moves
            chain += ["mousemove", str(origin.x() + int(40 * np.sin(angle))),
                      str(origin.y() + int(40 * (1 - np.cos(angle)))), "sleep", "0.01"]
        proc = subprocess.Popen(["xdotool", *chain, "mouseup", "1"])
        pressed = time.perf_counter() + 0.2
        while time.perf_counter() < pressed:
            app.processEvents()
        spent.update(recompute=0.0, render=0.0, frames=0)
        began = time.perf_counter()
        while proc.poll() is None:
            app.processEvents()
        elapsed = time.perf_counter() - began
        for _ in range(20):
            app.processEvents()
        return elapsed

    def gesture(start: QPoint) -> float:
        """Press, one circle of ``moves`` mouse moves (an event-loop pass each), release: seconds."""
        if real:
            return x_gesture(start)
        QTest.mousePress(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
        app.processEvents()
        spent.update(recompute=0.0, render=0.0, frames=0)
        began = time.perf_counter()
        for k in range(moves):
            angle = 2 * np.pi * k / moves
            QTest.mouseMove(window.plotter, start + QPoint(int(40 * np.sin(angle)), int(40 * (1 - np.cos(angle)))))
            app.processEvents()
        elapsed = time.perf_counter() - began
        QTest.mouseRelease(window.plotter, Qt.MouseButton.LeftButton, Qt.KeyboardModifier.NoModifier, start)
        app.processEvents()
        return elapsed

    for count, points in ((3, 8), (10, 100)):
        x = np.linspace(0, 10, points)
        curves = [BSplineCurve(np.c_[x, 2.0 * k + 0.3 * np.sin(x + k), np.full(points, 0.5 * k)], 3)
                  for k in range(count)]
        window.load_design(Design(tuple(CurveObject(f"s{k}", c) for k, c in enumerate(curves))))
        window.set_view("top")
        window.doc.select_objects(window.doc.ids())
        app.processEvents()
        target = window.doc.ids()[count // 2]
        start = screen_pos(window, window.doc.object(target).curve.control_points[points // 2])
        bare = gesture(start)                                 # the peer: the same drag, no dialog open
        bare_frames = spent["frames"]
        window.undo.undo()
        window.table.action("surface.from.loft").trigger()
        dialog = window.modelling.dialog
        assert dialog is not None and dialog.isVisible() and not dialog.isModal()
        recompute = dialog.recompute

        def timed_recompute(*args: object, recompute=recompute) -> None:  # type: ignore[no-untyped-def]
            begin = time.perf_counter()
            recompute()
            spent["recompute"] += time.perf_counter() - begin

        dialog.recompute = timed_recompute                  # type: ignore[method-assign]
        runs = dialog.recomputes
        elapsed = gesture(start)
        recomputes, frames = dialog.recomputes - runs, int(spent["frames"])
        assert recomputes > 0, "the preview did not follow the drag"
        dialog.reject()
        load = os.getloadavg()
        kind = "X (xdotool)" if real else "Qt"
        print(f"loft {count} sections x {points} points, {moves} {kind} drag moves: with the dialog open "
              f"{frames / elapsed:5.1f} frames/s ({frames} frames, render {1e3 * spent['render'] / max(frames, 1):.1f} "
              f"ms each; {recomputes} recomputes, {1e3 * spent['recompute'] / max(recomputes, 1):.1f} ms each: loft "
              f"+ document preview + preview mesh) vs {bare_frames / bare:5.1f} frames/s with no dialog "
              f"(ratio {(frames / elapsed) / (bare_frames / bare):.2f}); target 30: "
              f"{'ok' if frames / elapsed >= 30 else 'MISSED'}; load average {load[0]:.2f} {load[1]:.2f}")
    window.plotter.render = render                          # type: ignore[method-assign]
    window.undo.setClean()
    window.close()


if __name__ == "__main__":
    if "--preview" in sys.argv:
        preview_fps()
    elif "--drag" in sys.argv:
        drag_fps(real="--x" in sys.argv)
    else:
        main()
