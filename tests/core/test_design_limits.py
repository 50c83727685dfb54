"""The representable range: every object inside it draws (points, first and second derivatives,
surface normals finite), and the bounds themselves are where the loader draws the line."""
from __future__ import annotations

import json
import warnings

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface
from core.design.io import DesignFileError, loads
from core.design.limits import MAX_COORDINATE, MAX_KNOT, MIN_DOMAIN, MIN_SPAN_RATIO, object_limit_errors
from core.design.model import CurveObject, SurfaceObject


def edge_knots(rng: np.random.Generator, n: int, p: int) -> np.ndarray:
    """Knots with a domain length from MIN_DOMAIN to 2 MAX_KNOT, often a span at the ratio bound."""
    length = 10 ** rng.uniform(np.log10(MIN_DOMAIN), np.log10(2 * MAX_KNOT))
    inner = np.sort(rng.random(n - p - 1))
    if inner.size and rng.random() < 0.5:
        inner[0] = MIN_SPAN_RATIO
    t = np.concatenate([np.zeros(p + 1), inner, np.ones(p + 1)])
    return np.clip(t * length - (MAX_KNOT if length > MAX_KNOT else 0.0), -MAX_KNOT, MAX_KNOT)


def finite(values: np.ndarray) -> bool:
    with warnings.catch_warnings():
        warnings.simplefilter("error")                       # an overflow on the way fails too
        return bool(np.isfinite(values).all())


@pytest.mark.parametrize("seed", range(30))
def test_curves_inside_the_range_draw(seed: int) -> None:
    rng = np.random.default_rng(seed)
    for _ in range(10):
        p = int(rng.integers(1, 11))
        n = p + 1 + int(rng.integers(0, 6))
        points = rng.uniform(-1, 1, (n, 3)) * 10 ** rng.uniform(0, np.log10(MAX_COORDINATE))
        weights = 10 ** rng.uniform(-100, 88) * 10 ** rng.uniform(0, 12, n)
        curve = BSplineCurve(points, p, knots=edge_knots(rng, n, p), weights=weights)
        if object_limit_errors(CurveObject("c", curve), "c"):
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            values = curve.derivatives(np.linspace(*curve.domain, 33), 2)
        assert finite(values), (p, curve.knots)


@pytest.mark.parametrize("seed", range(10))
def test_surfaces_inside_the_range_draw(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    p, q = (int(x) for x in rng.integers(1, 6, 2))
    nu, nv = p + 1 + int(rng.integers(0, 4)), q + 1 + int(rng.integers(0, 4))
    net = rng.normal(size=(nu, nv, 3)) * 10 ** rng.uniform(0, np.log10(MAX_COORDINATE) - 1)
    surface = BSplineSurface(net, (p, q), knots=(edge_knots(rng, nu, p), edge_knots(rng, nv, q)),
                             weights=10 ** rng.uniform(-6, 6, (nu, nv)))
    assert not object_limit_errors(SurfaceObject("s", surface), "s")
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, 6), np.linspace(v0, v1, 6)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        values = [surface.evaluate(u, v), surface.normals(u, v), surface.derivatives(u[:3], v[:3], 2)]
    assert all(finite(x) for x in values)


def _curve_file(**fields: object) -> str:
    obj = {"type": "curve", "name": "c", "degree": 1, "mode": "clamped", "control_points": [[0, 0], [1, 1], [2, 0]]}
    obj.update(fields)
    return json.dumps({"format": "knotwork-design", "version": 2, "objects": [obj]})


@pytest.mark.parametrize(("fields", "accepted"), [
    (dict(control_points=[[0, 0], [MAX_COORDINATE, 1], [2, 0]]), True),
    (dict(control_points=[[0, 0], [1.01 * MAX_COORDINATE, 1], [2, 0]]), False),
    (dict(knots=[0, 0, MIN_SPAN_RATIO, 1, 1]), True),
    (dict(knots=[0, 0, 0.99 * MIN_SPAN_RATIO, 1, 1]), False),
    (dict(knots=[0, 0, MIN_DOMAIN / 2, MIN_DOMAIN, MIN_DOMAIN]), True),
    (dict(knots=[0, 0, MIN_DOMAIN / 4, MIN_DOMAIN / 2, MIN_DOMAIN / 2]), False),
    (dict(knots=[0, 0, 1, MAX_KNOT, MAX_KNOT]), False),                       # span 1 < 1e-12 of 1e15
    (dict(knots=[-MAX_KNOT, -MAX_KNOT, 0, MAX_KNOT, MAX_KNOT]), True),
    (dict(knots=[0, 0, 1, 2, 1.01 * MAX_KNOT]), False),
    (dict(weights=[1, 1e12, 1]), True),
    (dict(weights=[1, 1.01e12, 1]), False),
])
def test_the_bounds_are_where_files_are_refused(fields: dict[str, object], accepted: bool) -> None:
    try:
        loads(_curve_file(**fields))
        loaded = True
    except DesignFileError as exc:
        loaded = False
        assert "representable range" in exc.errors[0], exc.errors
    assert loaded == accepted
