"""The representable range of a design file, and the checks that need the built geometry.

Every float64 that is finite is not a drawable design: the editor evaluates points, tangents and
second derivatives (normals, curvature colours, tubes), whose size grows like ``|P| / h^k`` for
knot spans ``h``; weights enter as ``w P`` and ``w_max / w_min``; samples cost memory. A design
file is accepted only inside these bounds (README, "Design files: limits"):

* coordinates (control points, camera) and radii: ``|x| <= 1e40`` (a unit normal squares the
  cross product of two tangents, so ``(|P| / h)^4`` must stay finite);
* weights: ``1e-100 <= w <= 1e100`` and, within one object, ``w_max / w_min <= 1e12``;
* knots: ``|t| <= 1e15``; a domain ``t_n - t_p >= 1e-12``; every non-empty knot span at least
  ``1e-12`` of the domain length. The evaluator scales each span's power basis by ``h^k`` and
  the derivative basis by ``1 / h^k`` (k <= 10), so every span must lie within 1e-24..2e15;
  a seeded stress run at these bounds (coordinates 1e40, weight ratios 1e12, degrees 1-10)
  found every point, first and second derivative and surface normal finite;
* at most 1000 objects (the view holds several actors per object);
* samples: a curve draws at most 2^25 points (``spans * samples_per_span + 1``), a surface at most
  2^22 grid points (~100 MB per coordinate array); the sampler itself is not limited, the file is;
* a camera must be finite and in the coordinate range; one that cannot draw (position on the
  focal point, a zero ``view_up`` or one parallel to the view) is kept as written and
  :func:`camera_degeneracy` tells the view to fit the scene instead.

The engine (:mod:`core.geometry.curve`, :mod:`core.geometry.surface`) accepts any finite value; these limits belong
to the file format, so a file another program wrote either draws or is refused naming its field.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from core.geometry.direction import Direction

from .model import CurveObject, DesignObject, PointObject

MAX_COORDINATE = 1e40
MAX_KNOT = 1e15
MIN_WEIGHT, MAX_WEIGHT, MAX_WEIGHT_RATIO = 1e-100, 1e100, 1e12
MIN_DOMAIN = 1e-12
MIN_SPAN_RATIO = 1e-12
MAX_CURVE_SAMPLES = 2**25
MAX_OBJECTS = 1000                  # the scene holds a few actors per object
MAX_SURFACE_SAMPLES = 2**22
LIMITS_NOTE = "the representable range of a design, README 'Design files: limits'"


def knot_span_errors(direction: Direction, path: str) -> list[str]:
    """A domain long enough and no non-empty span shorter than MIN_SPAN_RATIO of it."""
    low, high = direction.domain
    length = high - low
    if length < MIN_DOMAIN:
        return [f"{path}: the domain [{low:g}, {high:g}] is shorter than {MIN_DOMAIN:g} ({LIMITS_NOTE})"]
    gaps = np.diff(direction.knots)
    tiny = np.flatnonzero((gaps > 0) & (gaps < MIN_SPAN_RATIO * length))
    if tiny.size:
        i = int(tiny[0])
        return [f"{path}[{i + 1}]: the knot span t[{i + 1}] - t[{i}] = {gaps[i]:g} is shorter than "
                f"{MIN_SPAN_RATIO:g} of the domain length {length:g} ({LIMITS_NOTE}); merge the knots or "
                f"space them apart"]
    return []


def weight_ratio_errors(weights: np.ndarray, path: str) -> list[str]:
    low, high = float(weights.min()), float(weights.max())
    if high > MAX_WEIGHT_RATIO * low:
        return [f"{path}: the largest weight {high:g} is more than {MAX_WEIGHT_RATIO:g} times the smallest "
                f"{low:g} ({LIMITS_NOTE})"]
    return []


def spans_in_domain(direction: Direction) -> int:
    low, high = direction.domain
    t = direction.knots
    return max(int(np.unique(t[(t >= low) & (t <= high)]).size) - 1, 1)


def sample_count_errors(obj: DesignObject, path: str) -> list[str]:
    if isinstance(obj, PointObject):
        return []
    per = obj.display.samples_per_span
    if isinstance(obj, CurveObject):
        count, cap, what = spans_in_domain(obj.curve.direction) * per + 1, MAX_CURVE_SAMPLES, "curve"
    else:
        u, v = obj.surface.directions
        count = (spans_in_domain(u) * per + 1) * (spans_in_domain(v) * per + 1)
        cap, what = MAX_SURFACE_SAMPLES, "surface"
    if count > cap:
        return [f"{path}.display.samples_per_span: {per} samples per span make {count:,} points, more than "
                f"the {cap:,} a {what} may draw ({LIMITS_NOTE}); use fewer samples per span"]
    return []


def object_limit_errors(obj: DesignObject, path: str) -> list[str]:
    """Every range rule that needs the built object (knots may be generated)."""
    if isinstance(obj, PointObject):
        return []                              # its location was checked when it was read
    if isinstance(obj, CurveObject):
        errors = knot_span_errors(obj.curve.direction, f"{path}.knots")
        errors += weight_ratio_errors(obj.curve.weights, f"{path}.weights")
    else:
        errors = [e for i, d in enumerate(obj.surface.directions) for e in knot_span_errors(d, f"{path}.knots[{i}]")]
        errors += weight_ratio_errors(obj.surface.weights, f"{path}.weights")
    return errors + sample_count_errors(obj, path)


def camera_errors(camera: dict[str, Any]) -> list[str]:
    """A camera the file may hold: three finite vectors in range. A degenerate one (see
    :func:`camera_degeneracy`) is kept as written, the view falls back to a fitted one."""
    for key in ("position", "focal_point", "view_up"):
        try:
            vector = np.array(camera[key], dtype=float)
        except OverflowError:
            vector = np.full(3, np.inf)
        if not (np.isfinite(vector).all() and np.abs(vector).max() <= MAX_COORDINATE):
            return [f"camera.{key}: must be finite numbers of at most {MAX_COORDINATE:g} ({LIMITS_NOTE}), "
                    f"got {vector.tolist()}"]
    return []


def camera_degeneracy(position: Any, focal_point: Any, view_up: Any) -> str | None:
    """Why a (finite) camera cannot draw, or None: no view direction, a zero ``view_up`` or one
    parallel to the view. A view given such a camera must fit the scene instead."""
    view = np.asarray(focal_point, float) - np.asarray(position, float)
    up = np.asarray(view_up, float)
    if not np.linalg.norm(view) > 0:
        return "camera.focal_point: equals camera.position (there is no view direction)"
    if not np.linalg.norm(up) > 0:
        return "camera.view_up: is the zero vector"
    if np.linalg.norm(np.cross(view / np.linalg.norm(view), up / np.linalg.norm(up))) < 1e-9:
        return "camera.view_up: is parallel to the view direction (focal_point - position)"
    return None


def drawable_camera(camera: Any) -> Any:
    """``camera`` (a :class:`core.design.model.Camera`) if it can draw, else None (fit the view)."""
    if camera is None or camera_degeneracy(camera.position, camera.focal_point, camera.view_up):
        return None
    return camera
