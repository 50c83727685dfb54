"""Bad calls of the core API raise a specific SplineError subclass (never IndexError, TypeError,
plain ValueError or a silently wrong result), and empty parameter arrays give empty results."""
from __future__ import annotations

from typing import Any, Callable

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core import BSplineCurve, BSplineSurface, SplineError, basis_functions
from core.errors import (
    ControlPointError,
    DegreeError,
    DerivativeOrderError,
    KnotCountError,
    KnotOrderError,
    KnotValueError,
    ModeError,
    ParameterError,
    PointIndexError,
    WeightError,
)

CURVE = BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0], [5, 1, 1]], 3)
NURBS = BSplineCurve([[0, 0], [1, 2], [3, 2], [4, 0]], 3, weights=[1, 2, 1, 1])
SURFACE = BSplineSurface(np.random.default_rng(0).normal(size=(4, 5, 3)), 3)
RATIONAL = BSplineSurface(np.random.default_rng(1).normal(size=(4, 5, 3)), (2, 3),
                          weights=np.random.default_rng(2).uniform(0.5, 2, (4, 5)))
NET = np.zeros((4, 4, 3))

BAD_CALLS: list[tuple[str, Callable[[], Any], type[SplineError]]] = [
    ("curve.with_point(99)", lambda: CURVE.with_point(99, [0, 0, 0]), PointIndexError),
    ("curve.with_point(-99)", lambda: CURVE.with_point(-99, [0, 0, 0]), PointIndexError),
    ("curve.with_point(1.5)", lambda: CURVE.with_point(1.5, [0, 0, 0]), PointIndexError),
    ("curve.with_point(2, 2-D)", lambda: CURVE.with_point(2, [0, 0]), ControlPointError),
    ("curve.with_point(2, text)", lambda: CURVE.with_point(2, "a"), ControlPointError),
    ("surface.with_point((9, 9))", lambda: SURFACE.with_point((9, 9), [0, 0, 0]), PointIndexError),
    ("surface.with_point(0)", lambda: SURFACE.with_point(0, [0, 0, 0]), PointIndexError),
    ("basis_functions short knots", lambda: basis_functions([0, 1], 3, [0.5]), KnotCountError),
    ("basis_functions no knots", lambda: basis_functions([], 1, [0.5]), KnotCountError),
    ("basis_functions decreasing", lambda: basis_functions([0, 0, 1, 0.5, 1, 1], 1, [0.5]), KnotOrderError),
    ("basis_functions NaN knot", lambda: basis_functions([0, 0, np.nan, 1, 1], 1, [0.5]), KnotValueError),
    ("basis_functions derivative 1.5", lambda: basis_functions([0, 0, 1, 1], 1, [0.5], 1.5), DerivativeOrderError),
    ("basis_functions derivative -1", lambda: basis_functions([0, 0, 1, 1], 1, [0.5], -1), DerivativeOrderError),
    ("curve.derivatives(u, -1)", lambda: CURVE.derivatives([0.5], -1), DerivativeOrderError),
    ("curve.derivatives(u, 1.5)", lambda: CURVE.derivatives([0.5], 1.5), DerivativeOrderError),
    ("surface.derivatives(u, v, True)", lambda: SURFACE.derivatives([0.5], [0.5], True), DerivativeOrderError),
    ("surface degree triple", lambda: BSplineSurface(NET, (1, 2, 3)), DegreeError),
    ("surface mode triple", lambda: BSplineSurface(NET, 2, mode=("open",) * 3), ModeError),
    ("surface knots single", lambda: BSplineSurface(NET, 1, knots=([0, 0, 1, 1, 1],)), KnotValueError),
    ("evaluate text", lambda: CURVE.evaluate(["a"]), ParameterError),
    ("evaluate complex", lambda: CURVE.evaluate([0.5 + 1j]), ParameterError),
    ("evaluate huge integer", lambda: CURVE.evaluate([10**400]), ParameterError),
    ("curve mode array", lambda: BSplineCurve(NET[0], 1, mode=np.array(["open", "closed"])), ModeError),
    ("complex points", lambda: BSplineCurve(NET[0] + 1j, 1), ControlPointError),
    ("complex weights", lambda: BSplineCurve(NET[0], 1, weights=np.ones(4) + 1j), WeightError),
    ("complex knots", lambda: BSplineCurve(NET[0], 1, knots=np.array([0, 0, .3, .6, 1, 1]) + 0j), KnotValueError),
    ("complex net", lambda: BSplineSurface(NET + 0j, 1), ControlPointError),
    ("huge integer point", lambda: BSplineCurve([[10**400, 0], [1, 1], [2, 2]], 1), ControlPointError),
    ("ragged new points", lambda: CURVE.with_control_points([[0, 0], [1]]), ControlPointError),
    ("ragged new net", lambda: SURFACE.with_control_net([[0, 0], [1]]), ControlPointError),
]


@pytest.mark.parametrize(("call", "error"), [c[1:] for c in BAD_CALLS], ids=[c[0] for c in BAD_CALLS])
def test_bad_call_raises_its_spline_error(call: Callable[[], Any], error: type[SplineError]) -> None:
    with pytest.raises(error) as info:
        call()
    assert type(info.value) is error and ":" in str(info.value)


def test_surface_mode_array_is_a_pair_like_a_tuple() -> None:
    s = BSplineSurface(NET, 1, mode=np.array(["open", "closed"]))
    assert s.mode == ("open", "closed")


@pytest.mark.parametrize(("name", "call", "shape"), [
    ("curve.evaluate", lambda: CURVE.evaluate([]), (0, 3)),
    ("nurbs.evaluate", lambda: NURBS.evaluate([]), (0, 2)),
    ("curve.derivatives", lambda: CURVE.derivatives([], 2), (3, 0, 3)),
    ("nurbs.derivatives", lambda: NURBS.derivatives([], 2), (3, 0, 2)),
    ("surface.evaluate empty u", lambda: SURFACE.evaluate([], [0.5]), (0, 1, 3)),
    ("surface.evaluate empty v", lambda: SURFACE.evaluate([0.5], []), (1, 0, 3)),
    ("rational.evaluate empty", lambda: RATIONAL.evaluate([], []), (0, 0, 3)),
    ("surface.derivatives", lambda: SURFACE.derivatives([], [0.5], 2), (3, 3, 0, 1, 3)),
    ("rational.derivatives", lambda: RATIONAL.derivatives([0.2], [], 1), (2, 2, 1, 0, 3)),
    ("surface.normals", lambda: SURFACE.normals([], [0.5]), (0, 1, 3)),
    ("basis_functions", lambda: basis_functions([0, 0, 1, 1], 1, []).shape, (0, 2)),
    ("basis_functions derivative", lambda: basis_functions([0, 0, 1, 1], 1, [], 1).shape, (0, 2)),
], ids=lambda x: x if isinstance(x, str) else "")
def test_empty_parameters_give_empty_results(name: str, call: Callable[[], Any], shape: tuple[int, ...]) -> None:
    result = call()
    assert (result if isinstance(result, tuple) else result.shape) == shape


def test_basis_functions_still_match_scipy_after_validation() -> None:
    knots = [0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5]
    u = np.linspace(0, 5, 41)[:-1]
    ours = basis_functions(knots, 2, u).toarray()
    reference = BSpline.design_matrix(u, np.asarray(knots, float), 2).toarray()
    np.testing.assert_allclose(ours, reference, atol=1e-14)
