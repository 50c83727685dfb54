"""The examples added show what their descriptions say (checked against the seeds'
formulas, not against stored numbers)."""
from __future__ import annotations

import numpy as np
import pytest

from core.analysis.differential import curvature
from core.design import seed_examples as se
from core.design.examples import EXAMPLES
from core.geometry.bezier import bezier_curve


def curves(design):  # type: ignore[no-untyped-def]
    return {o.name: o.curve for o in design.objects}


def test_every_new_example_is_registered() -> None:
    for name, build in se.SEED_EXAMPLES.items():
        assert EXAMPLES[name] is build


def test_twisted_cubic_is_exact() -> None:
    curve = curves(se.twisted_cubic())["twisted cubic (2u, 2u^2, 2u^3)"]
    s = np.linspace(0, 1, 101)
    u = 2 * s - 1                                      # the Bezier's [0, 1] is the seed's [-1, 1]
    np.testing.assert_allclose(curve.evaluate(s), np.column_stack([2 * u, 2 * u**2, 2 * u**3]), atol=1e-13)
    assert curve.control_points.shape == (4, 3)


def test_cubic_through_four_points_interpolates_at_thirds() -> None:
    design = se.cubic_through_four_points()
    data = design.objects[0].curve.control_points
    curve = design.objects[1].curve
    np.testing.assert_allclose(curve.evaluate([0, 1 / 3, 2 / 3, 1]), data, atol=1e-13)


def test_de_casteljau_example_is_a_single_cubic_bezier() -> None:
    curve = se.de_casteljau_three_quarters().objects[0].curve
    assert curve.knots.tolist() == [0, 0, 0, 0, 1, 1, 1, 1]
    np.testing.assert_allclose(curve.evaluate([0.75]), bezier_curve(curve.control_points, [0.75]), atol=1e-13)


def test_joined_segments_have_the_stated_continuity() -> None:
    by_k = [o.curve for o in se.joined_bezier_segments().objects]
    eps = 1e-9
    for k, curve in enumerate(by_k):
        for joint in (1 / 3, 2 / 3):
            left, right = curve.derivatives([joint - eps], 3), curve.derivatives([joint], 3)
            for order in range(3):
                jump = np.linalg.norm(left[order] - right[order])
                if order <= k:
                    assert jump < 1e-6 * (1 + np.linalg.norm(right[order])), (k, joint, order)
                else:
                    assert jump > 1e-3, (k, joint, order)


def test_classic_cubics_pass_through_their_points() -> None:
    c = curves(se.classic_cubics())
    natural, hermite, catmull = c["natural cubic"], c["Hermite"], c["Catmull-Rom"]
    for curve, shift in ((natural, 0), (hermite, -4), (catmull, -8)):
        dist = [np.min(np.linalg.norm(curve.evaluate(np.linspace(0, 1, 20001)) - q, axis=1))
                for q in se.WAVE + [0, shift, 0]]
        assert max(dist) < 1e-3
    np.testing.assert_allclose(natural.derivatives([0, 1], 2)[2], 0, atol=1e-9)   # natural ends


def test_polynomial_wiggles_more_than_the_spline() -> None:
    design = se.polynomial_wiggle()
    poly, spline = design.objects[0].curve, design.objects[1].curve
    assert poly.degree == 6 and poly.control_points.shape[0] == 7          # one polynomial piece
    u = np.linspace(0, 1, 4001)
    overshoot = [max(c.evaluate(u)[:, 1].max() - 2, -c.evaluate(u)[:, 1].min()) for c in (poly, spline)]
    assert overshoot[0] > 2 * overshoot[1]                   # "far less": at most half


def test_weights_below_one_push_the_curve_away() -> None:
    objects = se.weights_below_one().objects
    middle = objects[0].curve.control_points[3]
    distances = [np.min(np.linalg.norm(o.curve.evaluate(np.linspace(0, 1, 2001)) - middle, axis=1))
                 for o in objects]
    assert distances[0] < distances[1] < distances[2]


