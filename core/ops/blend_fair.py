"""Fair G2 / G3 bridges: the free end derivatives chosen so that curvature varies least.

A joint is G^k when the bridge B(s) and the curve C(t) it continues agree after a
reparameterisation ``t = phi(s)``. By the chain rule (Faà di Bruno), with ``phi' = alpha > 0``,
``phi'' = beta``, ``phi''' = gamma`` at the joint and ``D_j`` the curve's derivatives there:

    B'   = alpha D_1
    B''  = alpha^2 D_2 + beta D_1                            (G2: curvature vector)
    B''' = alpha^3 D_3 + 3 alpha beta D_2 + gamma D_1        (G3: also torsion and d kappa / ds)

(Barsky & DeRose's beta-constraints; The NURBS Book §1.3's Bézier end derivatives turn them into
the ``k + 1`` control points at each end of a Bézier bridge of degree ``2k + 1``.) The plain
choice ``beta = gamma = 0`` with long legs gives G3 bridges a Z with two cusps: the four points
at each end fold over each other. Here every free value is chosen, as Rhino's BlendCrv chooses
its free handles, to make the bridge fair:

1. with the legs fixed at ``gap / n``, the betas and gammas minimising the bending energy
   ``integral |B''|^2`` — linear least squares in them (the control points are linear in
   ``beta``, ``gamma``), a start that never folds;
2. from there, the legs, betas and gammas minimising the scale-free *variation of curvature*
   ``L^3 integral |dK / ds|^2 ds`` of the curvature vector ``K`` (Moreton & Séquin's
   minimum-variation curves; for a plane curve ``|dK/ds|^2 = kappa'^2 + kappa^4``), by L-BFGS-B
   on Gauss-Legendre quadrature.

``bulge`` scales the fair legs (1: as found; then the betas and gammas are chosen again for
the scaled legs). :func:`fold_warning` says when a bridge still folds (a speed near zero, a
tangent that turns back, or curvature far above what the ends and the gap ask for), as it
can for a large bulge.
"""
from __future__ import annotations

from math import comb, factorial
from typing import Callable

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

#: Gauss-Legendre nodes on [0, 1]: exact for the bending energy of a degree-7 bridge (|B''|^2
#: has degree 10) and ample for the smooth variation integrand
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(40)
NODES, WEIGHTS = 0.5 * (_NODES + 1.0), 0.5 * _WEIGHTS
#: how far a leg may go from gap / n in the search (a factor either way)
LEG_RANGE = 8.0
#: curvature above this many times max(end curvatures, 1 / gap) is called a fold
SPIKE_FACTOR = 25.0



def bernstein_derivatives(n: int, t: FloatArray, order: int) -> FloatArray:
    """(order + 1, m, n + 1): the r-th derivatives of the degree-n Bernstein basis at ``t``
    (The NURBS Book eq. 1.9: ``B^(r) = n!/(n-r)! sum_i (-1)^(r-i) C(r, i) B_{j+i, n-r}``)."""
    out = np.zeros((order + 1, t.size, n + 1))
    for r in range(order + 1):
        c = factorial(n) / factorial(n - r)
        for j in range(n - r + 1):
            b = comb(n - r, j) * t ** j * (1.0 - t) ** (n - r - j)
            for i in range(r + 1):
                out[r, :, j + i] += c * (-1) ** (r - i) * comb(r, i) * b
    return out


def end_points(derivs: FloatArray, n: int, at_start: bool) -> FloatArray:
    """The ``k + 1`` Bézier points of degree ``n`` at one end with the bridge derivatives
    ``derivs`` (k + 1, d) there (eq. 1.10 solved point by point; at the end the odd derivatives
    change sign and the points count from the last)."""
    points = [derivs[0]]
    for j in range(1, derivs.shape[0]):
        value = derivs[j] * (1 if at_start else (-1) ** j) * factorial(n - j) / factorial(n)
        value = value - sum((-1) ** (j - i) * comb(j, i) * points[i] for i in range(j))
        points.append(value)
    return np.array(points)


def end_matrix(n: int, k: int, at_start: bool) -> FloatArray:
    """(k + 1, k + 1): :func:`end_points` as a matrix (points = M @ derivatives)."""
    return end_points(np.eye(k + 1), n, at_start)


_DERIVS: dict[int, FloatArray] = {}


def _rows(n: int) -> FloatArray:
    """Bernstein derivatives 0..3 of degree ``n`` at the quadrature nodes (cached)."""
    if n not in _DERIVS:
        _DERIVS[n] = bernstein_derivatives(n, NODES, 3)
    return _DERIVS[n]


