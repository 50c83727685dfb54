"""Knots on the model: at each breakpoint of the selected curve a label "t=0.5 ×2 C¹", its
multiplicity s and the parametric continuity C^(p−s) there (The NURBS Book §2.2, P2.5: a basis
function is p − s times continuously differentiable at a knot of multiplicity s).

The labels are one 2-D actor drawing every text from a texture atlas (:mod:`.label_atlas`; VTK's
point-label actor rasterised and placed every text again in each frame). ``mesh`` holds the
breakpoints themselves and ``placed`` each text's lower left corner in the model; the texts stand
there, set off their breakpoints on the screen beside the curve and inside the view
(:mod:`.label_placement`), worked out again at the start of a frame whenever the camera, the view's
size or the curve has changed. A drag moves the meshes' points in place; only
a change of knots, degree or mode paints new texts (same actor).
"""
from __future__ import annotations

from typing import Any

import numpy as np
import pyvista as pv

from app.scene.projection import world_to_clip
from core.design.model import CurveObject
from core.geometry.direction import Direction
from core.geometry.knots import continuity_text, distinct_knots
from core.geometry.points import pad3
from core.geometry.sampling import breakpoint_parameters

from .base import CurveOverlay
from .label_atlas import LabelAtlas
from .label_placement import place_labels

