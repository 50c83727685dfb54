"""Knot vectors between Knotwork's full form and OpenCASCADE's distinct knots + multiplicities.

Pure numpy: the OCCT side (:mod:`core.exchange.occt_geometry`) and the worker process that reads
foreign files hand plain :class:`CurveData` / :class:`SurfaceData` values across.

Knotwork (The NURBS Book) keeps the full vector ``t_0 <= ... <= t_{m}``, ``m = n_stored + p``;
OCCT keeps the distinct values and their multiplicities (``Geom_BSplineCurve``'s ``Knots`` and
``Mults``), whose expansion is the full vector again, so open and clamped objects convert
exactly both ways.

A *closed* Knotwork object (``n`` user points wrapped by ``p``, domain ``[t_p, t_{n+p}]``) becomes
an OCCT *periodic* one: ``n`` poles and the knots of one period, the seam knot carrying its full
multiplicity ``m`` at both ends (OCCT's rule: first and last multiplicities equal, the others
summing to ``n - m``). Back, the full vector is the periodic sequence ``s_{j+n} = s_j + T``
aligned so that all ``m`` seam copies sit at indices ``<= p`` (``t_p`` the seam, ``t_{p+1}`` the
next knot). Inside the domain the knots come back bit for bit; the ``p`` knots outside each end
are recomputed as ``t_{j +- n} -+ T`` (Knotwork accepts closed knots whose spacing repeats within
1e-12, so given outer knots may come back that close, not equal; generated ones come back as
generated). A closed object whose seam copies do not sit that way (``t_{p+1} == t_p``) goes as a
non-periodic object over its wrapped points, which is exact too, and comes back closed because
its points wrap and its knots repeat (:func:`closes`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.knots import generate_knots
from core.geometry.surface import BSplineSurface
from core.geometry.validation import check_periodic

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class Knots:
    """One parametric direction in OCCT's terms."""

    values: FloatArray          # distinct knots, increasing
    mults: IntArray             # their multiplicities
    periodic: bool


@dataclass(frozen=True)
class CurveData:
    """A B-spline curve as OCCT holds it: poles (n, 3), weights or None, degree, knots."""

    poles: FloatArray
    weights: FloatArray | None
    degree: int
    knots: Knots


@dataclass(frozen=True)
class SurfaceData:
    """A B-spline surface as OCCT holds it: poles (nu, nv, 3), weights or None, degrees, knots."""

    poles: FloatArray
    weights: FloatArray | None
    degree: tuple[int, int]
    knots: tuple[Knots, Knots]


# ---------------------------------------------------------------------------- full <-> distinct
def distinct(full: FloatArray) -> tuple[FloatArray, IntArray]:
    """Distinct values of a non-decreasing vector and how often each occurs (exact equality)."""
    values, counts = np.unique(np.asarray(full, float), return_counts=True)
    return values, counts.astype(np.int64)


def periodic_knots(full: FloatArray, p: int, n: int) -> Knots | None:
    """OCCT periodic knots of a closed direction with ``n`` user points, or None when the full
    vector cannot travel that way bit for bit (see the module docstring)."""
    t = np.asarray(full, float)
    start, end = t[p], t[n + p]
    if not t[p + 1] > start:
        return None
    seam = int(np.count_nonzero(t[:p + 1] == start))
    inner = t[p + 1:n + p]
    inner = inner[inner < end]
    values, counts = distinct(inner)
    if seam + int(counts.sum()) != n or seam > p:
        return None
    return Knots(np.concatenate([[start], values, [end]]), np.concatenate([[seam], counts, [seam]]), True)


