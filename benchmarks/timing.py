"""What every benchmark script times with: the best of a few runs, and a check that two
implementations agree before their times are compared."""
from __future__ import annotations

import time
from typing import Callable

import numpy as np


def best(fn: Callable[[], object], repeat: int = 5) -> float:
    """Seconds of the fastest of ``repeat`` runs (the least disturbed by a shared machine)."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def check(a: np.ndarray, b: np.ndarray, what: str, tolerance: float = 1e-9) -> None:
    """Stop the benchmark when the results of two implementations disagree."""
    err = np.abs(np.asarray(a) - np.asarray(b)).max() / max(1.0, float(np.abs(b).max()))
    if err > tolerance:
        raise SystemExit(f"{what}: results disagree (relative error {err:.2e})")
