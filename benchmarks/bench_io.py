"""Speed of the design loader on large and hostile files, against a bare ``json.loads`` of the
same text in the same run (ratio = load_design / json.loads; the parse is the floor).

Run: ``.venv/bin/python benchmarks/bench_io.py``. Targets (issue 15): a valid 10^6-point curve
loads in <= 3 s, any file under the 64 MB limit is accepted or refused in <= 2 s.
"""
from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from core.design.io import DesignFileError, load_design

N = 10**6
RNG = np.random.default_rng(15)


def curve_file(**extra: Any) -> dict[str, Any]:
    obj = {"type": "curve", "name": "big", "degree": 3, "mode": "clamped",
           "control_points": RNG.normal(size=(N, 3)).round(6).tolist()}
    obj.update(extra)
    return {"format": "knotwork-design", "version": 2, "objects": [obj]}


def cases() -> dict[str, str]:
    knots = np.concatenate([[0] * 3, np.linspace(0, 1, N - 2).round(9), [1] * 3]).tolist()
    bad_knots = list(knots)
    bad_knots[N // 2] = -1.0
    return {
        "valid 10^6-point curve": json.dumps(curve_file()),
        "valid 10^6-point curve, explicit knots": json.dumps(curve_file(knots=knots)),
        "10^6 knots, one decreasing": json.dumps(curve_file(knots=bad_knots)),
        "10^6 weights, all negative": json.dumps(curve_file(weights=[-1.0] * N)),
        "200,000 objects": json.dumps({"format": "knotwork-design", "version": 2, "objects": [
            {"type": "curve", "name": f"c{i}", "degree": 1, "mode": "clamped",
             "control_points": [[0, 0], [1, 1]]} for i in range(200_000)]}),
        "10^7 empty objects": "[" + ",".join(["{}"] * 10**7) + "]",
    }


def main() -> None:
    print(f"{'case':40s} {'MB':>6s} {'load':>8s} {'json':>8s} {'ratio':>6s}  outcome")
    with tempfile.TemporaryDirectory() as folder:
        for name, text in cases().items():
            path = Path(folder) / "design.json"
            path.write_text(text)
            start = time.perf_counter()
            try:
                load_design(path)
                outcome = "loaded"
            except DesignFileError as exc:
                outcome = exc.errors[0][:60]
            load = time.perf_counter() - start
            start = time.perf_counter()
            json.loads(text)
            parse = time.perf_counter() - start
            print(f"{name:40s} {len(text) / 2**20:6.1f} {load:7.2f}s {parse:7.2f}s {load / parse:6.2f}  {outcome}")


if __name__ == "__main__":
    main()
