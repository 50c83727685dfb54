"""The status bar's permanent line: the hovered or selected point (index, coordinates, weight,
Greville parameter), or, with no point, the selected object and what the mouse does.

It listens to the document itself and redraws at most once per turn of the event loop, so a
drag updates it at the frame rate and never above it.
"""
from __future__ import annotations

from typing import Any

from PyQt6.QtWidgets import QWidget

from core.analysis.arclength import arc_length
from core.design.model import DesignObject, point_of, weight_of
from core.errors import SplineError
from core.geometry.knots import continuity_text, reduced_continuity

from app.messages import ElidedLabel
from app.model.document import Document
from .lazy_redraw import LazyRedraw

HINT = ("click a point to select it, drag to move it (Ctrl snaps), Shift+click or Shift+drag selects "
        "several; drag empty space to rotate, wheel to zoom")


def describe_object(obj: DesignObject) -> str:
    parts = []
    for axis, d in enumerate(obj.directions):
        name = "" if len(obj.directions) == 1 else "uv"[axis] + " "
        reduced = reduced_continuity(d.knots, d.degree, d.domain)
        where = "".join(f", {continuity_text(k)} at {name.strip() or 't'}={v:.4g}" for v, _s, k in reduced[:3])
        parts.append(f"{name}degree {d.degree} {d.mode}{where}")
    count = obj.points3d().shape[0]
    length = f", length {arc_length(obj.geometry):.6g}" if len(obj.directions) == 1 else ""
    return f"{obj.kind} '{obj.name}': {', '.join(parts)}, {count} points{length}"


def describe_point(obj: DesignObject, key: Any, prefix: str) -> str:
    xyz = point_of(obj, key)
    text = (f"{prefix}: {obj.name} {obj.describe(key)}  ({xyz[0]:.4g}, {xyz[1]:.4g}, {xyz[2]:.4g})"
            f"  w={weight_of(obj, key):.4g}")
    keys = (key,) if len(obj.directions) == 1 else tuple(key)
    stars = [f"{d.greville()[int(k)]:.4g}" for d, k in zip(obj.directions, keys)]
    return text + f"  {'t*' if len(stars) == 1 else '(u*, v*)'}={', '.join(stars)} (Greville)"


class PointStatus(LazyRedraw, ElidedLabel):
    """The point / object line of the status bar (elided to its room, whole in the tooltip)."""

    def __init__(self, doc: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.hovered: tuple[int, Any] | None = None
        for signal in (doc.selection_changed, *doc.edited_signals(), doc.reset,
                       doc.object_removed, doc.object_added):
            signal.connect(self.schedule)
        self.schedule()

    def set_hovered(self, object_id: int | None, key: Any) -> None:
        hovered = None if object_id is None else (object_id, key)
        if hovered != self.hovered:
            self.hovered = hovered
            self.refresh()             # one hover per mouse move: shown at once

    def refresh(self) -> None:
        self.redrawn()
        self.set_full_text(self.text_now())

    def text_now(self) -> str:
        doc = self.doc
        try:
            if self.hovered is not None and self.hovered[0] in doc:
                return describe_point(doc.object(self.hovered[0]), self.hovered[1], "hover")
            obj = doc.selected_object()
            if obj is None:
                return "No object selected: Add › Object… (Ctrl+Shift+A) or pick one in Objects"
            keys = doc.selected_points
            if doc.selected_point is not None:
                more = f"  (+{len(keys) - 1} more selected)" if len(keys) > 1 else ""
                return describe_point(obj, doc.selected_point, "selected") + more
            return f"{describe_object(obj)} — {HINT}"
        except SplineError:        # a point that has just gone (deleted): the next change redraws
            return ""
