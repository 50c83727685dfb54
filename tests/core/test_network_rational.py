"""Coons and Gordon surfaces with rational (NURBS) curves (core.construct.surfaces_network,
network_weights; The NURBS Book section 10.5 in homogeneous space): four circular arcs bound
a Coons patch that reproduces each of them at every parameter (1e-12); two arcs and two lines
give the cylinder itself (every point at the radius, 1e-12); a Gordon network of arcs and lines
reproduces every curve and is that cylinder too. A curve whose weights are all scaled is the
same curve and gives the same patch; the same arc REPARAMETERISED (end weights 1 and c^2) breaks
the corner-weight rule and is refused, naming the curves; so is a network whose weights cannot
be made to agree at a crossing.

(OpenCASCADE is no oracle here: GeomFill_BSplineCurves' Coons style refuses rational curves
("invalid filling style") and blends with other functions than the bilinear Coons patch even
for polynomial curves, 0.06 apart on a unit-size patch, so only exact invariants are used.)"""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, CurveNetworkError, coons, gordon

W = np.sqrt(0.5)
S = np.linspace(0, 1, 41)


def arc(p0: list[float], p1: list[float], bulge: list[float], c: float = 1.0) -> BSplineCurve:
    """The 90-degree circular arc from p0 to p1 bulging along ``bulge`` (perpendicular to the
    chord; a rational quadratic Bézier, P&T section 7.3: weights 1, cos 45°, 1); ``c`` != 1
    reparameterises it (weights 1, c w, c^2: the same arc, P&T section 6.4's linear fractional
    change of parameter)."""
    a, b, d = (np.asarray(x, float) for x in (p0, p1, bulge))
    corner = 0.5 * (a + b) + d / np.linalg.norm(d) * 0.5 * np.linalg.norm(b - a)
    return BSplineCurve(np.array([a, corner, b]), 2, weights=[1.0, c * W, c * c])


def dome() -> tuple[BSplineCurve, BSplineCurve, BSplineCurve, BSplineCurve]:
    return (arc([0, 0, 0], [2, 0, 0], [0, 0.3, 1]), arc([0, 2, 0], [2, 2, 0], [0, -0.3, 1]),
            arc([0, 0, 0], [0, 2, 0], [0.2, 0, 1]), arc([2, 0, 0], [2, 2, 0], [-0.2, 0, 1]))


def boundaries(surface) -> list[np.ndarray]:  # type: ignore[no-untyped-def]
    return [surface.evaluate(S, [0])[:, 0], surface.evaluate(S, [1])[:, 0],
            surface.evaluate([0], S)[0], surface.evaluate([1], S)[0]]


def test_four_arcs_bound_a_coons_patch_that_reproduces_each_exactly() -> None:
    curves = dome()
    s = coons(*curves)
    assert s.is_rational and np.all(s.weights > 0)
    for got, curve in zip(boundaries(s), curves):
        np.testing.assert_allclose(got, curve.evaluate(S), rtol=0, atol=1e-12)
        a, corner, b = curve.control_points
        centre = a + b - corner                                              # the 90-degree arc's centre
        np.testing.assert_allclose(np.linalg.norm(got - centre, axis=1), np.sqrt(2), atol=1e-12)  # a circle still
    c0, c1, d0, d1 = curves
    same = coons(c0.with_weights(3 * c0.weights), c1, d0.with_weights(0.2 * d0.weights), d1)
    np.testing.assert_allclose(same.evaluate(S, S), s.evaluate(S, S), rtol=0, atol=1e-12)


def test_two_arcs_and_two_lines_make_the_cylinder_itself() -> None:
    """c0, c1: the quarter circle of radius 1.5 about the z axis at z = 0 and z = 2; d0, d1 the
    lines between their ends. The patch is the cylinder: every point at radius 1.5."""
    r = 1.5
    c0, c1 = (arc([r, 0, z], [0, r, z], [1, 1, 0]) for z in (0.0, 2.0))
    d0 = BSplineCurve([[r, 0, 0], [r, 0, 2]], 1)
    d1 = BSplineCurve([[0, r, 0], [0, r, 2]], 1)
    s = coons(c0, c1, d0, d1)
    pts = s.evaluate(S, S)
    np.testing.assert_allclose(np.hypot(pts[..., 0], pts[..., 1]), r, rtol=0, atol=1e-12)
    np.testing.assert_allclose(pts[:, :, 2], np.broadcast_to(2 * S[None, :], pts.shape[:2]), atol=1e-12)
    g = gordon([c0, arc([r, 0, 0.7], [0, r, 0.7], [1, 1, 0]), c1],
               [d0, BSplineCurve([[r * W, r * W, 0], [r * W, r * W, 2]], 1), d1])
    gp = g.evaluate(S, S)
    np.testing.assert_allclose(np.hypot(gp[..., 0], gp[..., 1]), r, rtol=0, atol=1e-12)
    np.testing.assert_allclose(g.evaluate(S, [0])[:, 0], c0.evaluate(S), atol=1e-12)
    np.testing.assert_allclose(g.evaluate([0], S)[0], d0.evaluate(S), atol=1e-12)


def test_a_gordon_network_of_arcs_reproduces_every_curve() -> None:
    curves = dome()
    g = gordon([curves[0], curves[1]], [curves[2], curves[3]])
    for got, curve in zip(boundaries(g), curves):
        np.testing.assert_allclose(got, curve.evaluate(S), rtol=0, atol=1e-12)
    np.testing.assert_allclose(g.evaluate(S, S), coons(*curves).evaluate(S, S), atol=1e-12)  # 2 x 2: Coons


def test_a_reparameterised_arc_breaks_the_corner_weight_rule_and_is_refused() -> None:
    c0, c1, d0, d1 = dome()
    moved = arc([0, 2, 0], [2, 2, 0], [0, -0.3, 1], c=1.7)
    a, corner, b = moved.control_points
    np.testing.assert_allclose(np.linalg.norm(moved.evaluate(S) - (a + b - corner), axis=1), np.sqrt(2),
                               atol=1e-12)                                   # the same arc, other parameters
    with pytest.raises(CurveNetworkError, match=r"c1 and d1: .*corner weights.*ratio 2\.89"):
        coons(c0, moved, d0, d1)
    with pytest.raises(CurveNetworkError, match=r"u_curves\[1\] and v_curves\[\d\].*crossing"):
        gordon([c0, moved], [d0, d1])
