"""Core at the edges, each a reproduction with an independent reference (scipy, exact arithmetic
or the unperturbed object)."""
from __future__ import annotations

import warnings
from fractions import Fraction

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.interpolate import make_lsq_spline
from scipy.optimize import minimize_scalar

from core.analysis.arclength import arc_length, parameter_at_length
from core.analysis.differential import curvature, frenet_frame, surface_curvatures, torsion
from core.construct.fitting import approximate, data_parameters, interpolate
from core.errors import ControlPointError
from core.geometry.basis import basis_functions
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.ops import KnotRemovalError, insert_knot, reduce_degree, remove_knot
from tests.tolerances import dot_bound


def _wavy_net() -> np.ndarray:
    net = np.zeros((6, 6, 3))
    g = np.linspace(0, 1, 6)
    net[..., 0], net[..., 1] = g[:, None], g[None, :]
    net[..., 2] = 0.1 * np.sin(5 * net[..., 0]) * np.cos(3 * net[..., 1])
    return net


def test_one_far_control_point_leaves_the_other_normals_as_they_were() -> None:
    """A coordinate of 1e16 (inside the file limit) once made every normal NaN: the test of a
    vanishing partial compared against the whole net's diameter. Away from that point's support
    the surface is unchanged, so its normals must be exactly the unperturbed ones."""
    net = _wavy_net()
    far = net.copy()
    far[5, 5, 2] = 1e16
    u = np.linspace(0, 1, 13)
    reference = BSplineSurface(net, (3, 3)).normals(u, u)
    normals = BSplineSurface(far, (3, 3)).normals(u, u)
    outside = (u[:, None] < 2 / 3) | (u[None, :] < 2 / 3)   # P[5][5] supports only the last span pair
    np.testing.assert_array_equal(normals[outside], reference[outside])
    inside = normals[~outside]
    known = np.isfinite(inside).all(axis=1)
    np.testing.assert_allclose(np.linalg.norm(inside[known], axis=1), 1.0, atol=1e-12)


# ---------------------------------------------------------------------------- least squares by QR
def exact_sum_of_squares(matrix: np.ndarray, data: np.ndarray) -> Fraction:
    """``min |N x - q|^2`` for the float matrix ``N`` and data ``q``, in exact rational
    arithmetic (the normal equations solved by exact Gauss-Jordan: no rounding at all)."""
    rows = [[Fraction(float(v)) for v in row] for row in matrix]
    n = matrix.shape[1]
    total = Fraction(0)
    for column in data.T:
        b = [Fraction(float(v)) for v in column]
        nz = [[i for i in range(n) if row[i]] for row in rows]
        m = [[Fraction(0)] * n for _ in range(n)]
        r = [Fraction(0)] * n
        for row, idx, bk in zip(rows, nz, b):
            for i in idx:
                r[i] += row[i] * bk
                for j in idx:
                    m[i][j] += row[i] * row[j]
        for i in range(n):
            for k in range(n):
                if k != i and m[k][i]:
                    f = m[k][i] / m[i][i]
                    m[k] = [a - f * c for a, c in zip(m[k], m[i])]
                    r[k] -= f * r[i]
        x = [r[i] / m[i][i] for i in range(n)]
        for row, idx, bk in zip(rows, nz, b):
            e = sum((row[i] * x[i] for i in idx), Fraction(0)) - bk
            total += e * e
    return total


def residual_rounding(matrix: np.ndarray, points: np.ndarray, data: np.ndarray) -> float:
    """A bound on how far ``sum((N P - q)^2)`` evaluated in floating point can be from its value in
    exact arithmetic at the same ``P``: each residual has at most ``k = p + 2`` terms, so its rounding
    is at most ``gamma_k (|N| |P| + |q|)`` (Higham, Accuracy and Stability, 3.5), and the sum of
    squares moves by at most ``2 |r| delta + delta^2``. Derived from the numbers, not from one CPU."""
    terms = int((matrix != 0).sum(axis=1).max()) + 1
    eps = np.finfo(float).eps
    gamma = terms * eps / (1 - terms * eps)
    delta = gamma * (np.abs(matrix) @ np.abs(points) + np.abs(data))
    r = np.abs(matrix @ points - data)
    return float(2 * (r * delta).sum() + (delta ** 2).sum())


