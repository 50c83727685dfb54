"""The design document as plain data: named curves, surfaces and points, display settings, camera.

Everything here is an immutable value; the editor's Document wraps a Design and replaces
objects through commands. Geometry is held as :class:`BSplineCurve` / :class:`BSplineSurface`
values, so a Design is always valid once built.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from typing import Any, Sequence, Union

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.errors import RadiusError, SplineError, WeightError
from core.geometry.curve import BSplineCurve
from core.geometry.direction import Direction
from core.geometry.points import pad3
from core.geometry.surface import BSplineSurface
from core.trim.model import TrimLoop, TrimmedSurface

from .radii import resample_radii
from .radii import tube_radii as tube_radii  # re-exported: the views blend a tube's radii with it

#: a control point of an object: an index on a curve, an (i, j) pair on a surface
PointKey = Union[int, tuple[int, int]]

COLOR_PATTERN = re.compile(r"^#[0-9a-fA-F]{6}$")
COLOR_MODES = ("plain", "gaussian", "mean", "checker", "zebra")
PALETTE = ("#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")


def following_colour(colour: str) -> str:
    """The palette colour after ``colour`` (the first one for a colour not in the palette, the
    second when that would be ``colour`` itself): a split's second half is told apart by it."""
    following = PALETTE[(PALETTE.index(colour) + 1) % len(PALETTE)] if colour in PALETTE else PALETTE[0]
    return PALETTE[1] if following == colour else following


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

    @property
    def geometry(self) -> BSplineCurve:
        return self.curve

    @property
    def directions(self) -> tuple[Direction]:
        """The parametric directions (one for a curve: axis 0)."""
        return (self.curve.direction,)

    def with_geometry(self, curve: BSplineCurve) -> "CurveObject":
        """Same object with new geometry; per-point radii follow a change of point count."""
        display = self.display
        if display.radii is not None and len(display.radii) != curve.control_points.shape[0]:
            display = replace(display, radii=resample_radii(display.radii,
                                                            curve.control_points.shape[0]))
        return replace(self, curve=curve, display=display)

    # -- the control points, as every object kind answers them (keys are indices)
    def points3d(self) -> NDArray[np.float64]:
        """The user's control points as (n, 3) rows (2-D curves in z = 0)."""
        return pad3(self.curve.control_points)

    def flat_weights(self) -> NDArray[np.float64]:
        return np.asarray(self.curve.weights, float)

    def key_of(self, flat: int) -> int:
        return int(flat)

    def flat_of(self, key: Any) -> int:
        return _checked_index(key, self.curve.control_points.shape[0], "point")

    def with_points(self, keys: Sequence[Any], xyz: ArrayLike) -> "CurveObject":
        """Move the points ``keys`` to the rows of ``xyz`` (z is dropped on 2-D curves)."""
        c = self.curve
        pts = np.array(c.control_points, float)
        rows = [self.flat_of(k) for k in keys]
        pts[rows] = np.asarray(xyz, float).reshape(len(rows), -1)[:, : c.dimension]
        return self.with_geometry(c.with_control_points(pts))

    def with_point_weights(self, keys: Sequence[Any], weights: ArrayLike) -> "CurveObject":
        w = np.array(self.curve.weights, float)
        w[[self.flat_of(k) for k in keys]] = _checked_weights(weights, keys, lambda k: f"weights[{int(k)}]")
        return self.with_geometry(self.curve.with_weights(w))

    def describe(self, key: Any) -> str:
        return f"point {int(key)}"


