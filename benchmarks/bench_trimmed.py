"""Speed of trimmed surfaces: tessellating a 40 x 40 face with three holes (target <= 20 ms),
importing the filleted block from STEP, and a control point drag on it (target
>= 30 frames/s: only the moved face is re-evaluated, nothing is cut again).

Run: ``.venv/bin/python benchmarks/bench_trimmed.py`` (needs OCP for the block; the drag runs in
an off-screen VTK window, under ``xvfb-run`` on a headless machine). Each case is the best of
several repeats; the untrimmed grid of the same face is timed beside the tessellation, so the
ratio says what the trim costs on this machine whatever its speed.
"""
from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from timing import best

from core.construct.conics import circle
from core.geometry.surface import BSplineSurface
from core.trim.model import TrimLoop, domain_loop, oriented_trim
from core.trim.tessellate import TrimMeshEvaluator, tessellate


def three_hole_face():  # type: ignore[no-untyped-def]
    g = np.meshgrid(np.linspace(0, 40, 6), np.linspace(0, 40, 6), indexing="ij")
    z = 2 * np.sin(g[0] / 9) * np.cos(g[1] / 11)
    s = BSplineSurface(np.stack([g[0], g[1], z], -1), (3, 3))
    holes = [TrimLoop((circle(r, c),)) for r, c in ((0.1, (0.25, 0.25)), (0.12, (0.6, 0.3)), (0.15, (0.5, 0.7)))]
    return oriented_trim(s, domain_loop(s), holes)


def tessellation() -> None:
    t = three_hole_face()
    u = v = np.linspace(0, 1, 41)
    tol = 0.05 / 40                                   # the view's share of a grid step (app.scene.trimmed_view)

    def cut() -> None:
        t.rings.__self__._rings.clear()               # type: ignore[attr-defined]   # sample the loops again too
        tess = tessellate(t, u, v, tol)
        TrimMeshEvaluator(t.surface, tess.uv).evaluate(t.surface)

    tess = tessellate(t, u, v, tol)
    evaluator = TrimMeshEvaluator(t.surface, tess.uv)
    whole = best(cut, 15)
    move = best(lambda: evaluator.evaluate(t.surface), 41)
    grid = best(lambda: t.surface.evaluate(u, v), 41)
    print(f"tessellate a 40 x 40 face with three holes: {whole * 1e3:.1f} ms (cut {tess.cut_cells} cells, "
          f"{tess.triangles.shape[0]} triangles; target <= 20 ms)")
    print(f"  re-evaluate its mesh for a moved point: {move * 1e3:.2f} ms; the untrimmed 41 x 41 grid: "
          f"{grid * 1e3:.2f} ms (ratio {move / grid:.2f})")


def isolines() -> None:
    """The knot isolines of the same face cut at its loops (once per trim and sampling; a drag
    only re-evaluates them), beside the untrimmed isolines' evaluation."""
    from core.trim.isolines import trimmed_isolines

    t = three_hole_face()
    u = v = np.linspace(0, 1, 41)
    knots = np.linspace(0, 1, 6)
    tol = 0.05 / 40

    def cut() -> None:
        trimmed_isolines(t, knots, v, 0, tol)
        trimmed_isolines(t, knots, u, 1, tol)

    whole = best(cut, 9)
    plain = best(lambda: (t.surface.evaluate(knots, v), t.surface.evaluate(u, knots)), 41)
    print(f"cut its 12 knot isolines at the holes: {whole * 1e3:.1f} ms (their untrimmed evaluation "
          f"{plain * 1e3:.2f} ms)")


def block_import_and_drag() -> None:
    try:
        from tests.core.test_trimmed_files import write
        from tests.core.trimmed_parts import block
    except ImportError as exc:
        print(f"block: skipped ({exc})")
        return
    from core.exchange import import_design

    with tempfile.TemporaryDirectory() as folder:
        path = write(block(), Path(folder) / "part.step")
        start = time.perf_counter()
        design = import_design(path).design
        print(f"import the filleted block (27 faces, 2 trimmed): {time.perf_counter() - start:.2f} s "
              f"(one OCP import and a worker included)")
    from core.design.model import TrimmedSurfaceObject, untrimmed_object

    index = next(i for i, o in enumerate(design.objects) if isinstance(o, TrimmedSurfaceObject))
    trimmed = drag_rate(design.objects, index)
    plain = drag_rate(tuple(untrimmed_object(o) if isinstance(o, TrimmedSurfaceObject) else o
                            for o in design.objects), index)
    for label, (rate, update, render) in (("trimmed", trimmed), ("untrimmed (the same surfaces whole)", plain)):
        print(f"drag a point of the block's drilled top face, {label}: {rate:.1f} frames/s: update "
              f"{update * 1e3:.1f} ms, render {render * 1e3:.1f} ms a frame")
    print(f"  trimmed / untrimmed frame time: {plain[0] / trimmed[0]:.2f} (target >= 30 frames/s; 13.8 before "
          f"trims on the issue's machine; software GL under Xvfb renders far slower)")


def drag_rate(objects, index: int, frames: int = 30):  # type: ignore[no-untyped-def]
    import pyvista as pv

    from app.scene.scene import Scene
    from core.design.model import with_display

    plotter = pv.Plotter(off_screen=True, window_size=(900, 700))
    scene = Scene(plotter)
    for i, obj in enumerate(objects):
        scene.add(i, with_display(obj, show_net=False))
    plotter.view_isometric()
    plotter.screenshot(None, return_img=True)            # the first frame (pyvista renders none before)
    window = plotter.ren_win
    obj = objects[index]
    base = obj.surface.control_net[0, 0]
    updating = rendering = 0.0
    for k in range(frames):
        start = time.perf_counter()
        moved = obj.with_points([(0, 0)], [base + [0, 0, 0.05 * np.sin(k / 5)]])
        scene.update(index, moved, [(0, 0)])
        middle = time.perf_counter()
        window.Render()
        updating, rendering = updating + middle - start, rendering + time.perf_counter() - middle
    plotter.close()
    return frames / (updating + rendering), updating / frames, rendering / frames


if __name__ == "__main__":
    tessellation()
    isolines()
    block_import_and_drag()