def expand_periodic(knots: Knots, p: int, n: int) -> FloatArray:
    """The full vector (``n + 2p + 1`` knots) of a periodic direction with ``n`` poles."""
    values, mults = knots.values, knots.mults
    period = values[-1] - values[0]
    base = np.repeat(values[:-1], mults[:-1])              # one period, s_0 .. s_{n-1}
    if base.size != n:
        raise SplineError(f"knots: periodic multiplicities sum to {base.size}, the curve has {n} poles")
    j = np.arange(n + 2 * p + 1) - p + int(mults[0]) - 1
    return base[j % n] + (j // n) * period


def to_occt(full: FloatArray, p: int, mode: str, n_user: int, periodic: bool = True) -> Knots:
    """OCCT knots of one Knotwork direction (closed ones periodic where exact, see above, unless
    ``periodic`` is False: then every direction goes over its wrapped points)."""
    if mode == "closed" and periodic:
        knots = periodic_knots(full, p, n_user)
        if knots is not None:
            return knots
    values, mults = distinct(full)
    return Knots(values, mults, False)


def stored_count(knots: Knots, poles: int, p: int) -> int:
    """Basis functions of a direction with ``poles`` OCCT poles: wrapped ones when periodic."""
    return poles + p if knots.periodic else poles


def full_knots(knots: Knots, p: int, poles: int) -> FloatArray:
    """The NURBS Book full vector of an OCCT direction."""
    if knots.periodic:
        return expand_periodic(knots, p, poles)
    return np.repeat(knots.values, knots.mults)


# ---------------------------------------------------------------------------- modes on import
def _wraps(poles: FloatArray, weights: FloatArray | None, p: int, axis: int) -> bool:
    count = poles.shape[axis]
    if count <= 2 * p:
        return False
    head = [np.take(a, range(p), axis) for a in (poles, weights) if a is not None]
    tail = [np.take(a, range(count - p, count), axis) for a in (poles, weights) if a is not None]
    return all(np.array_equal(h, t) for h, t in zip(head, tail))


def closes(full: FloatArray, p: int, poles: FloatArray, weights: FloatArray | None, axis: int = 0) -> bool:
    """Whether a non-periodic direction is a closed one written out: unclamped, its last ``p``
    poles (and weights) repeating the first ``p`` and its knot spacing repeating across the seam."""
    if np.all(full[:p + 1] == full[0]) or not _wraps(poles, weights, p, axis):
        return False
    try:
        check_periodic(full, poles.shape[axis] - p, p)
    except SplineError:
        return False
    return True


def direction_mode(knots: Knots, p: int, poles: FloatArray, weights: FloatArray | None, axis: int
                   ) -> tuple[str, int, FloatArray | None]:
    """Mode, user point count and full knots (None where the mode generates exactly these) of an
    OCCT direction."""
    count = poles.shape[axis]
    full = full_knots(knots, p, count)
    if knots.periodic:
        mode, n = "closed", count
    elif closes(full, p, poles, weights, axis):
        mode, n = "closed", count - p
    else:
        clamped = knots.mults[0] == p + 1 and knots.mults[-1] == p + 1
        mode, n = ("clamped" if clamped else "open"), count
    stored = n + p if mode == "closed" else n
    generated = generate_knots(stored, p, mode)
    if mode == "closed":    # the domain decides; outside it both are the same periodic sequence
        same = np.array_equal(generated[p:n + p + 1], full[p:n + p + 1])
        return mode, n, (None if same and np.allclose(generated, full, rtol=0, atol=1e-12) else full)
    return mode, n, (None if np.array_equal(generated, full) else full)


def clamp_c0_seam(knots: Knots, p: int, poles: FloatArray, weights: FloatArray | None, axis: int
                  ) -> tuple[Knots, FloatArray, FloatArray | None]:
    """A periodic direction whose seam knot has multiplicity ``p`` (a C0 seam through the first
    pole) as the same curve clamped: the first pole repeated at the end, end multiplicities
    ``p + 1``. OCCT's STEP reader makes closed clamped curves periodic this way; Knotwork's closed
    mode is for smooth seams, so they come back clamped, as they were exported."""
    if not knots.periodic or p == 1 or int(knots.mults[0]) != p:      # degree 1: a closed polygon stays closed
        return knots, poles, weights
    mults = knots.mults.copy()
    mults[0] = mults[-1] = p + 1
    first = [0]
    poles = np.concatenate([poles, np.take(poles, first, axis)], axis=axis)
    if weights is not None:
        weights = np.concatenate([weights, np.take(weights, first, axis)], axis=axis)
    return Knots(knots.values, mults, False), poles, weights


# ---------------------------------------------------------------------------- Knotwork <-> data
def _pad3(points: FloatArray) -> FloatArray:
    if points.shape[-1] == 3:
        return points
    return np.concatenate([points, np.zeros(points.shape[:-1] + (3 - points.shape[-1],))], axis=-1)


def curve_data(curve: BSplineCurve, periodic: bool = True) -> CurveData:
    """The OCCT form of a Knotwork curve (2-D curves at z = 0)."""
    p = curve.degree
    knots = to_occt(curve.knots, p, curve.mode, curve.control_points.shape[0], periodic)
    poles = curve.control_points if knots.periodic else curve.wrapped_control_points
    weights = curve.weights if knots.periodic else curve.wrapped_weights
    return CurveData(_pad3(poles), None if np.all(weights == 1) else weights, p, knots)


def surface_data(surface: BSplineSurface, periodic: bool = True) -> SurfaceData:
    """The OCCT form of a Knotwork surface, each direction periodic where it is closed."""
    (p, q), (mu, mv) = surface.degree, surface.mode
    nu, nv = surface.control_net.shape[:2]
    ku, kv = to_occt(surface.knots[0], p, mu, nu, periodic), to_occt(surface.knots[1], q, mv, nv, periodic)
    net, weights = surface.wrapped_control_net, surface.wrapped_weights
    rows = nu if ku.periodic else net.shape[0]
    cols = nv if kv.periodic else net.shape[1]
    net, weights = net[:rows, :cols], weights[:rows, :cols]
    return SurfaceData(net, None if np.all(weights == 1) else weights, (p, q), (ku, kv))


def curve_from_data(data: CurveData) -> BSplineCurve:
    """A Knotwork curve from the OCCT form: periodic or written-out closed directions closed."""
    p = data.degree
    knots, poles, weights = clamp_c0_seam(data.knots, p, data.poles, data.weights, 0)
    mode, n, full = direction_mode(knots, p, poles, weights, 0)
    return BSplineCurve(poles[:n], p, full, None if weights is None else weights[:n], mode)


def surface_from_data(data: SurfaceData) -> BSplineSurface:
    """A Knotwork surface from the OCCT form."""
    (p, q), (ku, kv) = data.degree, data.knots
    ku, poles, weights = clamp_c0_seam(ku, p, data.poles, data.weights, 0)
    kv, poles, weights = clamp_c0_seam(kv, q, poles, weights, 1)
    mu, nu, fu = direction_mode(ku, p, poles, weights, 0)
    mv, nv, fv = direction_mode(kv, q, poles, weights, 1)
    weights = None if weights is None else weights[:nu, :nv]
    return BSplineSurface(poles[:nu, :nv], (p, q), (fu, fv), weights, (mu, mv))
