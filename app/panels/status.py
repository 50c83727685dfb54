"""The status bar's permanent line: the hovered or selected point (index, coordinates, weight,
Greville parameter), or, with no point, the selected object and what the mouse does.

It listens to the document itself and redraws at most once per turn of the event loop, so a
drag updates it at the frame rate and never above it.
"""
from __future__ import annotations

from typing import Any

from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QWidget

from app.messages import ElidedLabel
from app.model.document import Document
from core.analysis.arclength import arc_length
from core.design.model import DesignObject, point_of, weight_of
from core.errors import SplineError
from core.geometry.knots import continuity_text, reduced_continuity

from .lazy_redraw import LazyRedraw

LENGTH_DELAY_MS = 120
HINT = ("click a point to select it, drag to move it (Ctrl snaps), Shift+click or Shift+drag selects "
        "several; drag empty space to rotate, wheel to zoom")


def describe_object(obj: DesignObject, length: float | None = None) -> str:
    """The object line; a curve's ``length`` is shown when given, else "length …" (it comes a
    moment later: see :class:`PointStatus`)."""
    if not obj.directions:
        x, y, z = obj.points3d()[0]
        return f"point '{obj.name}' at ({x:.6g}, {y:.6g}, {z:.6g})"
    parts = []
    for axis, d in enumerate(obj.directions):
        name = "" if len(obj.directions) == 1 else "uv"[axis] + " "
        reduced = reduced_continuity(d.knots, d.degree, d.domain)
        where = "".join(f", {continuity_text(k)} at {name.strip() or 't'}={v:.4g}" for v, _s, k in reduced[:3])
        parts.append(f"{name}degree {d.degree} {d.mode}{where}")
    count = obj.points3d().shape[0]
    shown = "…" if length is None else f"{length:.6g}"
    length_text = f", length {shown}" if len(obj.directions) == 1 else ""
    planar = getattr(obj.geometry, "dimension", 3) == 2
    kind = f"2-D {obj.kind} (plane z = 0)" if planar else obj.kind
    return f"{kind} '{obj.name}': {', '.join(parts)}, {count} points{length_text}"


def describe_point(obj: DesignObject, key: Any, prefix: str) -> str:
    xyz = point_of(obj, key)
    text = (f"{prefix}: {obj.name} {obj.describe(key)}  ({xyz[0]:.4g}, {xyz[1]:.4g}, {xyz[2]:.4g})"
            f"  w={weight_of(obj, key):.4g}")
    if not obj.directions:                          # a point object: its location is all there is
        return f"{prefix}: point object '{obj.name}'  ({xyz[0]!r}, {xyz[1]!r}, {xyz[2]!r})"
    keys = (key,) if len(obj.directions) == 1 else tuple(key)
    stars = [f"{d.greville()[int(k)]:.4g}" for d, k in zip(obj.directions, keys)]
    return text + f"  {'t*' if len(stars) == 1 else '(u*, v*)'}={', '.join(stars)} (Greville)"


def _same(a: Any, b: Any) -> bool:
    return a is b or a == b


class PointStatus(LazyRedraw, ElidedLabel):
    """The point / object line of the status bar (elided to its room, whole in the tooltip).

    A curve's arc length (adaptive Gauss over every span: 15 ms for 1000 spans) is measured once
    the curve has held still for :data:`LENGTH_DELAY_MS`, not on every step of a drag that
    reshapes it; the line says "length …" until then."""

    def __init__(self, doc: Document, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.doc = doc
        self.hovered: tuple[int, Any] | None = None
        self.measured: tuple[Any, float] | None = None        # (geometry, its length)
        self.length_timer = QTimer(self)
        self.length_timer.setSingleShot(True)
        self.length_timer.setInterval(LENGTH_DELAY_MS)
        self.length_timer.timeout.connect(self._measure)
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
            return f"{describe_object(obj, self._length(obj))} — {HINT}"
        except SplineError:        # a point that has just gone (deleted): the next change redraws
            return ""

    def _length(self, obj: DesignObject) -> float | None:
        """The curve's length when measured for this very geometry, else None (measured soon)."""
        if len(obj.directions) != 1:
            return None
        if self.measured is not None and _same(self.measured[0], obj.geometry):
            return self.measured[1]
        self.length_timer.start()                           # again: the curve is still changing
        return None

    def _measure(self) -> None:
        obj = self.doc.selected_object()
        if obj is None or len(obj.directions) != 1:
            return
        self.measured = (obj.geometry, float(arc_length(obj.geometry)))
        self.refresh()
