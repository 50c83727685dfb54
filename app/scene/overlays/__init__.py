"""Overlays that show the mathematics of the selected curve on the model: the de Boor /
de Casteljau construction at a parameter, the curvature comb, the strong convex hull, the knots
labelled with their continuity, the local support of the selected control point and the
rational view (a planar NURBS curve as the projection of a homogeneous B-spline).

Each overlay is toggleable, follows the document's signals (every edit and every drag frame),
updates its meshes in place and removes its actors when it is switched off or its object goes.
:func:`install_overlays` builds them all for a window's document and viewport.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from .comb import CurvatureComb
from .construction import ConstructionOverlay
from .knot_labels import KnotLabelsOverlay
from .local_support import LocalSupportOverlay
from .rational_view import RationalViewOverlay
from .strong_hull import StrongHullOverlay


@dataclass
class Overlays:
    construction: ConstructionOverlay
    comb: CurvatureComb
    strong_hull: StrongHullOverlay
    knot_labels: KnotLabelsOverlay
    local_support: LocalSupportOverlay
    rational_view: RationalViewOverlay

    def all(self) -> tuple[Any, ...]:
        return (self.construction, self.comb, self.strong_hull, self.knot_labels, self.local_support,
                self.rational_view)

    def close(self) -> None:
        for overlay in self.all():
            overlay.close()


def install_overlays(doc: Any, viewport: Any) -> Overlays:
    """All overlays of ``doc`` drawn in ``viewport``, switched off; the strong hull's active
    span follows the construction's parameter."""
    overlays = Overlays(ConstructionOverlay(doc, viewport), CurvatureComb(doc, viewport),
                        StrongHullOverlay(doc, viewport), KnotLabelsOverlay(doc, viewport),
                        LocalSupportOverlay(doc, viewport), RationalViewOverlay(doc, viewport))
    overlays.construction.parameter_changed.connect(overlays.strong_hull.set_fraction)
    overlays.construction.enabled_changed.connect(overlays.strong_hull.set_construction_shown)
    return overlays
