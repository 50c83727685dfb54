"""The design document as plain data: named curves and surfaces, display settings, camera.

Everything here is an immutable value; the editor's Document wraps a Design and replaces
objects through commands. Geometry is held as :class:`BSplineCurve` / :class:`BSplineSurface`
values, so a Design is always valid once built.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from typing import Union

import numpy as np

from .curve import BSplineCurve
from .errors import RadiusError, SplineError
from .surface import BSplineSurface

COLOR_PATTERN = re.compile(r"^#[0-9a-fA-F]{6}$")
COLOR_MODES = ("plain", "gaussian", "mean", "checker")
PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")


class DisplayError(SplineError):
    """A display setting breaks its rule (colour, sampling, radius, colour mode)."""


def check_color(color: str, name: str = "color") -> str:
    if not isinstance(color, str) or not COLOR_PATTERN.match(color):
        raise DisplayError(f"{name}: must be a colour '#rrggbb', got {color!r}")
    return color.lower()


@dataclass(frozen=True)
class CurveDisplay:
    """How a curve is drawn. ``tube_radius`` 0 draws a line; ``radii`` (one per control point,
    blended by the curve's own basis functions) override it with a variable tube."""

    color: str = PALETTE[0]
    visible: bool = True
    show_curve: bool = True
    show_polygon: bool = True
    show_points: bool = True
    show_hull: bool = False
    show_knots: bool = True
    samples_per_span: int = 32
    tube_radius: float = 0.0
    radii: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "color", check_color(self.color))
        if not 1 <= int(self.samples_per_span) <= 1024:
            raise DisplayError(f"samples_per_span: must be 1..1024, got {self.samples_per_span}")
        if not (np.isfinite(self.tube_radius) and self.tube_radius >= 0):
            raise RadiusError(f"tube_radius: must be finite and >= 0, got {self.tube_radius}")
        if self.radii is not None:
            radii = tuple(float(r) for r in self.radii)
            for i, r in enumerate(radii):
                if not (np.isfinite(r) and r > 0):
                    raise RadiusError(f"radii[{i}]: must be finite and > 0, got {r}")
            object.__setattr__(self, "radii", radii)


@dataclass(frozen=True)
class SurfaceDisplay:
    """How a surface is drawn."""

    color: str = PALETTE[0]
    visible: bool = True
    show_surface: bool = True
    show_net: bool = True
    show_points: bool = True
    show_hull: bool = False
    show_isolines: bool = False
    show_normals: bool = False
    color_mode: str = "plain"
    samples_per_span: int = 12
    opacity: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "color", check_color(self.color))
        if self.color_mode not in COLOR_MODES:
            raise DisplayError(f"color_mode: must be one of {', '.join(COLOR_MODES)}, "
                               f"got {self.color_mode!r}")
        if not 1 <= int(self.samples_per_span) <= 256:
            raise DisplayError(f"samples_per_span: must be 1..256, got {self.samples_per_span}")
        if not (np.isfinite(self.opacity) and 0 < self.opacity <= 1):
            raise DisplayError(f"opacity: must be in (0, 1], got {self.opacity}")


@dataclass(frozen=True)
class CurveObject:
    name: str
    curve: BSplineCurve
    display: CurveDisplay = field(default_factory=CurveDisplay)

    def __post_init__(self) -> None:
        radii = self.display.radii
        if radii is not None and len(radii) != self.curve.control_points.shape[0]:
            raise RadiusError(f"radii: must have one radius per control point "
                              f"({self.curve.control_points.shape[0]}), got {len(radii)}")

    @property
    def kind(self) -> str:
        return "curve"

    def with_geometry(self, curve: BSplineCurve) -> "CurveObject":
        """Same object with new geometry; per-point radii follow a change of point count."""
        display = self.display
        if display.radii is not None and len(display.radii) != curve.control_points.shape[0]:
            display = replace(display, radii=resample_radii(display.radii,
                                                            curve.control_points.shape[0]))
        return replace(self, curve=curve, display=display)


@dataclass(frozen=True)
class SurfaceObject:
    name: str
    surface: BSplineSurface
    display: SurfaceDisplay = field(default_factory=SurfaceDisplay)

    @property
    def kind(self) -> str:
        return "surface"

    def with_geometry(self, surface: BSplineSurface) -> "SurfaceObject":
        return replace(self, surface=surface)


DesignObject = Union[CurveObject, SurfaceObject]


@dataclass(frozen=True)
class Camera:
    position: tuple[float, float, float]
    focal_point: tuple[float, float, float]
    view_up: tuple[float, float, float]


@dataclass(frozen=True)
class Design:
    objects: tuple[DesignObject, ...] = ()
    camera: Camera | None = None
    description: str = ""   # one line: what the design shows (written only when not empty)

    def names(self) -> list[str]:
        return [o.name for o in self.objects]


def resample_radii(radii: tuple[float, ...], count: int) -> tuple[float, ...]:
    """Radii for a new point count, interpolated along the old ones."""
    old = np.asarray(radii, float)
    return tuple(np.interp(np.linspace(0, 1, count), np.linspace(0, 1, old.size), old).tolist())


def tube_radii(obj: CurveObject, params: np.ndarray) -> np.ndarray:
    """Tube radius at each parameter: the per-point radii blended by the curve's own (rational)
    basis functions, or the constant radius."""
    if obj.display.radii is None:
        return np.full(np.asarray(params).shape[0], obj.display.tube_radius)
    c = obj.curve
    carrier = BSplineCurve(np.column_stack([obj.display.radii, np.zeros(len(obj.display.radii))]),
                           c.degree, knots=None if c.knots_generated else c.knots,
                           weights=c.weights, mode=c.mode)
    return carrier.evaluate(params)[:, 0]
