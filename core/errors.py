"""Errors raised by the spline engine.

Every rule that an input can break has its own subclass of :class:`SplineError`, so that callers
(the file loader, the editor's panels) can tell the rules apart, and every message names the
argument and the rule, e.g. ``"weights[5]: must be finite and > 0, got -1.0"``.
"""
from __future__ import annotations


class SplineError(ValueError):
    """Base class of every error the spline engine raises for bad input."""


class DegreeError(SplineError):
    """The degree is not an integer between 1 and 10."""


class ModeError(SplineError):
    """The mode is not one of ``open``, ``clamped``, ``closed``."""


class ControlPointError(SplineError):
    """Control points have the wrong shape or are not finite."""


class PointCountError(SplineError):
    """Too few control points for the degree (n >= p + 1 is needed)."""


class KnotValueError(SplineError):
    """A knot is not a finite number, or the knot array has the wrong shape."""


class KnotOrderError(SplineError):
    """The knot vector decreases somewhere."""


class KnotCountError(SplineError):
    """The knot vector does not have n + p + 1 entries."""


class KnotMultiplicityError(SplineError):
    """A knot is repeated more often than the degree allows."""


class KnotPeriodicityError(SplineError):
    """The knots of a closed object do not repeat their spacing across the seam."""


class EmptyDomainError(SplineError):
    """The domain [t_p, t_n] has zero length."""


class WeightError(SplineError):
    """Weights have the wrong shape, or a weight is not finite and positive."""


class AxisError(SplineError):
    """An axis the object does not have (a curve has axis 0; a surface 0 (u) and 1 (v))."""


class ParameterError(SplineError):
    """A parameter value is not finite, or lies outside the domain."""


class DerivativeOrderError(SplineError):
    """A derivative order is not an integer >= 0."""


class PointIndexError(SplineError):
    """A control point index is not an integer inside the point list (or net)."""


class RadiusError(SplineError):
    """A tube radius is not finite and positive."""


def describe(value: object) -> str:
    """Short, readable rendering of an offending value for an error message."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


class DesignFileError(SplineError):
    """A design file or document that cannot be loaded; ``errors`` lists the problems found
    (at most ``core.design.schema.MAX_ERRORS``), each naming its place."""

    def __init__(self, errors: list[str]) -> None:
        self.errors = errors
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        super().__init__(errors[0] + more)


class DesignSaveError(OSError):
    """A design could not be written. An ``OSError`` (its ``strerror`` is the whole reason), so
    every caller that handles failed writes handles it; the previous file is left as it was."""

    def __init__(self, path: object, reason: str) -> None:
        super().__init__(reason)
        self.strerror = reason
        self.filename = str(path)

    def __str__(self) -> str:
        return f"cannot save {self.filename}: {self.strerror}"


class ReadOnlyTargetError(DesignSaveError):
    """The target file is read-only; save again with ``overwrite_read_only=True`` once the
    user has agreed (the editor asks, as other editors do)."""
