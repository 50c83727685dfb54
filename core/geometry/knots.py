"""Knot vectors: generation for each mode, validation, multiplicities and span search.

Conventions (The NURBS Book): a curve of degree ``p`` with ``n`` control points has ``n + p + 1``
knots ``t_0 <= ... <= t_{n+p}``; its domain is ``[t_p, t_n]``. A parameter inside the domain
belongs to the span ``i`` with ``t_i <= u < t_{i+1}`` (the right limit at an interior knot); the
domain end ``u = t_n`` belongs to the last non-empty span (its left limit).
"""
from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import (
    DegreeError,
    EmptyDomainError,
    KnotCountError,
    KnotMultiplicityError,
    KnotOrderError,
    KnotValueError,
    ModeError,
    describe,
)

from .validation import is_complex

Mode = Literal["open", "clamped", "closed"]
MODES: tuple[str, ...] = ("open", "clamped", "closed")
MAX_DEGREE = 10

FloatArray = NDArray[np.float64]


def check_degree(degree: object, name: str = "degree") -> int:
    """Return ``degree`` as an int, or raise :class:`DegreeError` unless it is an integer 1..10."""
    if isinstance(degree, bool) or not isinstance(degree, (int, np.integer)):
        if isinstance(degree, (float, np.floating)) and float(degree).is_integer():
            degree = int(degree)
        else:
            raise DegreeError(f"{name}: must be an integer from 1 to {MAX_DEGREE}, got {describe(degree)}")
    degree = int(degree)
    if not 1 <= degree <= MAX_DEGREE:
        raise DegreeError(f"{name}: must be an integer from 1 to {MAX_DEGREE}, got {degree}")
    return degree


def check_mode(mode: object, name: str = "mode") -> str:
    """Return ``mode`` or raise :class:`ModeError` unless it is open, clamped or closed."""
    if not isinstance(mode, str) or mode not in MODES:
        raise ModeError(f"{name}: must be one of 'open', 'clamped', 'closed', got {describe(mode)}")
    return str(mode)


def generate_knots(n: int, degree: int, mode: str) -> FloatArray:
    """Knot vector for ``n`` (stored) control points of ``degree`` in ``mode``, domain [0, 1].

    * clamped: ``p + 1`` zeros, ``n - p - 1`` uniform interior knots, ``p + 1`` ones;
    * open: uniform ``t_i = (i - p) / (n - p)``, ``i = 0 .. n + p``;
    * closed: ``n`` is the number of *wrapped* points ``n_user + p``, and
      ``t_i = (i - p) / n_user``, ``i = 0 .. n_user + 2p`` (the curve closes with C^(p-1)).
    """
    p = degree
    if mode == "clamped":
        interior = np.arange(1, n - p) / (n - p)
        return np.concatenate([np.zeros(p + 1), interior, np.ones(p + 1)])
    if mode == "open":
        return (np.arange(n + p + 1) - p) / (n - p)
    if mode == "closed":
        n_user = n - p
        return (np.arange(n + p + 1) - p) / n_user
    raise ModeError(f"mode: must be one of 'open', 'clamped', 'closed', got {describe(mode)}")


