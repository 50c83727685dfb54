"""Hypothesis strategies and random generators for splines."""
from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from core import BSplineCurve


def random_knots(rng: np.random.Generator, n: int, p: int, kind: str) -> np.ndarray:
    """A valid full knot vector: clamped, open (unclamped, non-uniform) or with multiplicities."""
    if kind == "clamped":
        inner = np.sort(rng.random(n - p - 1))
        return np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    if kind == "open":
        return np.sort(rng.random(n + p + 1)) * 3.0 - 1.0
    # interior knots with multiplicities up to p
    t: list[float] = []
    while len(t) < n - p - 1:
        v = float(rng.random())
        m = int(min(rng.integers(1, p + 1), n - p - 1 - len(t)))
        t.extend([v] * m)
    return np.concatenate([np.zeros(p + 1), np.sort(t), np.ones(p + 1)])


@st.composite
def curves(draw: st.DrawFn, modes: tuple[str, ...] = ("open", "clamped", "closed"),
           rational: bool = True, dim: int | None = None) -> BSplineCurve:
    p = draw(st.integers(1, 10))
    n = draw(st.integers(p + 1, p + 8))
    d = dim or draw(st.sampled_from([2, 3]))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    mode = draw(st.sampled_from(modes))
    weights = rng.uniform(0.2, 5.0, n) if rational and draw(st.booleans()) else None
    return BSplineCurve(rng.uniform(-10, 10, (n, d)), p, weights=weights, mode=mode)
