"""The trimmed surface as an immutable value: a :class:`BSplineSurface` and closed loops of 2-D
B-spline curves ("pcurves") in its (u, v) domain, one outer loop and any number of holes.

Rules, checked once when the value is built (one :class:`TrimError` naming the loop and the
rule): each loop is a chain of 2-D curves, each starting where the one before ends and the last
ending where the first starts, within :data:`GAP` of the loop's size; the outer loop runs
counter-clockwise in (u, v) and the holes clockwise (so the trimmed part is on the left, as in
OpenCASCADE and Rhino); loops do not cross or touch, the holes lie inside the outer loop and not
inside each other; every loop lies in the surface's domain. The crossing rules are checked on
the loops sampled to :data:`CHECK_SAMPLING` of the domain (loops closer than that to each other
count as touching) with shapely's polygon validity (GEOS's OGC rules).

:func:`oriented_trim` builds the value with each loop turned the right way round, which is what
importers and edits use; the constructor itself refuses a wrongly turned loop.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np
from numpy.typing import NDArray

from core.errors import SplineError
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .sampling import loop_samples, signed_area

FloatArray = NDArray[np.float64]
#: largest gap between consecutive pcurves of a loop, relative to the loop's size
GAP = 1e-6
#: chordal tolerance of the loops' polygons used for the checks, relative to the domain's size
CHECK_SAMPLING = 1e-5


#: trims whose rules were checked lately: (loop ids, domain) -> (the loops, their polygons)
_CHECKED: dict[tuple[Any, ...], tuple[tuple["TrimLoop", ...], dict[float, tuple[FloatArray, ...]]]] = {}
CHECKED_KEPT = 64


class TrimError(SplineError):
    """A trim loop breaks one of its rules (closed, oriented, not crossing, in the domain)."""


def _extent(curves: Sequence[BSplineCurve]) -> float:
    points = np.vstack([c.control_points for c in curves])
    return float(np.max(np.ptp(points, axis=0))) if points.shape[0] > 1 else 0.0


@dataclass(frozen=True)
class TrimLoop:
    """A closed chain of 2-D B-spline curves in a surface's (u, v) domain."""

    curves: tuple[BSplineCurve, ...]

    def __post_init__(self) -> None:
        curves = tuple(self.curves)
        object.__setattr__(self, "curves", curves)
        if not curves:
            raise TrimError("loop: must have at least one curve, got none")
        for k, c in enumerate(curves):
            if not isinstance(c, BSplineCurve) or c.dimension != 2:
                got = f"dimension {c.dimension}" if isinstance(c, BSplineCurve) else type(c).__name__
                raise TrimError(f"loop.curves[{k}]: must be a 2-D BSplineCurve in (u, v), got {got}")
        size = _extent(curves)
        if size <= 0:
            raise TrimError("loop: encloses nothing (all its points coincide)")
        ends = [c.evaluate(np.array(c.domain)) for c in curves]
        for k in range(len(curves)):
            gap = float(np.linalg.norm(ends[k][1] - ends[(k + 1) % len(curves)][0]))
            if gap > GAP * size:
                nxt = (k + 1) % len(curves)
                raise TrimError(f"loop.curves[{k}]: must end where curves[{nxt}] starts (a closed loop), "
                                f"the gap is {gap:.3g}, more than {GAP:g} of the loop's size {size:.3g}")

    @property
    def size(self) -> float:
        return _extent(self.curves)

    def ring(self, tolerance: float) -> FloatArray:
        """The loop as a polygon (m, 2), its closing repeat left out, within ``tolerance``."""
        return loop_samples(self.curves, tolerance)[0]

    def reversed(self) -> "TrimLoop":
        """The same loop run the other way (each curve reversed exactly, in reverse order)."""
        return TrimLoop(tuple(reverse_curve(c) for c in reversed(self.curves)))

    def mapped(self, scale: FloatArray, offset: FloatArray) -> "TrimLoop":
        """The loop under (u, v) -> scale * (u, v) + offset (exact: affine maps act on points)."""
        return TrimLoop(tuple(c.with_control_points(c.control_points * scale + offset) for c in self.curves))