def check_knots(knots: ArrayLike, n: int, degree: int, name: str = "knots") -> FloatArray:
    """Validate a full knot vector for ``n`` control points of ``degree``; return it as floats.

    Rules, each with its own error: finite 1-D numbers; ``n + p + 1`` entries; non-decreasing;
    no knot inside the domain repeated more than ``p`` times (``p + 1`` would break the curve
    apart there); no knot repeated more than ``p + 1`` times anywhere (a basis function would
    vanish); a domain ``[t_p, t_n]`` of positive length.
    """
    if is_complex(knots):
        raise KnotValueError(f"{name}: must be real numbers, got {describe(knots)}")
    try:
        t = np.asarray(knots, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise KnotValueError(f"{name}: must be a list of numbers, got {describe(knots)}") from None
    if t.ndim != 1:
        raise KnotValueError(f"{name}: must be a flat list of numbers, got an array of shape {t.shape}")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        raise KnotValueError(f"{name}[{bad[0]}]: must be a finite number, got {t[bad[0]]}")
    p = degree
    if t.size != n + p + 1:
        raise KnotCountError(
            f"{name}: must have n + p + 1 = {n} + {p} + 1 = {n + p + 1} entries, got {t.size}")
    drops = np.flatnonzero(np.diff(t) < 0)
    if drops.size:
        i = drops[0]
        raise KnotOrderError(
            f"{name}[{i + 1}]: knots must be non-decreasing, got {t[i + 1]} after {t[i]}")
    if not t[n] > t[p]:
        raise EmptyDomainError(
            f"{name}: the domain [t_{p}, t_{n}] = [{t[p]}, {t[n]}] is empty; it needs t_{p} < t_{n}")
    values, counts = distinct_knots(t)
    inside = (values > t[p]) & (values < t[n])
    too_many_inside = np.flatnonzero(inside & (counts > p))          # vectorised: 10^6 knots load fast
    if too_many_inside.size:
        k = too_many_inside[0]
        raise KnotMultiplicityError(
            f"{name}: interior knot {values[k]} has multiplicity {counts[k]}, at most p = {p} is allowed "
            f"(p + 1 would make the curve discontinuous there)")
    too_many = np.flatnonzero(counts > p + 1)
    if too_many.size:
        k = too_many[0]
        raise KnotMultiplicityError(
            f"{name}: knot {values[k]} has multiplicity {counts[k]}, at most p + 1 = {p + 1} is allowed "
            f"(more would make a basis function vanish)")
    return t


def distinct_knots(knots: ArrayLike) -> tuple[FloatArray, NDArray[np.int64]]:
    """Distinct knot values and their multiplicities."""
    values, counts = np.unique(np.asarray(knots, dtype=float), return_counts=True)
    return values, counts


def multiplicity(knots: ArrayLike, value: float) -> int:
    """How many times ``value`` occurs in ``knots`` (exact comparison)."""
    return int(np.count_nonzero(np.asarray(knots, dtype=float) == value))


def continuity_at(knots: ArrayLike, degree: int, value: float) -> int:
    """Parametric continuity C^k at a knot: ``k = p - multiplicity`` (-1 means a jump)."""
    return degree - multiplicity(knots, value)


_SUPERSCRIPT = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def continuity_text(k: int) -> str:
    """``C`` with ``k`` as a superscript: C², C⁰, C⁻¹ (a jump)."""
    return "C" + str(k).translate(_SUPERSCRIPT)


def reduced_continuity(knots: ArrayLike, degree: int, domain: tuple[float, float]) -> list[tuple[float, int, int]]:
    """(value, multiplicity s, continuity p − s) of the interior knots repeated at least twice:
    where a curve is less smooth than its degree gives (seed 000, knot multiplicity)."""
    values, counts = np.unique(np.asarray(knots, dtype=float), return_counts=True)
    inner = (values > domain[0]) & (values < domain[1]) & (counts >= 2)
    return [(float(v), int(s), degree - int(s)) for v, s in zip(values[inner], counts[inner])]


def find_spans(knots: FloatArray, degree: int, n: int, params: FloatArray) -> NDArray[np.intp]:
    """Span index ``i`` (``t_i <= u < t_{i+1}``, ``p <= i < n``) for each parameter.

    Vectorised form of The NURBS Book Algorithm A2.1 (FindSpan) by binary search. Parameters
    must already lie in the domain; the domain end maps to the last non-empty span.
    """
    p = degree
    spans = np.searchsorted(knots, params, side="right") - 1
    last = int(np.searchsorted(knots, knots[n], side="left")) - 1
    np.clip(spans, p, last, out=spans)
    return spans


def nonempty_spans(knots: FloatArray, degree: int, n: int) -> NDArray[np.intp]:
    """Indices ``i`` in ``p .. n-1`` of the spans ``[t_i, t_{i+1})`` of positive length."""
    i = np.arange(degree, n)
    return i[knots[i + 1] > knots[i]]