@dataclass(frozen=True)
class SurfaceObject:
    name: str
    surface: BSplineSurface
    display: SurfaceDisplay = field(default_factory=SurfaceDisplay)

    @property
    def kind(self) -> str:
        return "surface"

    @property
    def geometry(self) -> BSplineSurface:
        return self.surface

    @property
    def directions(self) -> tuple[Direction, Direction]:
        return self.surface.directions

    def with_geometry(self, surface: BSplineSurface) -> "SurfaceObject":
        return replace(self, surface=surface)

    # -- the control points, as every object kind answers them (keys are (i, j) pairs)
    def points3d(self) -> NDArray[np.float64]:
        """The net as (nu * nv, 3) rows, row-major (u index first)."""
        return np.asarray(self.surface.control_net, float).reshape(-1, 3)

    def flat_weights(self) -> NDArray[np.float64]:
        return np.asarray(self.surface.weights, float).reshape(-1)

    def key_of(self, flat: int) -> tuple[int, int]:
        i, j = divmod(int(flat), self.surface.control_net.shape[1])
        return int(i), int(j)

    def flat_of(self, key: Any) -> int:
        nu, nv = self.surface.control_net.shape[:2]
        try:
            i, j = key
        except (TypeError, ValueError):
            raise PointKeyError(f"point: a surface point is an (i, j) pair, got {key!r}") from None
        return _checked_index(i, nu, "point row") * nv + _checked_index(j, nv, "point column")

    def with_points(self, keys: Sequence[Any], xyz: ArrayLike) -> "SurfaceObject":
        net = np.array(self.surface.control_net, float)
        flat = net.reshape(-1, 3)
        flat[[self.flat_of(k) for k in keys]] = np.asarray(xyz, float).reshape(len(keys), 3)
        return self.with_geometry(self.surface.with_control_net(net))

    def with_point_weights(self, keys: Sequence[Any], weights: ArrayLike) -> "SurfaceObject":
        w = np.array(self.surface.weights, float)
        field = lambda k: f"weights[{int(k[0])}][{int(k[1])}]"  # noqa: E731
        w.reshape(-1)[[self.flat_of(k) for k in keys]] = _checked_weights(weights, keys, field)
        return self.with_geometry(self.surface.with_weights(w))

    def describe(self, key: Any) -> str:
        i, j = key
        return f"point ({int(i)}, {int(j)})"


@dataclass(frozen=True)
class TrimmedSurfaceObject(SurfaceObject):
    """A surface with its trim loops (:class:`core.trim.model.TrimmedSurface`): the control
    points edit the surface and the loops follow in (u, v); a new domain maps them onto it."""

    outer: TrimLoop | None = None
    inner: tuple[TrimLoop, ...] = ()
    trimmed: TrimmedSurface = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        from core.trim.model import TrimError

        if self.outer is None:
            raise TrimError("outer: a trimmed surface needs its outer loop")
        object.__setattr__(self, "inner", tuple(self.inner))
        object.__setattr__(self, "trimmed", TrimmedSurface(self.surface, self.outer, self.inner))

    def with_geometry(self, surface: BSplineSurface) -> "TrimmedSurfaceObject":
        mapped = self.trimmed.with_surface(surface)
        return replace(self, surface=surface, outer=mapped.outer, inner=mapped.inner)

    def with_trim(self, trimmed: TrimmedSurface) -> "TrimmedSurfaceObject":
        return replace(self, surface=trimmed.surface, outer=trimmed.outer, inner=trimmed.inner)


def trimmed_object(obj: SurfaceObject, trimmed: TrimmedSurface) -> TrimmedSurfaceObject:
    """The object ``obj`` (trimmed or not) with the surface and loops of ``trimmed``."""
    return TrimmedSurfaceObject(obj.name, trimmed.surface, obj.display, trimmed.outer, trimmed.inner)


def untrimmed_object(obj: SurfaceObject) -> SurfaceObject:
    """The object with its whole surface (Untrim all)."""
    return SurfaceObject(obj.name, obj.surface, obj.display)


class PointLocationError(SplineError):
    """A point object's location that is not three finite coordinates."""


@dataclass(frozen=True)
class PointDisplay:
    """How a point object is drawn: a round dot in its colour."""

    color: str = PALETTE[0]
    visible: bool = True

    def __post_init__(self) -> None:
        object.__setattr__(self, "color", check_color(self.color))

    show_points = property(lambda self: True, doc="The dot is the object: shown whenever it is visible.")


