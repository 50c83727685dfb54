"""Frame what is drawn: the camera's eye and focal point (perspective) or its parallel scale moved
so that the points' projection fills the view up to a margin, centred.

VTK's ``ResetCamera(bounds)`` fits the bounding *sphere* of the bounding box, so a flat or
elongated drawing seen obliquely fills half the view or less. This fit works in the camera's own
screen axes instead, as Rhino's Zoom Extents and Blender's View All (Home) do, keeping the view
direction and view-up. In camera coordinates (x right, y up, z along the view) a perspective eye
at (ex, ey, ez) shows a point when ``|x - ex| <= t (z - ez)`` and ``|y - ey| <= s (z - ez)``,
``t`` and ``s`` the tangents of the half angles (the margin taken off). The left and right
frustum planes touch the drawing when ``ex + t ez = min(x + t z)`` and ``ex - t ez = max(x - t z)``,
which gives the eye's ``ex`` and its nearest ``ez`` exactly, and the same for ``y``; the axis that
needs the eye farther back limits, and the other is centred between its own planes.

A share of the view's width can be kept free on the right (``reserve``: where the colour bar of a
curvature view stands, :mod:`.colour_bar`): the drawing is then fitted into the rest, the planes
of the horizontal axis at screen tangents ``a < b`` instead of ``-t, t`` (``ex - a ez = min(x - a z)``,
``ex - b ez = max(x - b z)``), and centred between them.
"""
from __future__ import annotations

from typing import Any

import numpy as np

MARGIN = 1.08            # the drawing fills 1 / MARGIN of the limiting screen axis


def _axes(camera: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The camera's right, up and forward unit vectors (view-up made square to the view)."""
    forward = np.array(camera.GetFocalPoint(), float) - np.array(camera.GetPosition(), float)
    forward /= np.linalg.norm(forward)
    up = np.array(camera.GetViewUp(), float)
    up -= forward * (up @ forward)
    up /= np.linalg.norm(up)
    return np.cross(forward, up), up, forward


def _centred(x: np.ndarray, z: np.ndarray, eye_depth: float, middle: float = 0.0) -> float:
    """The eye's offset ``e`` along one screen axis that centres the points on the screen seen
    from depth ``eye_depth``: their screen coordinates ``(x - e) / (z - eye_depth)`` reach as far
    on both sides. The sum of the largest and the smallest falls as ``e`` grows, so bisection finds
    the root (to the last bit: 80 halvings of a bracket a few times the drawing wide). For the axis
    that limits the fit this is the exact touch of both frustum planes; for the other, the
    planes' midpoint (which assumed its own, nearer eye) would leave one margin wider. With
    ``middle`` (a screen tangent) the points are centred on it instead of on the screen's centre."""
    depth = z - eye_depth

    def excess(e: float) -> float:
        screen = (x - e) / depth
        return float(screen.max() + screen.min() - 2 * middle)

    span = float(np.ptp(x)) + 1.0 + abs(middle) * float(np.abs(depth).max())
    lo, hi = float(x.min()) - span, float(x.max()) + span
    for _ in range(80):
        mid = (lo + hi) / 2
        if excess(mid) > 0:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def frame_points(camera: Any, points: np.ndarray, aspect: float, margin: float = MARGIN,
                 reserve: float = 0.0) -> bool:
    """Move ``camera`` (a ``vtkCamera``) to frame ``points`` (n, 3) in a view ``aspect`` =
    width / height, leaving the share ``reserve`` (0 <= reserve < 1) of the view's width free on
    the right; False (camera unchanged) when the points span no area on the screen or the view has
    no size yet."""
    if not aspect > 0:
        return False
    reserve = min(max(float(reserve), 0.0), 0.9)
    used = 1.0 - reserve                             # the share of the width the drawing may fill
    points = np.asarray(points, float)
    points = points[np.isfinite(points).all(axis=1)]
    if len(points) == 0:
        return False
    right, up, forward = _axes(camera)
    x, y, z = points @ right, points @ up, points @ forward
    if max(np.ptp(x), np.ptp(y)) <= 1e-12 * max(1.0, float(np.abs(points).max())):
        return False
    middle = (z.min() + z.max()) / 2                 # the focal point's depth: the drawing's middle
    if camera.GetParallelProjection():
        scale = margin * max(np.ptp(y), np.ptp(x) / (aspect * used)) / 2
        camera.SetParallelScale(scale)
        # the half width seen is scale * aspect; the free part's middle lies reserve of it left of the centre
        ex, ey = (x.min() + x.max()) / 2 + reserve * scale * aspect, (y.min() + y.max()) / 2
        distance = float(np.linalg.norm(np.array(camera.GetFocalPoint()) - np.array(camera.GetPosition())))
        eye_depth = min(middle - distance, float(z.min()) - 1e-3 * max(np.ptp(x), np.ptp(y)))
    else:
        full = np.tan(np.radians(camera.GetViewAngle()) / 2)            # vertical half angle
        s = full / margin
        centre = -reserve * full * aspect                 # the middle of the free part, as a tangent
        t = used * full * aspect / margin                 # its half width, with margin
        a, b = centre - t, centre + t
        lo_x, hi_x = float(np.min(x - a * z)), float(np.max(x - b * z))
        lo_y, hi_y = float(np.min(y + s * z)), float(np.max(y - s * z))
        eye_depth = min((lo_x - hi_x) / (b - a), (lo_y - hi_y) / (2 * s))   # the axis needing it farther back
        eye_depth = min(eye_depth, float(z.min()) - 1e-6 * max(np.ptp(x), np.ptp(y)))   # every point ahead
        ex, ey = _centred(x, z, eye_depth, centre), _centred(y, z, eye_depth)   # even margins on the screen
    eye = ex * right + ey * up + eye_depth * forward
    focal = ex * right + ey * up + max(middle, eye_depth + 1e-9) * forward
    camera.SetPosition(*eye)
    camera.SetFocalPoint(*focal)
    camera.SetViewUp(*up)
    return True