@pytest.mark.parametrize("seed", [18, 3])
def test_approximate_solves_the_least_squares_as_accurately_as_qr(seed: int) -> None:
    """Degree 6, 29 control points for 32 points: cond(N) ~ 1e11. The normal equations lost
    2e-11 of the sum of squares 0.0432 (seed 18, 4.6e-10 relative); a backward-stable solve (QR)
    stays within the rounding of the sum's own evaluation (worst case 1.25e-10 relative there)."""
    q = np.cumsum(np.random.default_rng(seed).normal(size=(32, 2)), axis=0)
    curve, _ = approximate(q, 29, 6, fixed_ends=False)
    u = data_parameters(q, "chord_length")
    matrix = basis_functions(curve.knots, 6, u).toarray()
    # the sum the least squares minimises, N P - Q: its evaluation in floats rounds by up to
    # residual_rounding (P is large where cond(N) is). The reference for the solve is LAPACK's
    # Householder QR run here, on the same machine and BLAS: ours must be as close to the exact
    # minimum as it is, give or take the two evaluations' rounding.
    ours = float(((matrix @ curve.control_points - q) ** 2).sum())
    exact = float(exact_sum_of_squares(matrix, q))
    householder, triangle = np.linalg.qr(matrix)
    reference = np.linalg.solve(triangle, householder.T @ q)
    theirs_qr = float(((matrix @ reference - q) ** 2).sum())
    rounding = residual_rounding(matrix, curve.control_points, q)
    allowed = rounding + residual_rounding(matrix, reference, q) + max(0.0, theirs_qr - exact)
    assert -rounding <= ours - exact <= allowed
    scipy_fit = make_lsq_spline(u, q, curve.knots, k=6)
    theirs = float(((matrix @ scipy_fit.c - q) ** 2).sum())
    assert ours <= theirs + rounding + residual_rounding(matrix, scipy_fit.c, q)     # never worse than scipy's


# ---------------------------------------------------------------------------- arc length
NEAR_CUSP = np.array([[0.0, 0.0], [1.0, 1.0], [0.0, 1.0001], [1.0, 0.0]])


def _quad_length(points: np.ndarray, upto: float = 1.0) -> float:
    """scipy's adaptive quadrature of the Bézier speed (derivative in closed form), split at the
    speed minimum: the independent reference."""
    def speed(u: float) -> float:
        d = 3 * ((1 - u) ** 2 * (points[1] - points[0]) + 2 * u * (1 - u) * (points[2] - points[1])
                 + u ** 2 * (points[3] - points[2]))
        return float(np.hypot(*d))
    m = minimize_scalar(speed, bounds=(0.4, 0.6), method="bounded", options={"xatol": 1e-14}).x
    cuts = sorted({0.0, min(m, upto), upto})
    return sum(quad(speed, a, b, epsabs=0, epsrel=1e-13, limit=500)[0] for a, b in zip(cuts, cuts[1:]))


def test_arc_length_near_a_cusp_meets_its_tolerance() -> None:
    curve = BSplineCurve(NEAR_CUSP, 3)
    reference = _quad_length(NEAR_CUSP)
    assert abs(reference - 1.8284892583889598) <= 1e-15 * reference      # the figure
    assert abs(arc_length(curve) - reference) <= 1e-12 * reference      # was 5e-10 short
    u = parameter_at_length(curve, [0.3 * reference, 0.5 * reference, 0.9 * reference])
    for target, at in zip([0.3, 0.5, 0.9], u):
        assert abs(_quad_length(NEAR_CUSP, float(at)) - target * reference) <= 1e-12 * reference


@pytest.mark.parametrize("scale", [1e154, 1e200, 1e-200, 2.0 ** -1000])
def test_arc_length_is_scale_free(scale: float) -> None:
    """Length is homogeneous: at 1e154 the squared speed overflowed and the bisection never
    ended; at 1e-200 it underflowed to 0.0."""
    reference = arc_length(BSplineCurve(NEAR_CUSP, 3))
    curve = BSplineCurve(NEAR_CUSP * scale, 3)
    assert abs(arc_length(curve) / scale - reference) <= 2e-15 * reference        # the points rounded by the scaling
    u = parameter_at_length(curve, [0.3 * reference * scale])
    np.testing.assert_allclose(u, parameter_at_length(BSplineCurve(NEAR_CUSP, 3), [0.3 * reference]), rtol=1e-13)


# ---------------------------------------------------------------------------- scale
CURVE_POINTS = np.random.default_rng(1).normal(size=(8, 3))
NET = np.random.default_rng(0).normal(size=(6, 6, 3))
T = np.linspace(0, 1, 9)


@pytest.mark.parametrize("k", [500, -500, 498, -498])
def test_curvatures_and_normals_are_scale_free(k: int) -> None:
    """kappa(sC) = kappa(C) / s, tau likewise, K(sS) = K(S) / s^2, H(sS) = H(S) / s, normals and
    frames unchanged. With s = 2^k the scaled objects are exact, so the results must be too; at
    2^+-500 (~1e+-150) the cross products and fundamental forms overflowed or underflowed."""
    s = 2.0 ** k
    curve, scaled = BSplineCurve(CURVE_POINTS, 3), BSplineCurve(CURVE_POINTS * s, 3)
    np.testing.assert_array_equal(curvature(scaled, T) * s, curvature(curve, T))
    np.testing.assert_array_equal(torsion(scaled, T) * s, torsion(curve, T))
    for a, b in zip(frenet_frame(scaled, T), frenet_frame(curve, T)):
        np.testing.assert_array_equal(a, b)
    surface, big = BSplineSurface(NET, (3, 3)), BSplineSurface(NET * s, (3, 3))
    np.testing.assert_array_equal(big.normals(T, T), surface.normals(T, T))
    (gauss, mean), (gauss0, mean0) = surface_curvatures(big, T, T), surface_curvatures(surface, T, T)
    np.testing.assert_array_equal(gauss * s * s, gauss0)
    np.testing.assert_array_equal(mean * s, mean0)
    assert np.isfinite(gauss0).all() and np.isfinite(mean0).all()


