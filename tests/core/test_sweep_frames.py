"""Sweeps along rails with non-uniform knots (every interpolated curve): the rotation-minimizing
frame is marched on the rail's samples merged with the section parameters, and two of those can
be an ulp apart (a knot and the sample beside it), a zero step that divided by zero (NaN points)."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, sweep
from core.construct.fitting import interpolate
from core.construct.surfaces_sweep import frames


@pytest.mark.parametrize("seed", range(12))
def test_sweep_along_interpolated_rails(seed: int) -> None:
    rng = np.random.default_rng(seed)
    data = np.cumsum(rng.uniform(0.2, 1.0, (7, 3)), axis=0)        # a rail without cusps
    rail = interpolate(data, 3)
    profile = BSplineCurve([[0.1, 0, 0], [0, 0.1, 0], [-0.1, 0, 0]], 2)
    surface, error = sweep(profile, rail, tolerance=1e-3)
    assert np.all(np.isfinite(surface.control_net)) and error <= 1e-3


def test_frames_survive_parameters_an_ulp_apart() -> None:
    rail = interpolate(np.array([[0, 0, 0], [1, 0.2, 0], [2, 0, 0.3], [3, 1, 0]], float), 3)
    knot = float(rail.knots[4])
    t = np.array([rail.domain[0], knot, np.nextafter(knot, 2.0), rail.domain[1]])
    f = frames(rail, t, "rotation_minimizing")
    assert np.all(np.isfinite(f))
    np.testing.assert_allclose(np.einsum("mij,mkj->mik", f, f), np.broadcast_to(np.eye(3), f.shape), atol=1e-12)