class BridgeSpace:
    """The control points of every G^k bridge between two joints, as a function of the legs
    (as fractions of the gap) and the scaled free values ``beta |D_1| / gap``, ``gamma |D_1| / gap``.
    Everything takes a batch of parameter rows at once (the search's finite differences)."""

    def __init__(self, da: FloatArray, db: FloatArray, k: int) -> None:
        self.da, self.db, self.k, self.n = da, db, k, 2 * k + 1
        self.gap = float(np.linalg.norm(db[0] - da[0]))
        self.speed = (float(np.linalg.norm(da[1])), float(np.linalg.norm(db[1])))
        self.free = k - 1                        # free values per end: beta (G2), beta and gamma (G3)
        self.matrices = (end_matrix(self.n, k, True), end_matrix(self.n, k, False)[::-1])

    def points(self, legs: ArrayLike, free: ArrayLike) -> FloatArray:
        """Control points (..., n + 1, d) for legs (..., 2) and free values (..., 2 (k - 1)):
        the chain rule of the module docstring at each end."""
        legs, free = np.asarray(legs, float), np.asarray(free, float)
        n, gap, k, m = self.n, self.gap, self.k, self.free
        ends = []
        for side, d in enumerate((self.da, self.db)):
            scale = gap / self.speed[side]
            alpha = (n * scale * legs[..., side])[..., None]
            values = free[..., side * m:(side + 1) * m] * scale
            rows = [np.broadcast_to(d[0], alpha.shape[:-1] + d[0].shape), alpha * d[1]]
            if k >= 2:
                rows.append(alpha ** 2 * d[2] + values[..., :1] * d[1])
            if k >= 3:
                rows.append(alpha ** 3 * d[3] + 3.0 * alpha * values[..., :1] * d[2] + values[..., 1:2] * d[1])
            ends.append(np.einsum("ij,...jd->...id", self.matrices[side], np.stack(rows, axis=-2)))
        return np.concatenate(ends, axis=-2)

    def least_bending(self, legs: FloatArray) -> FloatArray:
        """The free values minimising the bending energy (the integral of the squared second
        derivative) for these legs: linear least squares."""
        m = 2 * self.free
        zero = self.points(legs, np.zeros(m))
        basis = np.stack([self.points(legs, e) - zero for e in np.eye(m)], axis=-1)     # (n+1, d, m)
        second = _rows(self.n)[2] * np.sqrt(WEIGHTS)[:, None]                          # (q, n+1)
        a = np.einsum("qi,idm->qdm", second, basis).reshape(-1, m)
        b = (second @ zero).reshape(-1)
        solution, *_ = np.linalg.lstsq(a, -b, rcond=None)
        return solution


