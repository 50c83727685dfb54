"""The drawing budget: the heaviest designs a file may hold render within 1 GB of memory (peak
resident size of the render process, measured by ``resource.getrusage`` in a subprocess), and the
render says when it draws fewer samples than the file asks."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.scene.render import drawing_budget
from core.design.io import save_design
from core.design.model import CurveDisplay, CurveObject, Design, SurfaceObject
from core.geometry.curve import BSplineCurve
from core.geometry.sampling import (
    DRAW_CURVE_SAMPLES,
    DRAW_DESIGN_SAMPLES,
    DRAW_SURFACE_SAMPLES,
    drawn_count,
    drawn_per_span,
)
from core.geometry.surface import BSplineSurface

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

ROOT = Path(__file__).resolve().parents[2]
GIB_KB = 1024 * 1024                      # ru_maxrss is in kilobytes on Linux
MEASURE = ("import resource, subprocess, sys; r = subprocess.run(sys.argv[1:], capture_output=True, text=True); "
           "sys.stdout.write(r.stderr); print(r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)")


def walk(n: int, seed: int = 0) -> np.ndarray:
    return np.cumsum(np.random.default_rng(seed).normal(size=(n, 3)), axis=0)


def heavy_designs() -> dict[str, Design]:
    return {"cubic-20000-at-1024": Design((CurveObject("heavy", BSplineCurve(walk(20_000), 3),
                                                       CurveDisplay(samples_per_span=1024)),)),
            "tube-50000": Design((CurveObject("tube", BSplineCurve(walk(50_000), 3), CurveDisplay(tube_radius=0.5)),)),
            # 10^6 points rounded to 2 decimals: 35 MB, under the 64 MB a design file may have
            "curve-10^6": Design((CurveObject("million", BSplineCurve(np.round(walk(10**6), 2), 3),
                                              CurveDisplay(samples_per_span=1)),))}


@pytest.mark.parametrize("name", list(heavy_designs()))
def test_a_heavy_design_renders_within_a_gigabyte_and_says_so(name: str, tmp_path: Path) -> None:
    source, out = tmp_path / f"{name}.json", tmp_path / f"{name}.png"
    save_design(heavy_designs()[name], source)
    run = subprocess.run([sys.executable, "-c", MEASURE, sys.executable, "-m", "app.cli", "render", str(source),
                          "-o", str(out)], capture_output=True, text=True, cwd=ROOT,
                         timeout=600, env={k: v for k, v in __import__("os").environ.items() if k != "DISPLAY"})
    *messages, last = run.stdout.strip().splitlines()
    code, peak_kb = map(int, last.split())
    assert code == 0, run.stdout + run.stderr
    assert any("drawing budget" in m or "its tube is drawn through" in m or "are not drawn" in m
               for m in messages), messages
    assert peak_kb < GIB_KB, f"{name}: peak {peak_kb / 1024:.0f} MB"
    image = np.asarray(Image.open(out).convert("L"))
    assert (image < 128).mean() > 0.01                       # the curve is there, not a blank image


def test_the_budget_keeps_every_breakpoint_and_shares_the_design_budget() -> None:
    big = BSplineCurve(walk(20_000), 3)
    per = drawn_per_span((big.direction,), 1024, DRAW_CURVE_SAMPLES)
    assert drawn_count((big.direction,), per) <= DRAW_CURVE_SAMPLES < drawn_count((big.direction,), per + 1)
    net = np.random.default_rng(1).normal(size=(400, 400, 3))
    surfaces = [SurfaceObject(f"s{i}", BSplineSurface(net + i, (3, 3))) for i in range(6)]
    design = Design(tuple(surfaces) + (CurveObject("heavy", big, CurveDisplay(samples_per_span=1024)),))
    drawn, notes = drawing_budget(design)
    counts = [drawn_count(o.directions, o.display.samples_per_span) for o in drawn.objects]
    assert sum(counts) <= DRAW_DESIGN_SAMPLES and max(counts[:-1]) <= DRAW_SURFACE_SAMPLES
    assert sum("samples per span instead of" in n for n in notes) == len(design.objects)
    assert sum("are not drawn" in n for n in notes) == len(surfaces)          # 160,000 net points each
    small = Design((CurveObject("small", BSplineCurve(walk(7), 3)),))
    assert drawing_budget(small) == (small, [])
