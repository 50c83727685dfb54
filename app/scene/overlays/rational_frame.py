"""Where the rational view's homogeneous space stands in the model, and its legend.

The overlay's meshes are in homogeneous coordinates (w x, w y, w), the projection centre at their
origin. Drawn as they are, that centre is the model's origin, in the curve's own plane, and in
top view the whole cone lies flat on the screen. The actors are therefore placed by the affine
map E(x, y, w) = (x, y, 0) + (1 - w) A (a 4 x 4 user matrix, the meshes unchanged): the plane
w = 1 is the curve's own plane z = 0 (its image there is the curve itself), the centre w = 0 is
the apex A, and a weighted point P^w = w (P, 1) lands at A + w (P - A), on the ray from the apex
through P. Central projection commutes with this map (it is linear in (x, y, w) up to the
translation that moves the centre to A), so the picture is the same construction.

The apex stands off the plane by half the curve's size on the camera's side (the rays and the
cone in front of the ground grid), over the curve's centre, tilted toward the bottom of the view
by as much as the view looks along the plane's normal, so the cone keeps its depth in top view
too; it is chosen again only when the camera turns until the apex direction nearly points at the
eye, so orbiting the view does not make it swing.
"""
from __future__ import annotations

import numpy as np
from vtkmodules.vtkCommonMath import vtkMatrix4x4

from .label_atlas import LabelAtlas

#: the apex's height over the plane, as a share of the curve's extent
APEX_HEIGHT = 0.5
#: an apex direction whose screen length (sine to the view direction) falls below this is replaced
VISIBLE_SINE = 0.35
LEGEND_FONT = 12
LEGEND_LINE = 17          # pixels from one legend line to the next
LEGEND_MARGIN = 8
LEGEND_PADDING = 1        # pixels of the light box around each line's text
LEGEND_OPACITY = 0.7


def apex_direction(view: np.ndarray, view_up: np.ndarray) -> np.ndarray:
    """Unit direction from the curve's plane (z = 0) to the apex for a camera looking along
    ``view`` with ``view_up``: the plane's normal on the camera's side, tilted toward the bottom
    of the screen by the share of the view that looks along the normal."""
    normal = np.array([0.0, 0.0, 1.0])
    along = float(view @ normal)
    if along > 0:                                  # the camera is below the plane: the apex too
        normal = -normal
        along = -along
    down = -(view_up - (view_up @ normal) * normal)
    down_length = np.linalg.norm(down)
    if down_length < 1e-9:                         # view up along the normal: the plane's own "down"
        down = -np.array([view[0], view[1], 0.0])
        down_length = np.linalg.norm(down)
    down = down / down_length if down_length > 1e-9 else np.array([0.0, -1.0, 0.0])
    direction = normal + 1.5 * along * along * down
    return direction / np.linalg.norm(direction)


def visible_sine(direction: np.ndarray, view: np.ndarray) -> float:
    """How much of ``direction`` the screen shows: the sine of its angle to the view direction."""
    return float(np.linalg.norm(np.cross(direction, view)))


def apex_for(points: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """The apex over the centre of ``points`` (the curve's control points, z = 0)."""
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.0])
    size = max(float(np.max(hi[:2] - lo[:2])), 1e-9)
    return centre + APEX_HEIGHT * size * direction


def embedding(apex: np.ndarray) -> vtkMatrix4x4:
    """E(x, y, w) = (x, y, 0) + (1 - w) apex as a VTK user matrix."""
    ax, ay, az = (float(v) for v in apex)
    rows = [[1.0, 0.0, -ax, ax], [0.0, 1.0, -ay, ay], [0.0, 0.0, -az, az], [0.0, 0.0, 0.0, 1.0]]
    matrix = vtkMatrix4x4()
    for i, row in enumerate(rows):
        for j, value in enumerate(row):
            matrix.SetElement(i, j, value)
    return matrix


def embed(apex: np.ndarray, homogeneous: np.ndarray) -> np.ndarray:
    """Where E puts homogeneous points (n, 3): what the view draws for them."""
    return np.column_stack([homogeneous[:, :2], np.zeros(len(homogeneous))]) + np.outer(1 - homogeneous[:, 2], apex)


def legend_lines(lifted: str, rays: str, image: str) -> list[tuple[str, str]]:
    """The legend's (text, colour) lines (ASCII: VTK's own fonts)."""
    return [("Rational view: C(t) is the projection of C^w(t)", "#222222"),
            ("C^w(t): B-spline of the weighted points (w x, w y, w)", lifted),
            ("rays from the apex (w = 0) through the weighted points", rays),
            ("plane w = 1: the curve's own plane, where C(t) lies", image),
            ("apex (w = 0): half the curve's size off its plane, on the camera's side", "#555555")]


def legend_atlas(lines: list[tuple[str, str]], dpi: int) -> LabelAtlas:
    """The legend's lines, each in its colour on a light box, drawn by one actor (see
    :mod:`.label_atlas`; five VTK text actors were 1-2 ms of each frame), for :func:`place_legend`."""
    atlas = LabelAtlas("#222222", LEGEND_FONT, LEGEND_PADDING, LEGEND_OPACITY, bold=False)
    atlas.set_texts([text for text, _ in lines], dpi, [colour for _, colour in lines])
    return atlas


def place_legend(atlas: LabelAtlas, height: int) -> None:
    """The legend's lines in the view's top left corner, one under the other."""
    tops = height - LEGEND_MARGIN - np.arange(len(atlas.sizes)) * LEGEND_LINE
    corners = np.column_stack([np.full(len(tops), LEGEND_MARGIN), tops - atlas.sizes[:, 1]])
    atlas.place(np.maximum(corners, 0))
