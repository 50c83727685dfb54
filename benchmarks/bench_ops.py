"""Speed of the operations and fits of core/ against scipy where both do the same job, measured
in one run (ratio = Knotwork / scipy; < 1: Knotwork is faster), plus the editor-sized costs of
the operations scipy does not have.

Run: ``.venv/bin/python benchmarks/bench_ops.py``. Each case checks that both agree first.
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Callable

import numpy as np
import scipy.interpolate as si

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from timing import best, check

from core import (
    BSplineCurve,
    approximate,
    elevate_degree,
    insert_knot,
    interpolate,
    reduce_degree,
    remove_knot,
    split,
    to_bezier,
)
from core.construct.fitting import data_parameters

RNG = np.random.default_rng(2026)


def compared() -> None:
    q = np.cumsum(RNG.standard_normal((10_000, 3)), axis=0)
    u = data_parameters(q)
    ours = interpolate(q, 3)
    check(ours.control_points, si.make_interp_spline(u, q, 3, t=ours.knots).c, "interpolate", 1e-8)
    a = best(lambda: interpolate(q, 3))
    b = best(lambda: si.make_interp_spline(u, q, 3, t=ours.knots))
    print(f"interpolate 10^4 points, cubic   {a * 1e3:8.2f} ms  scipy {b * 1e3:8.2f} ms  ratio {a / b:5.2f}")
    fit, _ = approximate(q, 500, 3, fixed_ends=False)
    check(fit.control_points, si.make_lsq_spline(u, q, fit.knots, 3).c, "approximate", 1e-8)
    a = best(lambda: approximate(q, 500, 3, fixed_ends=False))
    b = best(lambda: si.make_lsq_spline(u, q, fit.knots, 3))
    print(f"approximate 10^4 -> 500 points     {a * 1e3:8.2f} ms  scipy {b * 1e3:8.2f} ms  ratio {a / b:5.2f}")
    curve = BSplineCurve(RNG.random((1000, 3)), 3)
    tck = (curve.knots, list(curve.control_points.T), 3)
    t, c, _ = si.insert(0.50005, tck)
    check(insert_knot(curve, 0.50005).control_points, np.asarray(c).T[:1001], "insert_knot", 1e-8)
    a = best(lambda: insert_knot(curve, 0.50005))
    b = best(lambda: si.insert(0.50005, tck))
    print(f"insert one knot, 1000-point cubic  {a * 1e3:8.2f} ms  FITPACK {b * 1e3:6.2f} ms  ratio {a / b:5.2f}")


def operations_on(curve: BSplineCurve) -> dict[str, Callable[[], object]]:
    value = float(curve.knots[curve.control_points.shape[0] // 2])
    return {"remove_knot": lambda: remove_knot(curve, value, tolerance=None),
            "elevate_degree": lambda: elevate_degree(curve),
            "reduce_degree": lambda: reduce_degree(curve),
            "split": lambda: split(curve, 0.50005),
            "to_bezier": lambda: to_bezier(curve)}


def alone() -> None:
    for n in (100, 1000):
        cases = operations_on(BSplineCurve(RNG.random((n, 3)), 3))
        line = "  ".join(f"{name} {best(fn, 3) * 1e3:7.1f} ms" for name, fn in cases.items())
        print(f"{n:5d}-point cubic: {line}")


if __name__ == "__main__":
    compared()
    alone()