def reverse_curve(curve: BSplineCurve) -> BSplineCurve:
    """The curve run backwards over the same domain: points, weights and mirrored knots reversed.
    A closed curve is first written as the open curve over its wrapped points (the same curve on
    the same domain), since reversing its user points would move its seam."""
    if curve.mode == "closed":
        curve = BSplineCurve(curve.wrapped_control_points, curve.degree, knots=curve.knots,
                             weights=curve.wrapped_weights, mode="open")
    lo, hi = curve.domain
    knots = None if curve.knots_generated else (lo + hi) - curve.knots[::-1]
    return BSplineCurve(curve.control_points[::-1], curve.degree, knots=knots, weights=curve.weights[::-1],
                        mode=curve.mode)


def line_pcurve(a: Sequence[float], b: Sequence[float]) -> BSplineCurve:
    """The straight pcurve from ``a`` to ``b`` (degree 1, domain [0, 1])."""
    return BSplineCurve(np.array([a, b], float), 1)


def domain_loop(surface: BSplineSurface) -> TrimLoop:
    """The surface's whole domain as a counter-clockwise loop of four lines."""
    (u0, u1), (v0, v1) = surface.domain
    corners = [(u0, v0), (u1, v0), (u1, v1), (u0, v1)]
    return TrimLoop(tuple(line_pcurve(corners[k], corners[(k + 1) % 4]) for k in range(4)))


@dataclass(frozen=True, eq=False)
class TrimmedSurface:
    """A surface and its trim: ``outer`` (counter-clockwise) and ``inner`` holes (clockwise)."""

    surface: BSplineSurface
    outer: TrimLoop
    inner: tuple[TrimLoop, ...] = ()
    _rings: dict[float, tuple[FloatArray, ...]] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "inner", tuple(self.inner))
        if not isinstance(self.surface, BSplineSurface):
            raise TrimError(f"surface: must be a BSplineSurface, got {type(self.surface).__name__}")
        for name, loop in self.named_loops():
            if not isinstance(loop, TrimLoop):
                raise TrimError(f"{name}: must be a TrimLoop, got {type(loop).__name__}")
        # the rules depend on the loops and the domain only: a control point edit (the same loop
        # values on a surface of the same domain) is not checked again, and keeps the polygons
        key = (tuple(id(loop) for loop in self.loops), self.surface.domain)
        known = _CHECKED.get(key)
        if known is not None and all(a is b for a, b in zip(known[0], self.loops)):
            self._rings.update(known[1])
            return
        _check_loops(self)
        if len(_CHECKED) >= CHECKED_KEPT:
            _CHECKED.pop(next(iter(_CHECKED)))
        _CHECKED[key] = (self.loops, self._rings)

    # -- questions
    @property
    def loops(self) -> tuple[TrimLoop, ...]:
        return (self.outer,) + self.inner

    def named_loops(self) -> list[tuple[str, TrimLoop]]:
        return [("outer", self.outer)] + [(f"inner[{k}]", loop) for k, loop in enumerate(self.inner)]

    @property
    def domain_size(self) -> float:
        (u0, u1), (v0, v1) = self.surface.domain
        return max(u1 - u0, v1 - v0)

    def rings(self, tolerance: float | None = None) -> tuple[FloatArray, ...]:
        """Each loop as a (u, v) polygon within ``tolerance`` (default: the checks' sampling), cached."""
        tol = CHECK_SAMPLING * self.domain_size if tolerance is None else float(tolerance)
        if tol not in self._rings:
            if len(self._rings) > 4:
                self._rings.clear()
            self._rings[tol] = tuple(loop.ring(tol) for loop in self.loops)
        return self._rings[tol]

    def is_natural(self) -> bool:
        """True when the only loop is the domain's boundary (nothing is cut away)."""
        if self.inner:
            return False
        (u0, u1), (v0, v1) = self.surface.domain
        ring = self.rings()[0]
        tol = CHECK_SAMPLING * self.domain_size
        on_edge = (np.minimum(np.abs(ring[:, 0] - u0), np.abs(ring[:, 0] - u1)) <= tol) | (
            np.minimum(np.abs(ring[:, 1] - v0), np.abs(ring[:, 1] - v1)) <= tol)
        full = abs(signed_area(ring) - (u1 - u0) * (v1 - v0)) <= 4 * tol * self.domain_size
        return bool(on_edge.all() and full)

    # -- new values
    def with_surface(self, surface: BSplineSurface) -> "TrimmedSurface":
        """A new surface under the same trim; a new domain maps the loops affinely onto it."""
        (a0, a1), (b0, b1) = self.surface.domain
        (c0, c1), (d0, d1) = surface.domain
        if (a0, a1, b0, b1) == (c0, c1, d0, d1):
            return TrimmedSurface(surface, self.outer, self.inner)
        scale = np.array([(c1 - c0) / (a1 - a0), (d1 - d0) / (b1 - b0)])
        offset = np.array([c0, d0]) - scale * np.array([a0, b0])
        return TrimmedSurface(surface, self.outer.mapped(scale, offset),
                              tuple(loop.mapped(scale, offset) for loop in self.inner))

    def without_inner(self, index: int | None = None) -> "TrimmedSurface":
        """Untrim one hole (``index``), or all of them (None)."""
        if index is None:
            return TrimmedSurface(self.surface, self.outer)
        if not 0 <= index < len(self.inner):
            raise TrimError(f"inner: no hole {index}; the surface has {len(self.inner)}")
        return TrimmedSurface(self.surface, self.outer, self.inner[:index] + self.inner[index + 1:])


