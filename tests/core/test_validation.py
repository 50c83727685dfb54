"""Every validation rule: the specific error kind, and a message naming the field and rule."""
from __future__ import annotations

import numpy as np
import pytest

from core import (
    BSplineCurve,
    BSplineSurface,
    ControlPointError,
    DegreeError,
    EmptyDomainError,
    KnotCountError,
    KnotMultiplicityError,
    KnotOrderError,
    KnotPeriodicityError,
    KnotValueError,
    ModeError,
    ParameterError,
    PointCountError,
    SplineError,
    WeightError,
    basis_functions,
)

PTS = np.array([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], float)


@pytest.mark.parametrize(("kwargs", "error", "words"), [
    (dict(degree=0), DegreeError, ["degree", "1 to 10"]),
    (dict(degree=11), DegreeError, ["degree", "1 to 10"]),
    (dict(degree=2.5), DegreeError, ["degree", "integer"]),
    (dict(degree="3"), DegreeError, ["degree"]),
    (dict(mode="periodic"), ModeError, ["mode", "clamped"]),
    (dict(control_points=[[0, 0, 0, 0]] * 5), ControlPointError, ["control_points", "shape"]),
    (dict(control_points=[[0, 0], [1, np.nan], [2, 0], [3, 1]]), ControlPointError,
     ["control_points[1]", "finite"]),
    (dict(control_points=[["a", 0]] * 4), ControlPointError, ["control_points", "numbers"]),
    (dict(control_points=PTS[:3]), PointCountError, ["control_points", "at least 4"]),
    (dict(weights=[1, 1, -1.0, 1, 1]), WeightError, ["weights[2]", "> 0", "-1.0"]),
    (dict(weights=[1, 1, 0, 1, 1]), WeightError, ["weights[2]", "> 0"]),
    (dict(weights=[1, 1, np.inf, 1, 1]), WeightError, ["weights[2]", "finite"]),
    (dict(weights=[1, 1, 1]), WeightError, ["weights", "shape"]),
    (dict(knots=[0, 0, 0, 0, 0.5, 1, 1, 1]), KnotCountError, ["knots", "9 entries", "got 8"]),
    (dict(knots=[0, 0, 0, 0, 0.6, 0.4, 1, 1, 1]), KnotOrderError, ["knots[5]", "non-decreasing"]),
    (dict(knots=[0, 0, 0, 0, np.nan, 1, 1, 1, 1]), KnotValueError, ["knots[4]", "finite"]),
    (dict(knots=[[0, 1]]), KnotValueError, ["knots", "flat"]),
    (dict(knots=[0, 0, 0, 0, 0, 1, 1, 1, 1]), KnotMultiplicityError, ["knots", "multiplicity 5"]),
    (dict(knots=[1, 1, 1, 1, 1, 1, 1, 1, 1]), EmptyDomainError, ["knots", "domain", "empty"]),
])
def test_curve_rules(kwargs: dict, error: type, words: list[str]) -> None:
    args = dict(control_points=PTS, degree=3)
    args.update(kwargs)
    with pytest.raises(error) as info:
        BSplineCurve(**args)
    assert isinstance(info.value, SplineError)
    for word in words:
        assert word in str(info.value)


def test_interior_multiplicity_p_plus_1_explains_the_break() -> None:
    with pytest.raises(KnotMultiplicityError) as info:
        BSplineCurve(np.zeros((8, 2)), 2, knots=[0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1, 1][:11])
    assert "interior knot 0.5" in str(info.value)
    assert "discontinuous" in str(info.value)


def test_closed_knots_must_be_periodic() -> None:
    good = BSplineCurve(PTS, 2, mode="closed")
    bad = good.knots.copy()
    bad[1] += 0.01
    with pytest.raises(KnotPeriodicityError) as info:
        BSplineCurve(PTS, 2, mode="closed", knots=bad)
    assert "knots" in str(info.value) and "seam" in str(info.value)


def test_parameters_outside_the_domain_are_refused_with_the_domain() -> None:
    c = BSplineCurve(PTS, 3)
    with pytest.raises(ParameterError) as info:
        c.evaluate([0.5, 1.5])
    assert "params[1]" in str(info.value) and "[0.0, 1.0]" in str(info.value)
    with pytest.raises(ParameterError):
        c.evaluate([np.nan])
    with pytest.raises(ParameterError):
        basis_functions(c.knots, 3, [-0.1])
    # rounding noise from linspace at the ends is accepted
    assert c.evaluate([1.0 + 1e-16]).shape == (1, 2)


def test_surface_rules_name_the_direction() -> None:
    net = np.random.default_rng(0).random((4, 5, 3))
    with pytest.raises(DegreeError) as info:
        BSplineSurface(net, (3, 11))
    assert "degree[v]" in str(info.value)
    with pytest.raises(PointCountError) as info:
        BSplineSurface(net, (4, 2))
    assert "u direction" in str(info.value)
    with pytest.raises(ModeError) as info:
        BSplineSurface(net, 2, mode=("clamped", "loop"))
    assert "mode[v]" in str(info.value)
    with pytest.raises(KnotCountError) as info:
        BSplineSurface(net, 2, knots=(None, [0, 1]))
    assert "knots[v]" in str(info.value)
    with pytest.raises(WeightError) as info:
        BSplineSurface(net, 2, weights=np.ones((4, 4)))
    assert "weights" in str(info.value)
    bad = np.ones((4, 5))
    bad[1, 2] = -2
    with pytest.raises(WeightError) as info:
        BSplineSurface(net, 2, weights=bad)
    assert "weights[1][2]" in str(info.value)
    with pytest.raises(ControlPointError):
        BSplineSurface(net[..., :2], 2)
    with pytest.raises(ParameterError) as info:
        BSplineSurface(net, 2).evaluate([0.5], [2.0])
    assert "v[0]" in str(info.value)
