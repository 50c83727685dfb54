"""Level of detail by screen size: a large mesh draws only as much as the screen can show.

A 10,000-point curve at 10 samples per span has 100,000 samples; seen whole in a 700-pixel view
that is some 50 samples to a pixel of its length, and its 10,000 control points of 13 pixels
each cover one another many times over. On software OpenGL every one of them still costs its
vertex work and its fill (on llvmpipe the line and the points were most of that curve's still
frame: benchmarks/README.md). So when a mesh is large (more than ``LINES_ABOVE``
samples, ``SURFACE_ABOVE`` surface samples, ``POINTS_ABOVE`` points), its view asks the
camera how far apart its samples are on the screen and keeps:

* on a curve, a sample wherever the curve has gone ``spacing`` pixels further on the screen
  (:func:`polyline_subset`): the chords drawn are at most ``spacing`` plus one sample step long
  on the screen, so they are within a small fraction of a pixel of a smooth curve, and within
  half their length at a corner;
* on a surface, every k-th sample row and column, k chosen so that neighbouring samples are
  about ``spacing`` pixels apart where the surface is seen largest (:func:`grid_steps`);
* of points, the nearest to the eye in every ``spacing``-pixel cell of the screen
  (:func:`point_subset`): the others are hidden behind it, less than a cell away.

Still frames use a spacing of a pixel for curves and points and three pixels for surfaces, which
are shaded smoothly from their grid normals (:data:`STILL`), so what they show does not visibly
change (that curve's still frame is a fifth of what it was); while the user drags or turns the
camera the spacing is a few pixels more (:data:`MOVING`), the usual cheaper level of detail. The
subsets are worked out again whenever the camera, the view's size or the mesh's size changes
(:mod:`.quality` tells the views); points that cannot be projected (behind the eye) are always
kept. Point meshes keep every point: only their vertex cells are a subset, so picking and in-place
updates see all points.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .projection import world_to_clip

#: meshes at or below these sizes always draw everything
LINES_ABOVE = 20_000
SURFACE_ABOVE = 20_000
POINTS_ABOVE = 2_000


@dataclass(frozen=True)
class Spacing:
    """Pixels between the samples kept: along a curve, across a surface, between points."""
    line: float
    surface: float
    points: float


#: still frames: nothing a person could tell apart is left out
STILL = Spacing(line=1.0, surface=3.0, points=1.0)
#: while a button is down (drag, camera): a few pixels
MOVING = Spacing(line=3.0, surface=8.0, points=6.0)


@dataclass(frozen=True)
class Screen:
    """The camera's world -> clip matrix and the view's size in device pixels."""
    matrix: np.ndarray
    width: int
    height: int

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pixel positions (N, 2), depths (N,) and which points lie in front of the eye, for
        world points (N, 3); the positions of the others are meaningless."""
        pts = np.asarray(points, float).reshape(-1, 3)
        h = pts @ self.matrix[:, :3].T
        h += self.matrix[:, 3]
        front = h[:, 3] > 1e-12
        inverse = 1.0 / np.where(front, h[:, 3], 1.0)
        pixels = h[:, :2] * inverse[:, None]
        pixels += 1.0
        pixels *= (0.5 * self.width, 0.5 * self.height)
        return pixels, h[:, 2] * inverse, front


def screen_of(renderer: Any) -> Screen:
    """The current screen of a VTK renderer."""
    width, height = renderer.GetSize()
    return Screen(world_to_clip(renderer), int(width), int(height))


def camera_key(renderer: Any) -> tuple[Any, ...]:
    """What the projection of the scene depends on, cheaply (not the clipping range, which VTK
    resets on its own); the window centre moves for each tile of a scaled screenshot."""
    camera = renderer.GetActiveCamera()
    return (camera.GetPosition(), camera.GetFocalPoint(), camera.GetViewUp(), camera.GetViewAngle(),
            camera.GetParallelProjection(), camera.GetParallelScale(), camera.GetWindowCenter(),
            tuple(renderer.GetSize()))


def polyline_subset(pixels: np.ndarray, front: np.ndarray, spacing: float) -> np.ndarray:
    """Indices of the samples of a polyline to keep: the first, the last, and the first sample
    of every further ``spacing`` pixels of its length on the screen, and both ends of every
    segment with an end behind the eye (its length on the screen means nothing)."""
    count = len(pixels)
    if count <= 2:
        return np.arange(count)
    delta = np.diff(pixels, axis=0)
    step = np.hypot(delta[:, 0], delta[:, 1])
    unseen = ~(front[1:] & front[:-1]) | ~np.isfinite(step)
    step[unseen] = 0.0
    bucket = np.floor(np.concatenate([[0.0], np.cumsum(step)]) / spacing)
    keep = np.flatnonzero(np.diff(bucket) > 0) + 1
    around = np.flatnonzero(unseen)
    if around.size == 0:      # the usual case: keep is sorted and inside 1..count-1, no sort needed
        return np.concatenate([[0], keep[keep < count - 1], [count - 1]])
    return np.unique(np.concatenate([[0, count - 1], keep, around, around + 1]))


