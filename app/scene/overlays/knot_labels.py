"""Knots on the model: at each breakpoint of the selected curve a label "t=0.5 ×2 C¹", its
multiplicity s and the parametric continuity C^(p−s) there (The NURBS Book §2.2, P2.5: a basis
function is p − s times continuously differentiable at a knot of multiplicity s).

The labels are one pyvista point-label actor over a mesh this overlay owns: a drag moves the
mesh's points in place; only a change of knots, degree or mode replaces the texts (in the same mesh and actor).
"""
from __future__ import annotations

import numpy as np
import pyvista as pv

from core.design.model import CurveObject
from core.geometry.direction import Direction
from core.geometry.knots import continuity_text, distinct_knots
from core.geometry.points import pad3
from core.geometry.sampling import breakpoint_parameters

from .base import CurveOverlay

LABEL_COLOR = "#1f3a93"
#: labels drawn at most: VTK re-places every label each drag frame (1000 labels halved the frame
#: rate), and past a hundred they overlap anyway
MAX_LABELS = 100
#: VTK's built-in fonts are ASCII only (pyvista refuses other text): the view shows "x2 C1"
TO_ASCII = str.maketrans("×⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "x0123456789-")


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


class KnotLabelsOverlay(CurveOverlay):
    """Breakpoint labels of the selected curve: ``params`` and ``labels`` (with superscripts,
    for Qt texts; the view draws their ASCII form)."""

    def __init__(self, doc: object, viewport: object) -> None:
        super().__init__(doc, viewport)
        self.params = np.zeros(0)
        self.labels: list[str] = []
        self.mesh = label_mesh(np.zeros((1, 3)), [""])
        self._structure: tuple | None = None     # (knots, degree, mode) the texts belong to

    def _build(self) -> None:
        self._structure = None
        self.actors["labels"] = self.plotter.add_point_labels(
            self.mesh, "label", show_points=False, always_visible=True, shape_opacity=0.6,
            shape_color="white", text_color=LABEL_COLOR, font_size=12, margin=2, render=False,
            reset_camera=False, name=f"knot-labels-{id(self)}")

    def _update(self, obj: CurveObject) -> None:
        curve = obj.curve
        structure = (curve.knots.tobytes(), curve.degree, curve.mode)
        if structure != self._structure:        # new texts: copied into the same mesh, same actor
            self.params, self.labels = breakpoint_labels(curve.direction)
            self.mesh.copy_from(label_mesh(curve.evaluate(self.params), self.labels))
            self._structure = structure
        else:                                   # a drag: the labels follow their points
            self.mesh.points = pad3(curve.evaluate(self.params))
