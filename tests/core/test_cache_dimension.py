"""A cached curve sampler asked about a curve of another dimension (a 2-D curve moved out of its
plane) re-evaluates it whole instead of failing to broadcast (3,) rows into (2,) ones."""
from __future__ import annotations

import numpy as np

from core.geometry.cache import CurveSampler
from core.geometry.curve import BSplineCurve
from core.transforms import translate


def test_sampler_follows_a_2d_curve_made_3d() -> None:
    flat = BSplineCurve(np.array([[0.0, 0.0], [1.0, 2.0], [2.5, -1.0], [4.0, 1.5], [5.0, 0.0]]), 3)
    params = np.linspace(0.0, 1.0, 33)
    sampler = CurveSampler(flat, params)
    lifted = translate(flat, (0.0, 0.0, 1.5))
    assert lifted.dimension == 3
    assert not sampler.matches(lifted)              # same knots, other dimension: not the same samples
    rows = sampler.update(lifted, range(5))
    assert rows == [slice(None)]
    np.testing.assert_array_equal(sampler.values, lifted.evaluate(params))
    # and back (undo)
    sampler.update(flat, range(5))
    np.testing.assert_array_equal(sampler.values, flat.evaluate(params))
    assert sampler.matches(flat)
