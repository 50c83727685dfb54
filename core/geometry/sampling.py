"""Parameters for display: a fixed count per span or a chordal tolerance, plus breakpoints.

Samples always include every breakpoint (distinct knot in the domain), so corners at multiple
knots are drawn sharp, and are returned sorted, which is the fast path of the evaluator.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError

from .curve import BSplineCurve
from .direction import Direction

FloatArray = NDArray[np.float64]


def breakpoint_parameters(direction: Direction) -> FloatArray:
    """Distinct knot values inside the closed domain [t_p, t_n], sorted."""
    low, high = direction.domain
    t = direction.knots
    return np.unique(t[(t >= low) & (t <= high)])


def span_samples(direction: Direction, per_span: int) -> FloatArray:
    """``per_span`` intervals on every non-empty span: ``S * per_span + 1`` sorted parameters."""
    if isinstance(per_span, bool) or not isinstance(per_span, (int, np.integer)) or per_span < 1:
        raise SplineError(f"per_span: must be an integer >= 1, got {per_span!r}")
    breaks = breakpoint_parameters(direction)
    steps = np.arange(per_span) / per_span
    inner = (breaks[:-1, None] + steps[None, :] * np.diff(breaks)[:, None]).ravel()
    return np.append(inner, breaks[-1])


def sample_parameters(curve: BSplineCurve, per_span: int | None = None,
                      tolerance: float | None = None, max_per_span: int = 512) -> FloatArray:
    """Sorted display parameters: ``per_span`` per span (default 16), or as many as keep the
    chord within ``tolerance`` of the curve.

    The chordal bound for a segment of parameter length ``dt`` is ``|C''| dt^2 / 8``; each span
    gets ``ceil(width * sqrt(max|C''| / (8 tol)))`` segments, ``max|C''|`` sampled on the span.
    """
    if tolerance is None:
        return span_samples(curve.direction, 16 if per_span is None else per_span)
    if not np.isfinite(tolerance) or tolerance <= 0:
        raise SplineError(f"tolerance: must be finite and > 0, got {tolerance!r}")
    breaks = breakpoint_parameters(curve.direction)
    probe = span_samples(curve.direction, 8)
    second = np.linalg.norm(curve.derivatives(probe, 2)[2], axis=1)
    per = np.maximum.reduceat(second[:-1], np.arange(0, probe.size - 1, 8))
    widths = np.diff(breaks)
    counts = np.ceil(widths * np.sqrt(per / (8.0 * tolerance)))
    counts = np.clip(counts, 1, max_per_span).astype(int)
    pieces = [b + np.arange(c) / c * w for b, c, w in zip(breaks[:-1], counts, widths)]
    return np.append(np.concatenate(pieces), breaks[-1])


def breakpoints(curve: BSplineCurve) -> tuple[FloatArray, FloatArray]:
    """Breakpoint parameters and the points on the curve there (the knots drawn on the curve)."""
    params = breakpoint_parameters(curve.direction)
    return params, curve.evaluate(params)


# ---------------------------------------------------------------------------- the drawing budget
#: Samples a view draws of one object (a curve's points, a surface's grid points), of a whole
#: design, and of a tube (each tube sample becomes a ring of vertices). A 1600-pixel image shows
#: a few thousand distinct points along a line, so these leave the screen every detail it can
#: show; they keep a view of any accepted design within about 1 GB (see tests/app render test).
DRAW_CURVE_SAMPLES = 2**18
DRAW_SURFACE_SAMPLES = 2**20
DRAW_DESIGN_SAMPLES = 2**22
DRAW_TUBE_SAMPLES = 2**14


def drawn_count(directions: tuple[Direction, ...], per_span: int) -> int:
    """How many samples ``per_span`` to a span makes: ``prod(S_i * per_span + 1)``."""
    return int(np.prod([(breakpoint_parameters(d).size - 1) * per_span + 1 for d in directions]))


def drawn_per_span(directions: tuple[Direction, ...], per_span: int, budget: int) -> int:
    """The most samples per span, at most ``per_span``, whose sample count stays within
    ``budget`` (at least 1: every breakpoint is always drawn, so corners stay sharp)."""
    k = int(per_span)
    if np.prod([(d.knots.size - 1) * k + 1 for d in directions]) <= budget:
        return k                                     # knots.size - 1 bounds the span count: no sort
    spans = [max(breakpoint_parameters(d).size - 1, 1) for d in directions]
    count = lambda k: int(np.prod([s * k + 1 for s in spans]))  # noqa: E731
    if count(k) <= budget:
        return k
    low, high = 1, k                                 # count(low) may exceed the budget: 1 is the floor
    while low < high:
        mid = (low + high + 1) // 2
        if count(mid) <= budget:
            low = mid
        else:
            high = mid - 1
    return low


def thinned(count: int, budget: int) -> NDArray[np.intp]:
    """At most ``budget`` indices of ``count`` samples, evenly spread, first and last kept."""
    if count <= budget:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, max(budget, 2)).round().astype(np.intp))