@pytest.mark.parametrize("scale", [1e-200, 1e200])
def test_interpolate_is_scale_free(scale: float) -> None:
    """Chord lengths of 1e-200 underflowed to 0 (uniform parameters, silently); of 1e200 they
    overflowed and the knots were blamed."""
    q = np.cumsum(np.random.default_rng(5).normal(size=(9, 2)), axis=0)
    # parameters in [0, 1] from a cumulative sum of 8 chords: each side rounds by dot_bound(8, 1)
    np.testing.assert_allclose(data_parameters(q * scale), data_parameters(q), rtol=0, atol=2 * dot_bound(len(q), 1.0))
    assert np.abs(data_parameters(q) - np.linspace(0, 1, 9)).max() > 0.01       # chord length is not uniform
    curve = interpolate(q * scale)
    np.testing.assert_allclose(curve.evaluate(data_parameters(q * scale)) / scale, q, rtol=0, atol=1e-12)


def test_coordinates_that_would_overflow_are_refused() -> None:
    q = np.array([[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0]])
    with pytest.raises(ControlPointError, match=r"control_points\[1\].*at most 1e\+300"):
        BSplineCurve(q * 1e308, 3)
    with pytest.raises(ControlPointError, match="weight"):
        BSplineCurve(q * 1e299, 3, weights=[1, 100, 1, 1])
    with pytest.raises(ControlPointError, match=r"control_net\[0\]\[1\]"):
        BSplineSurface(np.full((4, 4, 3), 1e301) * np.arange(1, 17).reshape(4, 4, 1) / 16, (3, 3))
    big = BSplineCurve(q * 1e300, 3)                  # the largest accepted evaluates finite, with no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isfinite(big.evaluate(T)).all() and np.isfinite(big.derivatives(T, 3)).all()


@pytest.mark.parametrize("ratio", [1e10, 1e-10])
def test_extreme_weight_ratios_print_no_warning(ratio: float) -> None:
    weights = np.ones(8)
    weights[3] = ratio
    curve = BSplineCurve(CURVE_POINTS, 3, weights=weights)
    net_w = np.ones((6, 6))
    net_w[2, 3] = ratio
    surface = BSplineSurface(NET, (3, 3), weights=net_w)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        values = [curve.evaluate(T), curve.derivatives(T, 5), curvature(curve, T), torsion(curve, T),
                  surface.evaluate(T, T), np.array([arc_length(curve)])]
        surface.normals(T, T), surface_curvatures(surface, T, T)       # NaN where the weight flattens a partial
    assert all(np.isfinite(v).all() for v in values)


# ---------------------------------------------------------------------------- surface deviation bounds
@pytest.mark.parametrize("seed", [15, 3, 8])
@pytest.mark.parametrize("axis", [0, 1])
def test_surface_removal_and_reduction_report_a_bound_of_the_true_deviation(seed: int, axis: int) -> None:
    """The deviation a surface removal or reduction reports is never below the distance on a
    1201 x 1201 grid (the other direction used to be sampled 2 per degree: 1-3 % short)."""
    surface = BSplineSurface(np.random.default_rng(seed).normal(size=(6, 6, 3)), (3, 3))
    grid = np.linspace(0, 1, 1201)
    for result, reported in (remove_knot(surface, 1 / 3, tolerance=None, axis=axis),
                             reduce_degree(surface, axis=axis)):
        true = float(np.linalg.norm(surface.evaluate(grid, grid) - result.evaluate(grid, grid), axis=-1).max())
        assert true <= reported <= 1.1 * true, (seed, axis, reported, true)
    _, reported = remove_knot(surface, 1 / 3, tolerance=None, axis=axis)
    with pytest.raises(KnotRemovalError):
        remove_knot(surface, 1 / 3, tolerance=0.999 * reported, axis=axis)


@pytest.mark.parametrize("scale", [1e150, 1.0, 1e-150])
def test_the_default_removal_tolerance_is_relative_to_the_object(scale: float) -> None:
    """An exact insert-then-remove succeeds at every scale (absolute 1e-9 refused it at 1e150);
    a removal that changes the shape by 1e-3 of its size is refused at every scale (absolute 1e-9
    accepted it at 1e-150)."""
    q = np.random.default_rng(2).normal(size=(7, 3)) * scale
    curve = BSplineCurve(q, 3)
    back, deviation = remove_knot(insert_knot(curve, 0.37), 0.37)
    np.testing.assert_allclose(back.control_points, curve.control_points, rtol=0, atol=1e-14 * scale)
    assert deviation <= 1e-14 * scale
    knot = float(curve.knots[4])
    _, changed = remove_knot(curve, knot, tolerance=None)
    assert changed > 1e-3 * np.abs(q).max()
    with pytest.raises(KnotRemovalError):
        remove_knot(curve, knot)
