"""Speed of "Fit points from file…" on 10^4 and 10^5 points: reading the rows
(``core.design.point_files``) against ``np.loadtxt`` of the same text, and the fit
(``app.fit.fit_settings.fit_points``: interpolation A9.1, approximation A9.7) against
``scipy.interpolate.make_interp_spline`` / ``make_lsq_spline`` on the same parameters and knots.
Ratios = ours / theirs (best of 3 in the same run).

Run: ``.venv/bin/python benchmarks/bench_fit_file.py``.
"""
from __future__ import annotations

import io
import sys
from pathlib import Path

import numpy as np
from scipy.interpolate import make_interp_spline, make_lsq_spline

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from timing import best

from app.fit.fit_settings import FitSettings, fit_points
from core.construct.fitting import data_parameters
from core.design.point_files import read_point_text


def report(count: int, rng: np.random.Generator) -> None:
    points = np.cumsum(rng.normal(size=(count, 3)), axis=0)
    text = "\n".join(" ".join(repr(float(v)) for v in row) for row in points)
    ours = best(lambda: read_point_text(text), 3)
    ref = best(lambda: np.loadtxt(io.StringIO(text)), 3)
    print(f"{f'read {count} rows vs np.loadtxt':44} {ours * 1e3:9.1f} {ref * 1e3:9.1f} {ours / ref:6.2f}")
    fit = fit_points(points, FitSettings())
    u = data_parameters(points)
    ours = best(lambda: fit_points(points, FitSettings()), 3)
    ref = best(lambda: make_interp_spline(u, points, k=3, t=fit.curve.knots), 3)
    print(f"{f'interpolate {count}, cubic vs make_interp_spline':44} {ours * 1e3:9.1f} {ref * 1e3:9.1f} "
          f"{ours / ref:6.2f}")
    approx = FitSettings(n_control=count // 20)
    knots = fit_points(points, approx).curve.knots
    ours = best(lambda: fit_points(points, approx), 3)
    ref = best(lambda: make_lsq_spline(u, points, knots, k=3), 3)
    print(f"{f'approximate {count} by {count // 20} vs make_lsq_spline':44} {ours * 1e3:9.1f} "
          f"{ref * 1e3:9.1f} {ours / ref:6.2f}")


def main() -> None:
    rng = np.random.default_rng(11)
    print(f"{'case':44} {'ours ms':>9} {'ref ms':>9} {'ratio':>6}")
    for count in (10**4, 10**5):
        report(count, rng)


if __name__ == "__main__":
    main()
