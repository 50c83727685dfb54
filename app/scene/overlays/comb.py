"""The curvature comb of the selected curve: at ``density`` samples per span a tooth from C(u)
along minus the curvature vector, ``scale * kappa(u)`` long, and the envelope through the tips.

The curvature vector is ``kappa N = (C'' - (C'' . T) T) / |C'|^2`` from the curve's exact
(rational) derivatives, so a tooth's length is ``scale`` times ``core.analysis.differential.curvature``.
"""
from __future__ import annotations

import numpy as np
import pyvista as pv
from PyQt6.QtCore import pyqtSignal

from core.design.model import CurveObject
from core.geometry.curve import BSplineCurve
from core.geometry.points import pad3
from core.geometry.sampling import span_samples

from .base import CurveOverlay

COMB_COLOR = "#e377c2"
FIT_FRACTION = 0.2       # fit_scale(): the longest tooth this fraction of the control points' size
MAX_TEETH = 4000         # long curves get fewer teeth per span: drawing 10^4 lines halves the frame rate
#: teeth at most while the user drags or turns the view (level of detail, as the views'): a
#: 1000-span curve's 4000 long teeth were 7 ms of a drag frame; the still frame after the gesture
#: draws them all again
MAX_TEETH_MOVING = 1000


def comb_parameters(curve: BSplineCurve, density: int, most: int = MAX_TEETH) -> np.ndarray:
    """``density`` teeth per span, fewer when the whole comb would pass ``most``."""
    spans = max(1, curve.span_basis.spans.size)
    return span_samples(curve.direction, max(1, min(int(density), most // spans)))


def curvature_vectors(curve: BSplineCurve, params: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points C(u) and curvature vectors kappa N (both (m, 3)); zero where the speed vanishes."""
    d = pad3(curve.derivatives(params, 2))
    speed2 = np.einsum("ij,ij->i", d[1], d[1])
    safe = np.where(speed2 > 0, speed2, 1.0)
    along = np.einsum("ij,ij->i", d[2], d[1]) / safe
    normal_part = d[2] - along[:, None] * d[1]
    return d[0], np.where(speed2[:, None] > 0, normal_part / safe[:, None], 0.0)


def comb_mesh(base: np.ndarray, tips: np.ndarray) -> pv.PolyData:
    """Teeth (base i to tip i) and the envelope polyline through the tips."""
    m = base.shape[0]
    teeth = np.column_stack([np.full(m, 2), np.arange(m), np.arange(m, 2 * m)]).ravel()
    envelope = np.concatenate([[m], np.arange(m, 2 * m)])
    return pv.PolyData(np.vstack([base, tips]), lines=np.concatenate([teeth, envelope]))   # no vertex cells


class CurvatureComb(CurveOverlay):
    """Comb of the selected curve; ``scale`` (model units per unit of curvature) and ``density``
    (teeth per span, capped at ``MAX_TEETH`` in all) are settings. Until a scale is set, the
    first time the comb is shown it fits its scale to the curve (:meth:`fit_scale`)."""

    #: the scale changed (set or fitted)
    scale_changed = pyqtSignal(float, arguments=["scale"])

    def __init__(self, doc: object, viewport: object, scale: float = 1.0, density: int = 16) -> None:
        super().__init__(doc, viewport)
        self.scale, self.density = float(scale), int(density)
        self._scale_chosen = False
        self.params = np.zeros(0)
        self.mesh = pv.PolyData(np.zeros((1, 3)))

    def set_enabled(self, on: bool) -> None:
        super().set_enabled(on)
        if on and not self._scale_chosen:
            self.fit_scale()

    def forget_scale(self) -> None:
        """A new document: the next time the comb is shown it fits its scale to that curve."""
        self._scale_chosen = False

    def set_scale(self, scale: float) -> None:
        self._scale_chosen = True
        if float(scale) != self.scale:
            self.scale = float(scale)
            self.scale_changed.emit(self.scale)
        self._sync()

    def set_density(self, density: int) -> None:
        self.density = max(1, int(density))
        self._sync()

    def fit_scale(self) -> None:
        """Choose the scale so the longest tooth is a fifth of the control points' size."""
        obj = self.curve_object()
        if obj is None:
            return
        params = comb_parameters(obj.curve, self.density)
        kappa = np.linalg.norm(curvature_vectors(obj.curve, params)[1], axis=1).max()
        pts = obj.points3d()
        size = float(np.linalg.norm(pts.max(axis=0) - pts.min(axis=0)))
        if kappa > 0 and size > 0:
            self.set_scale(FIT_FRACTION * size / kappa)

    def teeth(self) -> tuple[np.ndarray, np.ndarray]:
        """Bases and tips of the teeth as drawn."""
        m = self.params.size
        pts = np.asarray(self.mesh.points)
        return pts[:m], pts[m:]

    def _build(self) -> None:
        self._add("comb", self.mesh, color=COMB_COLOR, line_width=1.5)
        self._follow_detail()

    def _detail_changed(self) -> None:
        """A gesture's start and end: the teeth of that level of detail (``MAX_TEETH_MOVING``)."""
        obj = self.shown_object() if self.enabled else None
        if obj is not None:
            self._update(obj)

    def _update(self, obj: CurveObject) -> None:
        self.params = comb_parameters(obj.curve, self.density, MAX_TEETH_MOVING if self._moving else MAX_TEETH)
        base, kvec = curvature_vectors(obj.curve, self.params)
        tips = base - self.scale * kvec          # teeth point away from the centre of curvature
        if self.mesh.n_points == 2 * base.shape[0]:
            self.mesh.points = np.vstack([base, tips])
        else:
            self.mesh.copy_from(comb_mesh(base, tips))