def test_rational_cubic_bezier_differs_from_the_polynomial() -> None:
    plain, rational = (o.curve for o in se.rational_cubic_bezier().objects)
    u = np.linspace(0, 1, 11)
    w = rational.weights
    np.testing.assert_allclose(rational.evaluate(u), bezier_curve(rational.control_points, u, w), atol=1e-13)
    assert np.abs(rational.evaluate(u) - plain.evaluate(u)).max() > 0.3


def test_surfaces_have_the_stated_degrees_and_modes() -> None:
    s13 = se.surface_degree_one_by_three().objects[0].surface
    assert s13.degree == (1, 3)
    tube = se.surface_clamped_closed().objects[0].surface
    assert tuple(d.mode for d in tube.directions) == ("clamped", "closed")
    a, b = tube.directions[1].domain
    u = np.linspace(0, 1, 7)
    np.testing.assert_allclose(tube.evaluate(u, [a])[:, 0], tube.evaluate(u, [b])[:, 0], atol=1e-12)


@pytest.mark.parametrize("name", sorted(se.SEED_EXAMPLES))
def test_curves_are_drawable(name: str) -> None:
    for obj in se.SEED_EXAMPLES[name]().objects:
        if obj.kind == "curve" and obj.curve.degree >= 2:
            assert np.all(np.isfinite(curvature(obj.curve, np.linspace(*obj.curve.domain, 50))))


def test_local_modification_changes_only_the_support_rectangle() -> None:
    before, after = (o.surface for o in se.local_modification().objects)
    U, V = before.knots
    u, v = np.linspace(0, 1, 81), np.linspace(0, 1, 61)
    diff = np.linalg.norm(after.evaluate(u, v) - before.evaluate(u, v), axis=2)
    inside = ((u >= U[3]) & (u < U[7]))[:, None] & ((v >= V[2]) & (v < V[6]))[None, :]
    open_inside = ((u > U[3]) & (u < U[7]))[:, None] & ((v > V[2]) & (v < V[6]))[None, :]
    assert np.all(diff[~inside] < 1e-12) and np.all(diff[open_inside] > 1e-12)
    assert inside.mean() < 0.4                                   # local: well under half the surface


def test_local_control_changes_only_four_segments() -> None:
    base, *moved = (o.curve for o in se.local_control().objects)
    t = base.knots
    u = np.linspace(*base.domain, 901)
    inside = (u > t[4]) & (u < t[8])
    for curve in moved:
        diff = np.linalg.norm(curve.evaluate(u) - base.evaluate(u), axis=1)
        assert np.all(diff[~inside] < 1e-12) and np.all(diff[inside] > 1e-9)


def test_basis_row_example_keeps_the_u_factor_along_its_row() -> None:
    from core.geometry.surface_basis import surface_point_basis

    design = se.basis_2d_row()
    surface = design.objects[0].surface
    nv = surface.control_net.shape[1]
    assert f"p{se.BASIS_ROW},0 .. p{se.BASIS_ROW},{nv - 1}" in design.description
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, 31), np.linspace(v0, v1, 37)
    functions = [surface_point_basis(surface, (se.BASIS_ROW, j), u, v) for j in range(nv)]
    u_factors = []
    for value in functions:                     # each is rank one: N_i(u) times N_j(v)
        singular = np.linalg.svd(value, compute_uv=False)
        assert singular[1] < 1e-12 * singular[0]
        column = value[:, np.argmax(value.max(axis=0))]
        u_factors.append(column / column.max())
    for factor in u_factors[1:]:                 # the same N_2,3(u) for every point of the row
        np.testing.assert_allclose(factor, u_factors[0], atol=1e-12)
    peaks = [np.unravel_index(np.argmax(value), value.shape)[1] for value in functions]
    assert peaks == sorted(peaks) and len(set(peaks)) == nv       # N_j,3(v) moves across v