def variation(points: ArrayLike) -> FloatArray:
    """``L^3 integral |dK/ds|^2 ds`` of the Bézier curves on ``points`` (..., n + 1, d) (K the
    curvature vector ``(a d2 - b d1) / a^2`` with ``a = d1.d1``, ``b = d1.d2``, d_j the j-th
    derivative); +inf where the speed vanishes."""
    p = np.asarray(points, float)
    rows = _rows(p.shape[-2] - 1)
    d1, d2, d3 = (np.einsum("qi,...id->...qd", rows[r], p) for r in (1, 2, 3))
    a = (d1 * d1).sum(axis=-1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        inv = 1.0 / a
        b = (d1 * d2).sum(axis=-1) * inv
        b_dot = ((d2 * d2).sum(axis=-1) + (d1 * d3).sum(axis=-1)) * inv
        top = d2 - b[..., None] * d1                                       # a K
        # dK/dt = (b d2 + a d3 - b' d1) / a^2 - 4 b (a d2 - b d1) / a^3  (b, b' divided by a above)
        k_dot = (b[..., None] * d2 + d3 - b_dot[..., None] * d1 - 4.0 * b[..., None] * top) * inv[..., None]
        speed = np.sqrt(a)
        value = (speed @ WEIGHTS) ** 3 * (((k_dot * k_dot).sum(axis=-1) / speed) @ WEIGHTS)
    return np.where(np.isfinite(value) & (a.min(axis=-1) > 0), value, np.inf)


def _search(cost: Callable[[FloatArray], FloatArray], start: FloatArray) -> FloatArray:
    """The minimum of ``cost`` (a batch of rows -> values) from ``start`` by BFGS, its gradient
    by forward differences evaluated as one batch; ``start`` if nothing better is found. (BFGS
    in numpy: scipy's L-BFGS-B spent 5 ms per step in its Fortran driver on this 6-variable
    problem, ten times the cost itself.)"""
    size = start.size

    def value_and_gradient(v: FloatArray) -> tuple[float, FloatArray]:
        step = 1e-7 * np.maximum(1.0, np.abs(v))
        values = cost(np.vstack([v, v + np.diag(step)]))
        if not np.isfinite(values[0]):
            return 1e300, np.zeros(size)
        gradient = np.where(np.isfinite(values[1:]), (values[1:] - values[0]) / step, 0.0)
        return float(values[0]), gradient

    first = float(cost(start[None])[0])
    if not np.isfinite(first):
        return start
    from scipy.optimize import minimize  # loaded with the first fair blend (the editor's start needs no solver)

    found = minimize(value_and_gradient, start, jac=True, method="BFGS", options={"maxiter": 300, "gtol": 1e-8})
    return found.x if np.isfinite(found.fun) and found.fun <= first else start


def _legs(v: FloatArray, n: int) -> FloatArray:
    """Legs (fractions of the gap) from unbounded search variables: within a factor
    :data:`LEG_RANGE` of 1 / n either way (a smooth map, 1 / n at 0)."""
    return np.exp(np.log(LEG_RANGE) * np.tanh(v)) / n


def fair_points(da: FloatArray, db: FloatArray, k: int, bulge: float = 1.0) -> FloatArray:
    """Control points (2k + 2, d) of the fair G^k Bézier bridge (k = 2 or 3) from the joint
    with derivatives ``da`` (arriving) to the joint ``db`` (leaving); see the module docstring."""
    space = BridgeSpace(da, db, k)
    n = space.n
    start = np.concatenate([np.zeros(2), space.least_bending(_legs(np.zeros(2), n))])
    best = _search(lambda v: variation(space.points(_legs(v[:, :2], n), v[:, 2:])), start)
    legs = _legs(best[:2], n)
    if bulge == 1.0:
        return space.points(legs, best[2:])
    legs = legs * bulge
    free = _search(lambda v: variation(space.points(np.broadcast_to(legs, (len(v), 2)), v)),
                   space.least_bending(legs))
    return space.points(legs, free)


def fold_warning(points: FloatArray, end_curvatures: tuple[float, float], samples: int = 2001) -> str:
    """"" for a bridge (Bézier ``points``) that does not fold, else what folds it: a speed
    under 2 % of its mean (a cusp), a tangent turning back between samples, a loop (the polyline
    of 400 samples, seen along the normal of its best plane, crosses itself), or curvature above :data:`SPIKE_FACTOR`
    times the larger of the ends' curvatures and 1 / gap."""
    n = points.shape[0] - 1
    t = np.linspace(0.0, 1.0, samples)
    rows = bernstein_derivatives(n, t, 2)
    d1, d2 = rows[1] @ points, rows[2] @ points
    speed = np.linalg.norm(d1, axis=1)
    if not speed.min() > 0.02 * speed.mean():
        return f"the bridge has a cusp (its speed falls to {speed.min() / speed.mean():.2g} of its mean)"
    tangent = d1 / speed[:, None]
    steps = np.einsum("qd,qd->q", tangent[1:], tangent[:-1])
    if np.min(steps) < 0.0:
        return "the bridge turns back on itself"
    if crosses_itself(rows[0] @ points):
        return "the bridge crosses itself (a loop)"
    if points.shape[1] == 2:
        cross = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0])
    else:
        cross = np.linalg.norm(np.cross(d1, d2), axis=1)
    kappa = cross / speed ** 3
    gap = float(np.linalg.norm(points[-1] - points[0]))
    reference = max(*end_curvatures, 1.0 / gap)
    if kappa.max() > SPIKE_FACTOR * reference:
        return (f"the bridge's curvature reaches {kappa.max():.3g}, {kappa.max() / reference:.0f} times "
                f"what its ends and gap ask for")
    return ""


def crosses_itself(samples: FloatArray, count: int = 400) -> bool:
    """Whether the polyline through ``samples`` (m, d), thinned to ``count`` points and seen
    along the normal of its best-fitting plane (SVD), crosses itself (segments that are not
    neighbours meeting: the orientation test on both pairs of end points)."""
    step = max(1, len(samples) // count)
    p = samples[::step]
    if p.shape[1] == 3:
        centred = p - p.mean(axis=0)
        _, _, vt = np.linalg.svd(centred, full_matrices=False)
        p = centred @ vt[:2].T
    a, b = p[:-1], p[1:]

    def orient(o: FloatArray, q: FloatArray, r: FloatArray) -> FloatArray:
        return (q[..., 0] - o[..., 0]) * (r[..., 1] - o[..., 1]) - (q[..., 1] - o[..., 1]) * (r[..., 0] - o[..., 0])

    i, j = np.triu_indices(len(a), k=2)               # neighbours share an end point: left out
    d1 = orient(a[i], b[i], a[j]) * orient(a[i], b[i], b[j])
    d2 = orient(a[j], b[j], a[i]) * orient(a[j], b[j], b[i])
    return bool(np.any((d1 < 0) & (d2 < 0)))
