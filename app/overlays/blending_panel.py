"""The blending matrix of the construction's span, in the "Construction at t" panel: for a
uniform cubic span (``core.analysis.blending``) the product C(t) = [u³ u² u 1] · M/6 · [P_{i-3} .. P_i]
with the current values; on any other span, why the matrix does not apply.

It follows the construction's parameter and the selected curve's edits and drags, redrawing at
most once per turn of the event loop.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from PyQt6.QtCore import Qt
from PyQt6.QtWidgets import QLabel, QWidget

from app.panels.lazy_redraw import LazyRedraw
from core.analysis.blending import UNIFORM_CUBIC_MATRIX, UniformCubicSpan, uniform_cubic_span
from core.design.model import CurveObject


def row_html(values: Any, fmt: str = "{:.4g}") -> str:
    return "".join(f"<td align='right'>&nbsp;{fmt.format(v)}&nbsp;</td>" for v in values)


def matrix_html(blend: UniformCubicSpan) -> str:
    """The seed's product, one table: monomials, M/6, the blending values and C(t)."""
    rows = "".join(f"<tr>{row_html(r, '{:g}')}</tr>" for r in UNIFORM_CUBIC_MATRIX)
    points = ", ".join(f"P{int(k)}" for k in blend.point_indices)
    return (f"<b>Uniform cubic span</b> {blend.span}: u = {blend.u:.4g}<br>"
            f"[u³ u² u 1] = <table style='display:inline'><tr>{row_html(blend.monomials)}</tr></table>"
            f"M / 6, M = <table border='1' cellspacing='0'>{rows}</table>"
            f"blending [N] = <table><tr>{row_html(blend.blending)}</tr></table>"
            f"the blending values of {points} (not their weights); "
            f"C(t) = ({', '.join(f'{c:.4g}' for c in blend.point)})")


class BlendingMatrixView(LazyRedraw, QLabel):
    """The blending of the span holding the construction's parameter (``construction``: the
    :class:`ConstructionOverlay`); ``blend`` is what is shown (None off a uniform cubic span)."""

    def __init__(self, construction: Any, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.construction, self.doc = construction, construction.doc
        self.blend: UniformCubicSpan | None = None
        self.setTextFormat(Qt.TextFormat.RichText)
        self.setWordWrap(True)
        self.setToolTip("Seed 001: a uniform cubic B-spline span as a matrix product")
        construction.parameter_changed.connect(self.schedule)
        for signal in (self.doc.points_moved, self.doc.geometry_changed, self.doc.selection_changed, self.doc.reset):
            signal.connect(self.schedule)
        self.refresh()

    def refresh(self) -> None:
        self.redrawn()
        obj = self.doc.selected_object()
        if not isinstance(obj, CurveObject):
            self.blend = None
            self.setText("Blending matrix: select a curve")
            return
        curve = obj.curve
        self.blend = uniform_cubic_span(curve, self.construction.parameter(curve))
        if self.blend is not None:
            self.setText(matrix_html(self.blend))
        elif curve.degree != 3:
            self.setText(f"Blending matrix: for cubics (this curve has degree {curve.degree})")
        else:
            knots = np.unique(curve.knots)
            self.setText(f"Blending matrix: this span's knots are not uniform ({knots.size} distinct knots; "
                         "clamped ends repeat theirs): try mode 'open' or a span inside")
