"""The gumball's handles and what a drag on each means, as Rhino's gumball has them:
an arrow per world axis (move along it), a quarter ring per axis between the other two arrows
(rotate about it) and a box on each arrow's shaft (scale along it; Shift: all three alike).

Everything here is geometry: the handles' world polylines for a centre and an arrow length, the
handle under a display pixel, and the 4 × 4 affine map a gesture asks for (through
:mod:`core.transforms`, so the preview and the committed edit are the same exact map). The drag
itself, the drawing and the undo step are in :mod:`app.interaction.gumball`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from app.scene.projection import axis_target, display_ray, ray_plane, world_to_display
from core.transforms import rotation_matrix, scale_matrix, translation_matrix

PICK_PIXELS = 8.0
#: the rings' radius and the boxes' place on the shaft, as shares of the arrow's length
RING_SHARE, BOX_SHARE, BOX_SIZE = 0.75, 0.5, 0.09
#: the rings run between the other two arrows, clear of both (degrees of the quarter)
RING_FROM, RING_TO, RING_SAMPLES = 12.0, 78.0, 25
#: Ctrl's steps for a rotation (degrees) and a scale factor
ANGLE_STEP, SCALE_STEP = 15.0, 0.1
#: a scale factor closer to zero than this is not applied (a zero scale is refused)
SMALLEST_FACTOR = 1e-3
KINDS = ("move", "rotate", "scale")
#: a ring is hidden (and not picked) when its plane is this close to edge-on (|cos| of the view
#: direction and its axis below it); an arrow and its box when it points this closely at the viewer
EDGE_ON, END_ON = 0.2, 0.98


@dataclass(frozen=True)
class Handle:
    kind: str          # "move", "rotate" or "scale"
    axis: int          # 0, 1, 2: x, y, z

    @property
    def name(self) -> str:
        return f"gumball-{self.kind}-{'xyz'[self.axis]}"


HANDLES = tuple(Handle(kind, axis) for kind in KINDS for axis in range(3))


def ring_axes(axis: int) -> tuple[np.ndarray, np.ndarray]:
    """The two unit vectors spanning the ring of ``axis`` (the next axes, right-handed)."""
    eye = np.eye(3)
    return eye[(axis + 1) % 3], eye[(axis + 2) % 3]


@dataclass(frozen=True)
class View:
    """What the handles need of the camera: the direction it looks along and its right and up
    vectors (the boxes face the viewer), all unit world vectors."""

    direction: np.ndarray
    right: np.ndarray
    up: np.ndarray

    @classmethod
    def of(cls, renderer: Any) -> "View":
        camera = renderer.GetActiveCamera()
        direction = np.array(camera.GetFocalPoint(), float) - np.array(camera.GetPosition(), float)
        direction /= np.linalg.norm(direction)
        up = np.array(camera.GetViewUp(), float)
        right = np.cross(direction, up)
        right /= np.linalg.norm(right)
        return cls(direction, right, np.cross(right, direction))

    def shows(self, handle: Handle) -> bool:
        """Whether a handle is drawn and picked in this view: not a ring seen edge-on, not an
        arrow or a box pointing at the viewer."""
        c = abs(float(self.direction[handle.axis]))
        return c >= EDGE_ON if handle.kind == "rotate" else c <= END_ON


def polyline(handle: Handle, centre: np.ndarray, length: float, view: View) -> np.ndarray:
    """World points (n × 3) of a handle drawn at ``centre`` with arrows of ``length`` in ``view``."""
    e = np.eye(3)[handle.axis]
    if handle.kind == "move":
        return np.array([centre, centre + length * e])
    if handle.kind == "rotate":
        a, b = ring_axes(handle.axis)
        t = np.radians(np.linspace(RING_FROM, RING_TO, RING_SAMPLES))
        return centre + RING_SHARE * length * (np.cos(t)[:, None] * a + np.sin(t)[:, None] * b)
    a, b = view.right, view.up             # a square on the shaft, facing the viewer
    middle = centre + BOX_SHARE * length * e
    h = 0.5 * BOX_SIZE * length
    corners = [middle + h * (sa * a + sb * b) for sa, sb in ((-1, -1), (1, -1), (1, 1), (-1, 1), (-1, -1))]
    return np.array(corners)


def _polyline_distance(p: np.ndarray, screen: np.ndarray) -> float:
    a, b = screen[:-1], screen[1:]
    ab = b - a
    length2 = np.einsum("ij,ij->i", ab, ab)
    s = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.where(length2 > 0, length2, 1.0), 0.0, 1.0)
    return float(np.min(np.linalg.norm(a + s[:, None] * ab - p, axis=1)))


def hit(renderer: Any, x: float, y: float, centre: np.ndarray, length: float) -> Handle | None:
    """The shown handle under display pixel (x, y): the nearest within :data:`PICK_PIXELS`; a box
    (drawn over its shaft) wins over its arrow when the press is on it."""
    p = np.array([x, y], float)
    view = View.of(renderer)
    best: tuple[float, Handle] | None = None
    for handle in (h for h in HANDLES if view.shows(h)):
        screen = world_to_display(renderer, polyline(handle, centre, length, view))
        d = _polyline_distance(p, screen)
        if handle.kind == "scale":
            inside = bool(np.all(p >= screen.min(axis=0) - 2) and np.all(p <= screen.max(axis=0) + 2))
            d = -1.0 if inside else d            # on the box: before the shaft under it
        if d <= PICK_PIXELS and (best is None or d < best[0]):
            best = (d, handle)
    return None if best is None else best[1]


def _axis_s(renderer: Any, x: float, y: float, centre: np.ndarray, axis: int) -> float:
    return float((axis_target(renderer, x, y, centre, axis) - centre)[axis])


def _ring_angle(renderer: Any, x: float, y: float, centre: np.ndarray, axis: int) -> float | None:
    """The angle about ``axis`` of the point where the cursor's ray meets the ring's plane."""
    origin, direction = display_ray(renderer, x, y)
    e = np.eye(3)[axis]
    if abs(float(direction @ e)) < 1e-6:           # the plane edge-on: no angle to read
        return None
    v = ray_plane(origin, direction, centre, e) - centre
    a, b = ring_axes(axis)
    if float(np.hypot(v @ a, v @ b)) == 0.0:
        return None
    return float(np.arctan2(v @ b, v @ a))


@dataclass
class Gesture:
    """One drag on a handle: where it started and the map it asks for now."""

    handle: Handle
    centre: np.ndarray
    start: float                   # the axis parameter (move, scale) or ring angle (rotate) at the press
    value: float = 0.0             # the offset, angle (radians, unwrapped) or factor now
    last: float = 0.0              # the ring angle of the last move (unwrapping)
    uniform: bool = False          # a scale on all three axes (Shift at the press)
    step: float = 1.0              # Ctrl's step of a move (the design's snapping step)
    raw: float = 0.0               # the unrounded angle of a rotation

    @classmethod
    def begin(cls, renderer: Any, handle: Handle, x: float, y: float, centre: np.ndarray,
              uniform: bool) -> "Gesture | None":
        if handle.kind == "rotate":
            angle = _ring_angle(renderer, x, y, centre, handle.axis)
            return None if angle is None else cls(handle, centre, angle, 0.0, angle)
        s = _axis_s(renderer, x, y, centre, handle.axis)
        if handle.kind == "scale" and abs(s) < 1e-12:
            return None
        return cls(handle, centre, s, 1.0 if handle.kind == "scale" else 0.0, uniform=uniform)

    def update(self, renderer: Any, x: float, y: float, stepped: bool) -> None:
        """Read the cursor at (x, y); ``stepped`` (Ctrl) rounds to whole steps."""
        kind, axis = self.handle.kind, self.handle.axis
        if kind == "rotate":
            angle = _ring_angle(renderer, x, y, self.centre, axis)
            if angle is None:
                return
            delta = (angle - self.last + np.pi) % (2 * np.pi) - np.pi
            self.last, raw = angle, self.raw + delta
            self.raw = raw
            self.value = float(np.radians(np.round(np.degrees(raw) / ANGLE_STEP) * ANGLE_STEP)) if stepped else raw
            return
        s = _axis_s(renderer, x, y, self.centre, axis)
        if kind == "move":
            offset = s - self.start
            self.value = float(np.round(offset / self.step) * self.step) if stepped else offset
            return
        factor = s / self.start
        if stepped:
            factor = float(np.round(factor / SCALE_STEP) * SCALE_STEP)
        if abs(factor) >= SMALLEST_FACTOR:
            self.value = float(factor)

    def matrix(self) -> np.ndarray:
        """The 4 × 4 map of the gesture so far (about the centre for rotations and scales)."""
        e = np.eye(3)[self.handle.axis]
        if self.handle.kind == "move":
            return translation_matrix(self.value * e)
        if self.handle.kind == "rotate":
            return rotation_matrix(e, self.value, self.centre)
        factors = np.full(3, self.value) if self.uniform else np.where(e > 0, self.value, 1.0)
        return scale_matrix(factors, self.centre)

    def is_identity(self) -> bool:
        return self.value == (1.0 if self.handle.kind == "scale" else 0.0)

    def describe(self) -> str:
        """The undo text: "Gumball rotate about Z by 30°" and so on."""
        name = "XYZ"[self.handle.axis]
        if self.handle.kind == "move":
            return f"Gumball move along {name} by {self.value:.4g}"
        if self.handle.kind == "rotate":
            return f"Gumball rotate about {name} by {np.degrees(self.value):.4g}°"
        return f"Gumball scale {'uniformly' if self.uniform else name} by {self.value:.4g}"
