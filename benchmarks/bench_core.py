"""Speed of core/ against scipy, measured in the same run (ratios < 1: Knotwork is faster).

Run: ``.venv/bin/python benchmarks/bench_core.py`` (or ``make bench``). Each case reports the
best of several repeats of both implementations, on the same inputs, and checks that the two
agree before timing them. The millisecond surface cases take 41 repeats: with 7 the first calls'
page faults on fresh 6 MB results still showed in the best time, for both implementations.
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable

import numpy as np
from scipy.interpolate import BSpline

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from timing import best, check

from core import BSplineCurve, BSplineSurface, CurveSampler

RNG = np.random.default_rng(2026)
M = 10**6


def curve_case(degree: int, rational: bool = False) -> tuple[Callable, Callable, BSplineCurve]:
    pts = RNG.normal(size=(100, 3))
    w = RNG.uniform(0.5, 2.0, 100) if rational else None
    curve = BSplineCurve(pts, degree, weights=w)
    u = np.linspace(0, 1, M)
    if rational:
        ref = BSpline(curve.knots, np.hstack([pts * w[:, None], w[:, None]]), degree)

        def theirs() -> np.ndarray:
            h = ref(u)
            return h[:, :3] / h[:, 3:]
    else:
        ref = BSpline(curve.knots, pts, degree)

        def theirs() -> np.ndarray:
            return ref(u)
    return (lambda: curve.evaluate(u)), theirs, curve


def surface_case(n: int, degree: int) -> tuple[Callable, Callable]:
    net = RNG.normal(size=(n, n, 3))
    s = BSplineSurface(net, degree)
    u = np.linspace(0, 1, 500)
    t = s.knots[0]

    def theirs() -> np.ndarray:
        bu = BSpline.design_matrix(u, t, degree)
        bv = BSpline.design_matrix(u, t, degree)
        half = (bu @ net.reshape(n, -1)).reshape(500, n, 3).transpose(1, 0, 2).reshape(n, -1)
        return np.ascontiguousarray((bv @ half).reshape(500, 500, 3).transpose(1, 0, 2))

    return (lambda: s.evaluate(u, u)), theirs


def main() -> None:
    rows: list[tuple[str, float, float, float]] = []

    def record(name: str, ours: Callable, theirs: Callable, target: float) -> None:
        check(ours(), theirs(), name)
        repeat = 7 if name.startswith("curve") or name.startswith("NURBS") else 41
        a, b = best(ours, repeat), best(theirs, repeat)
        rows.append((name, a, b, target))

    for degree in (3, 10):
        ours, theirs, _ = curve_case(degree)
        record(f"curve p={degree}, 100 pts, 1e6 params", ours, theirs, 0.4)
    ours, theirs, curve = curve_case(3)
    u = np.linspace(0, 1, M)
    ref = BSpline(curve.knots, curve.control_points, 3)
    record("curve p=3 1st+2nd derivatives, 1e6", lambda: curve.derivatives(u, 2)[1:],
           lambda: np.stack([ref(u, 1), ref(u, 2)]), 0.4)
    ours, theirs, _ = curve_case(3, rational=True)
    record("NURBS curve p=3, 1e6 params", ours, theirs, 0.4)
    ours, theirs = surface_case(20, 3)
    record("surface 20x20 bicubic, 500x500", ours, theirs, 0.5)
    ours, theirs = surface_case(50, 5)
    record("surface 50x50 degree 5, 500x500", ours, theirs, 0.5)

    # one control point moved on a 10^4-sample cubic: local update vs a full scipy evaluation
    curve = BSplineCurve(RNG.normal(size=(100, 3)), 3)
    params = np.linspace(0, 1, 10**4)
    sampler = CurveSampler(curve, params)
    moved = curve.with_point(50, [0.0, 0.0, 3.0])
    ref = BSpline(curve.knots, moved.control_points, 3)
    sampler.update(moved, [50])
    check(sampler.values, ref(params), "one-point update")
    rows.append(("move 1 point, 1e4-sample cubic (update)",
                 best(lambda: sampler.update(moved, [50]), 51),
                 best(lambda: ref(params), 51), 0.1))

    width = max(len(r[0]) for r in rows)
    print(f"{'case'.ljust(width)}  {'knotwork':>10}  {'scipy':>10}  {'ratio':>6}  target  ok")
    for name, a, b, target in rows:
        ratio = a / b
        print(f"{name.ljust(width)}  {a * 1e3:8.2f}ms  {b * 1e3:8.2f}ms  {ratio:6.3f}  "
              f"<={target:<4}  {'yes' if ratio <= target else 'NO'}")


if __name__ == "__main__":
    main()