LABEL_COLOR = "#1f3a93"
#: labels drawn at most: past a hundred they overlap anyway
MAX_LABELS = 100
#: VTK's built-in fonts are ASCII only (pyvista refuses other text): the view shows "x2 C1"
TO_ASCII = str.maketrans("×⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "x0123456789-")
FONT_SIZE = 12
MARGIN = 3                                  # pixels of the label's white box around its text
BOX_OPACITY = 0.75
#: curve samples the labels keep clear of, at most (with every control point)
OBSTACLE_SAMPLES = 2000


def breakpoint_labels(direction: Direction) -> tuple[np.ndarray, list[str]]:
    """Breakpoint parameters of the domain and their labels (at most ``MAX_LABELS``, see
    :func:`labelled_subset`). Interior breakpoints (and both ends of a closed curve, where the
    curve joins itself) carry C^(p−s); the ends of an open curve carry "end", since continuity
    there is not defined. A closed curve's domain end is the same point as its start and is
    not labelled twice."""
    params = breakpoint_parameters(direction)
    values, counts = distinct_knots(direction.knots)
    s = counts[np.searchsorted(values, params)]
    closed = direction.mode == "closed"
    if closed and params.size > 1:
        params, s = params[:-1], s[:-1]
    interior = np.ones(params.size, bool)
    if not closed:
        interior[[0, -1]] = False
    keep = labelled_subset(s)
    params, s, interior = params[keep], s[keep], interior[keep]
    p = direction.degree
    labels = [f"t={t:.4g} ×{m} " + (continuity_text(p - m) if inner else "end")
              for t, m, inner in zip(params, s, interior)]
    return params, labels


def labelled_subset(multiplicities: np.ndarray, limit: int = MAX_LABELS) -> np.ndarray:
    """Indices of the breakpoints to label: all when at most ``limit``; otherwise the ends, every
    multiple knot (where continuity drops) and evenly spaced simple ones, ``limit`` in all."""
    count = multiplicities.size
    if count <= limit:
        return np.arange(count)
    notable = np.flatnonzero(multiplicities > 1)
    notable = np.unique(np.concatenate([[0, count - 1], notable]))[:limit]
    spare = limit - notable.size
    even = np.unique(np.linspace(0, count - 1, spare + 2).round().astype(int)) if spare > 0 else notable
    chosen = np.union1d(notable, even)
    return chosen if chosen.size <= limit else notable


def label_mesh(points: np.ndarray, labels: list[str]) -> pv.PolyData:
    """Points with their labels as drawn (in ASCII: "t=0.5 x2 C1")."""
    mesh = pv.PolyData(pad3(points))
    mesh.point_data["label"] = np.array([label.translate(TO_ASCII) for label in labels])
    return mesh


def project(clip: np.ndarray, points: np.ndarray, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Display pixels (n, 2) and normalised depths (n,) of world points, by the clip matrix."""
    h = np.column_stack([points, np.ones(len(points))]) @ clip.T
    w = np.where(np.abs(h[:, 3]) > 1e-300, h[:, 3], 1e-300)
    ndc = h[:, :3] / w[:, None]
    return (ndc[:, :2] + 1) * 0.5 * np.array(size, float), ndc[:, 2]


def unproject(clip: np.ndarray, pixels: np.ndarray, depths: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """World points (n, 3) drawn at display ``pixels`` (n, 2) at normalised ``depths`` (n,)."""
    ndc = np.column_stack([pixels / np.array(size, float) * 2 - 1, depths, np.ones(len(pixels))])
    h = ndc @ np.linalg.inv(clip).T
    return h[:, :3] / h[:, 3:4]


class KnotLabelsOverlay(CurveOverlay):
    """Breakpoint labels of the selected curve: ``params`` and ``labels`` (with superscripts,
    for Qt texts; the view draws their ASCII form)."""

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.params = np.zeros(0)
        self.labels: list[str] = []
        self.mesh = label_mesh(np.zeros((1, 3)), [""])
        self.placed = label_mesh(np.zeros((1, 3)), [""])       # where the texts are drawn
        self._structure: tuple | None = None     # (knots, degree, mode) the texts belong to
        self._sizes = np.zeros((1, 2))
        self._ends = np.zeros((2, 1, 3))          # the curve a little before and after each breakpoint
        self._obstacles = np.zeros((0, 3))
        self._placed_for: tuple[Any, ...] | None = None
        self._observer: int | None = None
        self._obj: CurveObject | None = None
        self._offsets: np.ndarray | None = None   # the texts' corners from their anchors on the screen
        self.atlas = LabelAtlas(LABEL_COLOR, FONT_SIZE, MARGIN, BOX_OPACITY)

    def _build(self) -> None:
        self._structure = None
        self.actors["labels"] = self.plotter.add_actor(self.atlas.actor, reset_camera=False, pickable=False,
                                                       render=False, name=f"knot-labels-{id(self)}")[0]
        self._observer = self.plotter.renderer.AddObserver("StartEvent", self._place)
        self._follow_detail()

    def _detail_changed(self) -> None:
        """While the user interacts the labels keep their places beside their breakpoints; the
        still frame after it places them again (placing them is too dear for every drag frame)."""
        if not self._moving:
            self._placed_for = None

    def _remove_actors(self) -> None:
        if self._observer is not None:
            self.plotter.renderer.RemoveObserver(self._observer)
            self._observer = None
        self._placed_for = None
        super()._remove_actors()

    def _update(self, obj: CurveObject) -> None:
        curve = obj.curve
        structure = (curve.knots.tobytes(), curve.degree, curve.mode)
        if structure != self._structure:        # new texts: copied into the same mesh, same actor
            self.params, self.labels = breakpoint_labels(curve.direction)
            self.mesh.copy_from(label_mesh(curve.evaluate(self.params), self.labels))
            self.placed.copy_from(label_mesh(np.asarray(self.mesh.points), self.labels))
            window = self.plotter.render_window
            self._sizes = self.atlas.set_texts(list(self.mesh.point_data["label"]), window.GetDPI() if window else 72)
            self._structure = structure
            self._offsets = None                # new texts: placed afresh
        else:                                   # a drag: the labels follow their points
            self.mesh.points = pad3(curve.evaluate(self.params))
        self._obj = obj                         # its obstacles are worked out when next placed
        self._placed_for = None

    def _around(self) -> None:
        """The curve either side of each breakpoint and the samples and points to keep clear of."""
        assert self._obj is not None
        obj, curve = self._obj, self._obj.curve
        lo, hi = curve.domain
        step = 1e-3 * (hi - lo)
        around = np.concatenate([np.clip(self.params - step, lo, hi), np.clip(self.params + step, lo, hi)])
        self._ends = pad3(curve.evaluate(around)).reshape(2, -1, 3)
        count = min(OBSTACLE_SAMPLES, 8 * max(1, len(curve.knots)))
        shown = obj.display.show_points or obj.display.show_polygon
        points = pad3(curve.control_points) if shown else np.zeros((0, 3))
        self._obstacles = np.vstack([pad3(curve.evaluate(np.linspace(lo, hi, count))), points])
        self._obj = None

    def _place(self, *_: Any) -> None:
        """At the start of a frame: the texts beside their breakpoints for this camera and view."""
        renderer = self.plotter.renderer
        width, height = renderer.GetSize()
        size = (int(width), int(height))
        if size[0] <= 0 or size[1] <= 0 or not self.labels:
            return
        clip = world_to_clip(renderer)
        key = (clip.tobytes(), size)
        if key == self._placed_for:
            return
        anchors, depths = project(clip, np.asarray(self.mesh.points), size)
        if self._moving and self._offsets is not None and len(self._offsets) == len(anchors):
            # interacting: each text keeps its offset from its breakpoint; placed again when still
            self._show(clip, anchors + self._offsets, depths, size)
            return
        self._placed_for = key
        if self._obj is not None:
            self._around()
        before = project(clip, self._ends[0], size)[0]
        after = project(clip, self._ends[1], size)[0]
        obstacles = project(clip, self._obstacles, size)[0]
        centres = place_labels(anchors, after - before, self._sizes, obstacles, (size[0], size[1]))
        # VTK anchors a label's text by its lower left corner (its box a margin around it)
        corners = centres - self._sizes / 2 + MARGIN
        self._offsets = corners - anchors
        self._show(clip, corners, depths, size)

    def _show(self, clip: np.ndarray, corners: np.ndarray, depths: np.ndarray, size: tuple[int, int]) -> None:
        """The texts' lower left corners at display ``corners``: their boxes drawn a margin
        around them, those of breakpoints outside the view's depth range not at all."""
        self.placed.points = unproject(clip, corners, depths, size)
        self.atlas.place(corners - MARGIN, np.abs(depths) <= 1.0)