def point_subset(pixels: np.ndarray, depth: np.ndarray, front: np.ndarray, cell: float) -> np.ndarray:
    """Sorted indices of the points to draw: in every ``cell`` x ``cell`` pixel square the one
    nearest to the eye, and every point behind it."""
    seen = np.flatnonzero(front)
    ij = np.clip(np.floor(pixels[seen] / cell), -2**30, 2**30).astype(np.int64)
    key = (ij[:, 0] << 32) + ij[:, 1]                     # one integer per cell
    order = np.lexsort((depth[seen], key))
    first = np.ones(len(order), bool)
    first[1:] = key[order[1:]] != key[order[:-1]]
    return np.sort(np.concatenate([seen[order[first]], np.flatnonzero(~front)]))


Projection = tuple[np.ndarray, np.ndarray, np.ndarray]


def project_dense(screen: Screen | None, points: np.ndarray) -> Projection | None:
    """:meth:`Screen.project` of a dense point mesh (more than ``POINTS_ABOVE``), once for both
    :func:`distinct_points` and :func:`neighbour_gap`; None for a small mesh or before the first
    frame."""
    if screen is None or len(points) <= POINTS_ABOVE:
        return None
    return screen.project(points)


def distinct_points(projected: Projection | None, cell: float) -> np.ndarray | None:
    """The points of a point mesh to draw (:func:`point_subset`) from its
    :func:`project_dense`, or None (every one)."""
    return None if projected is None else point_subset(*projected, cell)


#: a dense mesh's points (more than POINTS_ABOVE) are drawn at this share of the on-screen gap to
#: their neighbours, at least LEAST_POINT_SIZE pixels: the 100×100 net's 10,000 points at 11
#: pixels were one black mass over its surface (and 8 ms of each still frame); at 3 the surface
#: shows between them, as Rhino draws a dense net's points small
POINT_GAP_SHARE = 0.5
LEAST_POINT_SIZE = 3.0
#: a dense mesh's polygon or net is drawn one pixel wide when its neighbours lie closer than this
#: on the screen (wide lines are quads drawn by a geometry shader: the 100×100 net's were 6 ms)
THIN_LINE_GAP = 8.0


def neighbour_gap(screen: Screen | None, projected: Projection | None, rows: int = 1) -> float | None:
    """The median gap on the screen between a point mesh's neighbours in the mesh's order
    (along a polygon; along and across the rows of a net of ``rows`` rows, the smaller), from its
    :func:`project_dense`: inf for a small mesh (drawn as styled), None before the first frame."""
    if screen is None:
        return None
    if projected is None:
        return float("inf")
    pixels, _, front = projected
    grid, seen = pixels.reshape(rows, -1, 2), front.reshape(rows, -1)
    medians = []
    for axis in (0, 1) if rows > 1 else (1,):
        both = (seen[1:] & seen[:-1]) if axis == 0 else (seen[:, 1:] & seen[:, :-1])
        gaps = np.linalg.norm(np.diff(grid, axis=axis), axis=-1)[both]
        if gaps.size:
            medians.append(float(np.median(gaps)))
    return min(medians) if medians else float("inf")


def fitted_point_size(gap: float | None, base: float) -> float | None:
    """Points ``POINT_GAP_SHARE`` of the gap wide, between ``LEAST_POINT_SIZE`` and ``base``
    (None: leave them as they are)."""
    return None if gap is None else float(np.clip(POINT_GAP_SHARE * gap, LEAST_POINT_SIZE, base))


def fitted_line_width(gap: float | None, base: float) -> float | None:
    """``base`` wide, or one pixel when neighbours are closer than ``THIN_LINE_GAP``."""
    return None if gap is None else (base if gap >= THIN_LINE_GAP else 1.0)


def grid_steps(screen: Screen, grid: np.ndarray, spacing: float, at_most: tuple[int, int],
               probes: int = 24) -> tuple[int, int]:
    """Steps between the sample rows and columns of a grid of points (mu, mv, 3) so that
    neighbours are about ``spacing`` pixels apart where they are farthest apart (the 90th
    percentile, so that a few stretched cells do not decide); at most ``at_most``. The gaps
    along each direction are measured on ``probes`` lines of the other one (64 lines were 6 of
    the 10 ms a camera move's still frame of the 100×100 net spent choosing its detail)."""
    steps = []
    for axis, limit in zip((0, 1), at_most):
        lines = grid[:, ::max(1, grid.shape[1] // probes)] if axis == 0 else grid[::max(1, grid.shape[0] // probes)]
        pixels, _, front = screen.project(lines.reshape(-1, 3))
        pixels, front = pixels.reshape(*lines.shape[:2], 2), front.reshape(lines.shape[:2])
        gap = np.linalg.norm(np.diff(pixels, axis=axis), axis=-1)
        both = front[1:] & front[:-1] if axis == 0 else front[:, 1:] & front[:, :-1]
        gap = gap[both & np.isfinite(gap)]
        if gap.size == 0:
            steps.append(1)
            continue
        largest = float(np.percentile(gap, 90))
        step = int(spacing / largest * (1 + 1e-9)) if largest > 0 else limit     # 2 / 0.5 computed as 3.99999... is 4
        steps.append(max(1, min(step, limit)))
    return steps[0], steps[1]


def indices_with(kept: np.ndarray, ranges: list[Any], count: int) -> np.ndarray:
    """``kept`` together with every index in ``ranges`` (slices or index arrays below ``count``):
    the samples a drag changed are all shown, however coarse the rest."""
    extra = [np.arange(count)[r] if isinstance(r, slice) else np.asarray(r, int) for r in ranges]
    return np.union1d(kept, np.concatenate(extra)) if extra else kept
