"""The 2-D basis dock: the selected surface point's basis function N_i,p(u) N_j,q(v) (rational:
R_ij) over the whole domain as a heat map, with the knot lines of both directions.

One pyqtgraph ImageItem (``SAMPLES`` x ``SAMPLES`` values of ``core.geometry.surface_basis``) and one
item for all the knot lines, whatever the net's size. The function depends on the knots, the
degrees, the weights and which point is selected, never on the points' positions: a drag does not
redraw it; a selection change or a geometry edit of the shown surface does (once per turn of the
event loop), and while its tab is hidden it only notes that it is stale.
"""
from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PyQt6.QtCore import QRectF
from PyQt6.QtWidgets import QLabel, QVBoxLayout, QWidget

from app.model.document import Document
from app.panels.lazy_redraw import LazyRedraw
from core.design.model import SurfaceObject
from core.geometry.sampling import breakpoint_parameters
from core.geometry.surface import BSplineSurface
from core.geometry.surface_basis import surface_point_basis

SAMPLES = 100
KNOT_PEN = pg.mkPen((255, 255, 255, 140), style=pg.QtCore.Qt.PenStyle.DashLine)
COLOR_MAP = "viridis"


def domain_samples(surface: BSplineSurface, count: int = SAMPLES) -> tuple[np.ndarray, np.ndarray]:
    """``count`` cell centres across each direction's domain: each pixel shows its own centre,
    so the image's support is exactly the cells whose centre lies in the support."""
    out = []
    for low, high in surface.domain:
        edges = np.linspace(low, high, count + 1)
        out.append(0.5 * (edges[:-1] + edges[1:]))
    return out[0], out[1]


def knot_grid_lines(surface: BSplineSurface) -> tuple[np.ndarray, np.ndarray]:
    """Vertical lines at the u breakpoints and horizontal ones at the v breakpoints, as pairs
    of points for one ``connect="pairs"`` item."""
    du, dv = surface.directions
    (u0, u1), (v0, v1) = surface.domain
    bu, bv = breakpoint_parameters(du), breakpoint_parameters(dv)
    x = np.concatenate([np.repeat(bu, 2), np.tile([u0, u1], bv.size)])
    y = np.concatenate([np.tile([v0, v1], bu.size), np.repeat(bv, 2)])
    return x, y


class Basis2DPlot(LazyRedraw, QWidget):
    """The selected net point's 2-D basis function; ``values`` (len(u), len(v)) is the image
    shown, ``u`` and ``v`` its sample parameters, ``key`` the point (None when none)."""

    def __init__(self, doc: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)  # type: ignore[arg-type]  # PyQt6 6.12 stubs type parent as Self
        self.doc = doc
        self.plot = pg.PlotWidget()
        self.plot.setToolTip("The selected surface point's basis function over (u, v); lines are the knots")
        self.plot.setLabel("bottom", "u")
        self.plot.setLabel("left", "v")
        self.image = pg.ImageItem(axisOrder="col-major")      # image[x = u index, y = v index]
        self.image.setColorMap(pg.colormap.get(COLOR_MAP))
        self.plot.addItem(self.image)
        self.knot_marks = pg.PlotCurveItem(connect="pairs", pen=KNOT_PEN)
        self.plot.addItem(self.knot_marks)
        self.caption = QLabel()
        layout = QVBoxLayout(self)
        layout.setContentsMargins(2, 2, 2, 2)
        layout.addWidget(self.caption)
        layout.addWidget(self.plot)
        self.u, self.v, self.values = np.zeros(0), np.zeros(0), np.zeros((0, 0))
        self.key: tuple[int, int] | None = None
        self.redraws = 0                        # how often the image was recomputed (tests)
        self._shown: tuple[int | None, object] = (None, None)
        doc.selection_changed.connect(self._selection_changed)
        doc.geometry_changed.connect(self._edited)
        doc.reset.connect(self.schedule)
        doc.object_removed.connect(lambda _id: self.schedule())
        self.refresh()

    def _selection_changed(self) -> None:
        if (self.doc.selected_id, self.doc.selected_point) != self._shown:
            self.schedule()

    def _edited(self, object_id: int) -> None:
        if object_id == self.doc.selected_id:
            self.schedule()

    def selected_net_point(self) -> tuple[SurfaceObject, tuple[int, int]] | None:
        obj, point = self.doc.selected_object(), self.doc.selected_point
        if not isinstance(obj, SurfaceObject) or point is None:
            return None
        return obj, (int(point[0]), int(point[1]))

    def refresh(self) -> None:
        self.redrawn()
        self._shown = (self.doc.selected_id, self.doc.selected_point)
        chosen = self.selected_net_point()
        if chosen is None:
            self.key, self.u, self.v, self.values = None, np.zeros(0), np.zeros(0), np.zeros((0, 0))
            self.image.clear()
            self.knot_marks.setData([], [])
            self.caption.setText("2-D basis: select a point of a surface")
            self.plot.setRange(xRange=(0.0, 1.0), yRange=(0.0, 1.0), padding=0)   # not an empty -500..500
            return
        obj, self.key = chosen
        surface = obj.surface
        self.u, self.v = domain_samples(surface)
        self.values = surface_point_basis(surface, self.key, self.u, self.v)
        self.redraws += 1
        (u0, u1), (v0, v1) = surface.domain
        self.image.setImage(self.values, levels=(0.0, max(float(self.values.max()), 1e-12)))
        self.image.setRect(QRectF(u0, v0, u1 - u0, v1 - v0))
        self.knot_marks.setData(*knot_grid_lines(surface))
        name = "R" if surface.is_rational else "N"
        i, j = self.key
        self.caption.setText(f"{name}{i},{j}(u, v) of '{obj.name}': largest {self.values.max():.4g}")
