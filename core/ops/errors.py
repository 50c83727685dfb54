"""Errors of the operations and fitting routines, each a :class:`core.errors.SplineError`.

They live beside the operations that raise them; ``from core import KnotRemovalError`` works as
for the validation errors of :mod:`core.errors`.
"""
from __future__ import annotations

from core.errors import SplineError


class ToleranceError(SplineError):
    """An approximating operation would move the geometry further than the tolerance allows.

    ``deviation`` is the measured maximum distance between the old and the new geometry and
    ``tolerance`` the limit it exceeded, so a caller can show both.
    """

    def __init__(self, message: str, deviation: float, tolerance: float) -> None:
        super().__init__(message)
        self.deviation = deviation
        self.tolerance = tolerance


class KnotRemovalError(ToleranceError):
    """Removing the knot would change the shape by more than the tolerance."""


class DegreeReductionError(ToleranceError):
    """Lowering the degree would change the shape by more than the tolerance."""


class NotAKnotError(SplineError):
    """The value to remove is not an interior knot (or not repeated often enough)."""


class RepeatedPointError(SplineError):
    """Consecutive data points coincide, so their parameters would coincide too."""


class DegenerateParametersError(SplineError):
    """The data parameters make the fitting system singular (e.g. too few distinct values)."""


class IncompatibleCurvesError(SplineError):
    """Curves to loft differ in degree, knots or mode."""


class ZeroLengthCurveError(SplineError):
    """A curve (or the part of it an operation needs) collapses to a single point."""


class AxisCrossingError(SplineError):
    """A profile to revolve crosses the axis of revolution."""


class RailCuspError(SplineError):
    """A sweep rail has a cusp or kink (its tangent vanishes or turns abruptly), so no frame exists."""


class SelfBlendError(SplineError):
    """Blending or matching a curve end with itself."""


class OffsetSelfIntersectionError(SplineError):
    """The offset distance exceeds the radius of curvature somewhere: the offset would cross itself.

    ``radius`` is the smallest radius of curvature on the offset side and ``parameter`` where it is."""

    def __init__(self, message: str, radius: float, parameter: float) -> None:
        super().__init__(message)
        self.radius = radius
        self.parameter = parameter


class CurveNetworkError(SplineError):
    """Boundary or network curves that do not meet where a Coons or Gordon surface needs them to."""


class NoIntersectionError(SplineError):
    """Curves to join or match do not meet within the tolerance."""


class FrameError(SplineError):
    """The chosen sweep frame is undefined somewhere on the rail (a Frenet frame where the
    curvature vanishes)."""
