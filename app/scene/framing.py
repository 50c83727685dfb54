"""Frame what is drawn: the camera's focal point, distance (perspective) or parallel scale
moved so that the points' projection fills the view up to a margin.

VTK's ``ResetCamera(bounds)`` fits the bounding *sphere* of the bounding box, so a flat or
elongated drawing seen obliquely fills half the view or less. This fit works in the camera's own
screen axes instead, as Rhino's Zoom Extents and Blender's View All (Home) do: for a point at
depth ``d`` behind the focal plane and ``h`` from the view's centre line, a perspective camera
at distance ``D`` shows it when ``h <= (D + d) tan(angle / 2)``; the least such ``D`` over all
points (and both screen axes) is the distance. The view direction and view-up are kept.
"""
from __future__ import annotations

from typing import Any

import numpy as np

MARGIN = 1.08            # the drawing fills 1 / MARGIN of the limiting screen axis


def frame_points(camera: Any, points: np.ndarray, aspect: float, margin: float = MARGIN) -> bool:
    """Move ``camera`` (a ``vtkCamera``) to frame ``points`` (n, 3) in a view ``aspect`` =
    width / height; False (camera unchanged) when the points span no area on the screen or the
    view has no size yet."""
    if not aspect > 0:
        return False
    position, focal = np.array(camera.GetPosition()), np.array(camera.GetFocalPoint())
    forward = focal - position
    forward /= np.linalg.norm(forward)
    up = np.array(camera.GetViewUp(), float)
    up -= forward * (up @ forward)
    up /= np.linalg.norm(up)
    right = np.cross(forward, up)
    x, y, depth = points @ right, points @ up, points @ forward
    cx, cy = (x.min() + x.max()) / 2, (y.min() + y.max()) / 2
    half_w, half_h = (x.max() - x.min()) / 2 * margin, (y.max() - y.min()) / 2 * margin
    if max(half_w, half_h) <= 1e-12 * max(1.0, float(np.abs(points).max())):
        return False
    centre_depth = (depth.min() + depth.max()) / 2
    new_focal = cx * right + cy * up + centre_depth * forward
    if camera.GetParallelProjection():
        camera.SetParallelScale(max(half_h, half_w / aspect))
        distance = float(np.linalg.norm(focal - position))
    else:
        tan_half = np.tan(np.radians(camera.GetViewAngle()) / 2)
        ahead = depth - centre_depth                        # behind the focal plane: > 0
        need = np.maximum(np.abs(y - cy) * margin / tan_half, np.abs(x - cx) * margin / (tan_half * aspect))
        distance = float(np.max(need - ahead))
        distance = max(distance, float(np.max(-ahead)) * 1.01 + 1e-9)   # every point in front of the eye
    camera.SetFocalPoint(*new_focal)
    camera.SetPosition(*(new_focal - distance * forward))
    camera.SetViewUp(*up)
    return True