def _check_loops(trimmed: TrimmedSurface) -> None:
    import shapely

    (u0, u1), (v0, v1) = trimmed.surface.domain
    tol = CHECK_SAMPLING * trimmed.domain_size
    rings = trimmed.rings()
    for (name, _loop), ring in zip(trimmed.named_loops(), rings):
        if ring.shape[0] < 3:
            raise TrimError(f"{name}: must enclose an area, got {ring.shape[0]} distinct points")
        out = (ring[:, 0] < u0 - tol) | (ring[:, 0] > u1 + tol) | (ring[:, 1] < v0 - tol) | (ring[:, 1] > v1 + tol)
        if out.any():
            u, v = ring[np.flatnonzero(out)[0]]
            raise TrimError(f"{name}: must lie in the surface's domain [{u0:.6g}, {u1:.6g}] x [{v0:.6g}, {v1:.6g}], "
                            f"runs through ({u:.6g}, {v:.6g})")
        area = signed_area(ring)
        wanted = name == "outer"
        if (area > 0) != wanted:
            raise TrimError(f"{name}: must run {'counter-clockwise' if wanted else 'clockwise'} in (u, v) "
                            f"(the trimmed part on its left), runs the other way")
    polygon = shapely.Polygon(rings[0], holes=list(rings[1:]))
    if not polygon.is_valid:
        reason = shapely.is_valid_reason(polygon)
        raise TrimError(f"loops: must not cross, touch or nest wrongly (holes inside the outer loop, not inside "
                        f"each other): {reason}")


def oriented_trim(surface: BSplineSurface, outer: TrimLoop, inner: Sequence[TrimLoop] = ()) -> TrimmedSurface:
    """The trimmed surface with the outer loop turned counter-clockwise and the holes clockwise."""
    tol = CHECK_SAMPLING * max(np.ptp(np.array(surface.domain), axis=1))

    def turned(loop: TrimLoop, ccw: bool) -> TrimLoop:
        return loop if (signed_area(loop.ring(tol)) > 0) == ccw else loop.reversed()

    return TrimmedSurface(surface, turned(outer, True), tuple(turned(loop, False) for loop in inner))
