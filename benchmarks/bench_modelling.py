"""Loft of 10 sections x 100 control points and revolve of a 100-point profile, each against
OpenCASCADE on the same input (issue 23's target: under 50 ms each). Run:
    PYTHONPATH=. python benchmarks/bench_modelling.py (beside bench_ops.py, which times the knot
operations against scipy)."""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from core import BSplineCurve, loft, revolve  # noqa: E402
from tests.core.occt_oracle import occt_curve  # noqa: E402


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


if __name__ == "__main__":
    main()
