"""Offset, extend and sweep of curves with 10^6 control points: linear memory, or one clear
refusal at a stated limit. ``offset`` of a 3-D curve without a normal took its plane from a full
SVD of the control points (a 10^6 x 10^6 U: 7.3 TiB, MemoryError); the plane now comes from the
3 x 3 triangle of a QR, and the curve is refused past the offset's node limit (4 nodes a span,
``MAX_NODES`` in all). ``extend`` (whole-curve join and knot-removal check) and ``sweep`` (a
section at every rail breakpoint, ``MAX_SECTIONS``) refuse past their limits before any work.
Reference for the plane: the exact normal of the plane the points were built in.
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve
from core.construct.surfaces_sweep import MAX_PROFILE_POINTS, MAX_SECTIONS, sweep
from core.errors import SplineError
from core.ops.joining import MAX_EXTEND_POINTS, extend
from core.ops.offset import MAX_NODES, _plane_normal, offset

EPS = np.finfo(float).eps


def tilted_spiral(n: int) -> BSplineCurve:
    t = np.linspace(0, 40 * np.pi, n)
    flat = np.column_stack([np.cos(t) * (1 + t / 100), np.sin(t) * (1 + t / 100), np.zeros(n)])
    # the plane z = 0 turned by a rotation whose entries are exact in binary (3-4-5 triangle)
    rotation = np.array([[1, 0, 0], [0, 0.6, -0.8], [0, 0.8, 0.6]])
    return BSplineCurve(flat @ rotation.T, 3)


@pytest.fixture(scope="module")
def big() -> BSplineCurve:
    return tilted_spiral(10 ** 6)


def test_the_plane_of_a_million_points_in_linear_memory(big: BSplineCurve) -> None:
    curve = big
    normal = _plane_normal(curve, None)
    # the points lie in the plane to rounding (a few eps of their size, 2.3): the normal's error
    # is that over the points' spread
    expected = np.array([0.0, -0.8, 0.6])
    assert min(np.linalg.norm(normal - expected), np.linalg.norm(normal + expected)) <= 64 * EPS * 2.3


def test_offset_of_a_million_points_is_refused_at_its_stated_limit(big: BSplineCurve) -> None:
    with pytest.raises(SplineError, match=rf"curve: .*at most {(MAX_NODES - 1) // 4} spans"):
        offset(big, 0.01)


def test_extend_and_sweep_refuse_a_million_points_before_any_work(big: BSplineCurve) -> None:
    with pytest.raises(SplineError, match=rf"curve: .*at most {MAX_EXTEND_POINTS} control points"):
        extend(big, 1.0)
    profile = BSplineCurve([[0, 0, 0], [0.1, 0, 0], [0.1, 0.1, 0]], 2)
    with pytest.raises(SplineError, match=rf"rail: .*at most {MAX_SECTIONS - 1} spans"):
        sweep(profile, big)
    rail = BSplineCurve([[0, 0, 0], [0, 0, 1], [0, 1, 2]], 2)
    with pytest.raises(SplineError, match=rf"profile: .*at most {MAX_PROFILE_POINTS} control points"):
        sweep(big, rail)