@dataclass(frozen=True)
class PointObject:
    """A named point in space (Rhino's point object): a location and how it is drawn. It answers
    the control point questions with its one point (key 0, weight 1), as the others do."""

    name: str
    location: tuple[float, float, float]
    display: PointDisplay = field(default_factory=PointDisplay)

    def __post_init__(self) -> None:
        try:
            xyz = np.asarray(self.location, float).reshape(-1)
        except (TypeError, ValueError):
            raise PointLocationError(f"location: must be 3 numbers (x, y, z), got {self.location!r}") from None
        if xyz.shape != (3,) or not np.isfinite(xyz).all():
            raise PointLocationError(f"location: must be 3 finite numbers (x, y, z), got {xyz.tolist()}")
        object.__setattr__(self, "location", tuple(float(c) for c in xyz))

    kind = "point"                    # a class attribute, not a field

    @property
    def geometry(self) -> Any:        # the location; Any: callers narrow by len(directions) first
        return self.location

    def with_geometry(self, location: Any) -> "PointObject":
        return self.with_location(location)

    @property
    def directions(self) -> tuple[()]:
        """None: ``len(directions)`` tells points, curves and surfaces apart (and mypy follows it)."""
        return ()

    def points3d(self) -> NDArray[np.float64]:
        return np.array([self.location])

    def flat_weights(self) -> NDArray[np.float64]:
        return np.ones(1)

    def key_of(self, flat: int) -> int:
        return int(flat)

    def flat_of(self, key: Any) -> int:
        return _checked_index(key, 1, "point")

    def with_location(self, xyz: ArrayLike) -> "PointObject":
        return replace(self, location=tuple(np.asarray(xyz, float).reshape(-1).tolist()))

    def with_points(self, keys: Sequence[Any], xyz: ArrayLike) -> "PointObject":
        checked = [self.flat_of(k) for k in keys]                       # only key 0
        return self.with_location(np.asarray(xyz, float).reshape(-1, 3)[-1]) if checked else self

    def with_point_weights(self, keys: Sequence[Any], weights: ArrayLike) -> "PointObject":
        raise WeightError("weight: a point object has no weight (only curves and surfaces do)")

    def describe(self, key: Any) -> str:
        return "the point"


DesignObject = Union[CurveObject, SurfaceObject, PointObject]


class PointKeyError(SplineError):
    """A control point key that the object does not have."""


def _checked_index(value: Any, count: int, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or not 0 <= int(value) < count:
        raise PointKeyError(f"{name}: must be an index 0..{count - 1}, got {value!r}")
    return int(value)


def _checked_weights(weights: ArrayLike, keys: Sequence[Any], field: Any) -> NDArray[np.float64]:
    w = np.broadcast_to(np.asarray(weights, float), (len(keys),))
    for key, value in zip(keys, w):
        if not (np.isfinite(value) and value > 0):
            raise WeightError(f"{field(key)}: must be finite and > 0, got {value}")
    return w


# -- questions every object kind answers the same way, written once
def with_display(obj: DesignObject, **changes: Any) -> DesignObject:
    """The object with some display settings changed (validated by its display class)."""
    display: Any = obj.display
    return replace(obj, display=replace(display, **changes))



def point_of(obj: DesignObject, key: PointKey) -> NDArray[np.float64]:
    return obj.points3d()[obj.flat_of(key)]


def weight_of(obj: DesignObject, key: PointKey) -> float:
    return float(obj.flat_weights()[obj.flat_of(key)])


def with_point(obj: DesignObject, key: PointKey, xyz: ArrayLike) -> DesignObject:
    return obj.with_points([key], np.asarray(xyz, float)[None])


def with_weight(obj: DesignObject, key: PointKey, weight: float) -> DesignObject:
    return obj.with_point_weights([key], [weight])


def same_structure(a: DesignObject, b: DesignObject) -> bool:
    """True when only control point coordinates or weights differ, so cached bases stay valid."""
    if type(a) is not type(b):
        return False
    da, db = a.directions, b.directions
    return all(x.same_as(y) and x.n_user == y.n_user for x, y in zip(da, db)) and \
        a.points3d().shape == b.points3d().shape


def moved_keys(old: DesignObject, new: DesignObject) -> list[Any] | None:
    """The control points whose position or weight differ between two values of one object,
    or None when the structure (degree, knots, mode, counts) differs."""
    if not same_structure(old, new):
        return None
    changed = np.any(old.points3d() != new.points3d(), axis=1) | (old.flat_weights() != new.flat_weights())
    return [new.key_of(int(f)) for f in np.flatnonzero(changed)]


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

