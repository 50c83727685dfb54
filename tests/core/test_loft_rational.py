"""A loft of rational sections: interpolating homogeneous points across the sections can make a
weight negative (middle weights 3, 0.3, 3 give -2.4). That is refused before anything is built,
with a WeightError naming the sections and the degree (it was a WeightError about net index
``weights[1][1]``, raised from inside the surface's constructor); degree 1 across keeps every
weight positive and is built. Reference: the loft interpolates its sections, ``S(u, v_k) =
C_k(u)``, to ``8 (p + q + 2) eps`` of their size (a few roundings per basis term) times the
weight ratio (5 / 0.2 = 25 in the random sections: a rational point's rounding grows with it), and
whether a lofted weight is positive is checked on the interpolated homogeneous net itself.
"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve
from core.construct import loft
from core.errors import SplineError, WeightError

EPS = np.finfo(float).eps


def sections(middle: tuple[float, ...]) -> list[BSplineCurve]:
    return [BSplineCurve([[0, 0, z], [1, 1, z], [2, 0, z]], 2, weights=[1, w, 1]) for z, w in enumerate(middle)]


def test_the_reported_loft_is_refused_naming_the_sections() -> None:
    with pytest.raises(WeightError, match=r"sections 0\.\.2.*degree 2.*degree=1") as caught:
        loft(sections((3, 0.3, 3)))
    assert "weights[" not in str(caught.value)


def test_degree_one_across_keeps_the_weights_positive_and_interpolates() -> None:
    curves = sections((3, 0.3, 3))
    surface, v = loft(curves, degree=1, with_parameters=True)
    assert surface.weights.min() > 0
    u = np.linspace(0, 1, 21)
    for k, c in enumerate(curves):
        np.testing.assert_allclose(surface.evaluate(u, [v[k]])[:, 0], c.evaluate(u), rtol=0, atol=8 * 5 * EPS * 2)


def test_random_rational_lofts_build_or_refuse_with_a_weight_error() -> None:
    rng = np.random.default_rng(36)
    built = refused = 0
    for _ in range(40):
        count = int(rng.integers(3, 6))
        curves = [BSplineCurve(rng.uniform(-1, 1, (4, 3)) + [0, 0, z], 2, weights=rng.uniform(0.2, 5, 4))
                  for z in range(count)]
        try:
            surface, v = loft(curves, with_parameters=True)
        except WeightError as error:
            assert "sections" in str(error)
            refused += 1
            continue
        except SplineError as error:   # pragma: no cover - any other refusal is a bug here
            raise AssertionError(f"unexpected refusal: {error}") from error
        built += 1
        assert surface.weights.min() > 0
        u = np.linspace(0, 1, 11)
        for k, c in enumerate(curves):
            size = np.abs(c.control_points).max()
            np.testing.assert_allclose(surface.evaluate(u, [v[k]])[:, 0], c.evaluate(u), rtol=0,
                                       atol=8 * (2 + surface.degree[1] + 2) * EPS * size * 25)
    assert built and refused
