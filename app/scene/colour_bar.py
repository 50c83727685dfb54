"""The colour bar of a surface coloured by curvature, laid out in pixels so that its title and
labels stay whole inside the view at any view size.

VTK's ``vtkScalarBarActor`` centres its title over a box given as a share of the view; with
fixed font sizes a title wider than that box spills past the view's right edge. Here the box is
sized from the measured texts instead: a thin bar, the labels beside it, a title of two lines
(what is shown, then the surface's name, elided with "..." when the view is too narrow), all
right-aligned a margin from the view's edge, as ParaView places its colour legend. The layout is
checked at the start of every frame and changes only when the view's size or the texts do.

The bar never covers the drawing when the view is fitted: :func:`reserved_width` is the strip at
the view's right edge that the shown bars take, and the viewport's fit (:mod:`.framing`) frames
the drawing in the rest (and fits again when a bar comes or goes while the camera is still where
the last fit put it).
"""
from __future__ import annotations

import weakref
from typing import Any

from vtkmodules.vtkRenderingCore import vtkTextRenderer

BAR_PIXELS = 16            # the colour strip's thickness
MARGIN = 10                # from the view's right edge and between the texts
MOST_WIDTH = 0.45          # of the view: a wider title is elided
HEIGHT = 0.45              # of the view's height, the box's bottom at BOTTOM
BOTTOM = 0.12
TITLE_GAP = 10             # pixels between the title and the top label


def text_width(prop: Any, text: str, dpi: int) -> int:
    """Width in pixels of ``text`` drawn with the text property ``prop``."""
    box = [0, 0, 0, 0]
    if not text or not vtkTextRenderer.GetInstance().GetBoundingBox(prop, text, box, dpi):
        return 0
    return int(box[1] - box[0] + 1)


def elided(prop: Any, text: str, room: int, dpi: int) -> str:
    """``text``, or its longest start followed by "..." that fits ``room`` pixels."""
    if text_width(prop, text, dpi) <= room:
        return text
    lo, hi = 0, len(text)
    while lo < hi:                                  # the longest start that fits, by bisection
        mid = (lo + hi + 1) // 2
        if text_width(prop, text[:mid].rstrip() + "...", dpi) <= room:
            lo = mid
        else:
            hi = mid - 1
    return text[:lo].rstrip() + "..."


#: the live layouts, for :func:`reserved_width`
_LAYOUTS: "weakref.WeakSet[ColourBarLayout]" = weakref.WeakSet()


def reserved_width(renderer: Any) -> int:
    """Pixels at the right edge of ``renderer``'s view taken by its shown colour bars (their box
    and a margin on both sides); 0 when none is shown."""
    width, height = renderer.GetSize()
    if width <= 0 or height <= 0:
        return 0
    boxes = [layout.box_width(width)[1] for layout in list(_LAYOUTS)
             if layout.renderer is renderer and layout.shown()]
    return max(boxes) + 2 * MARGIN if boxes else 0


class ColourBarLayout:
    """Keeps the scalar bar ``bar`` of ``renderer`` inside the view: ``heading`` (e.g. "Gaussian
    curvature K") over ``name``; call :meth:`close` when the bar is removed."""

    def __init__(self, renderer: Any, bar: Any, heading: str, name: str) -> None:
        self.renderer, self.bar, self.heading, self.name = renderer, bar, heading, name
        self._key: tuple[Any, ...] | None = None
        self._boxes: dict[tuple[Any, ...], tuple[list[str], int]] = {}   # box_width's answers
        bar.SetBarRatio(0.3)
        bar.SetVerticalTitleSeparation(TITLE_GAP)
        for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
            prop.SetBackgroundColor(1.0, 1.0, 1.0)        # legible over the surface and the grid
            prop.SetBackgroundOpacity(0.65)
        bar.GetTitleTextProperty().SetLineSpacing(1.1)
        self._observer: int | None = renderer.AddObserver("StartEvent", self._layout)
        _LAYOUTS.add(self)
        self._layout()

    def shown(self) -> bool:
        """Whether the bar is on the view (until :meth:`close`; hiding the actor for a moment, as
        a screenshot without it does, keeps its strip)."""
        return self._observer is not None and bool(self.renderer.HasViewProp(self.bar))

    def close(self) -> None:
        _LAYOUTS.discard(self)
        if self._observer is not None:
            self.renderer.RemoveObserver(self._observer)
            self._observer = None

    def _labels(self) -> list[str]:
        lo, hi = self.bar.GetLookupTable().GetRange()
        fmt = self.bar.GetLabelFormat()
        return [fmt % value for value in (lo, 0.5 * (lo + hi), hi)]

    def box_width(self, width: int) -> tuple[list[str], int]:
        """The title's lines and the bar's box width in pixels in a view ``width`` pixels wide."""
        key = (width, tuple(self._labels()))
        if key not in self._boxes:
            if len(self._boxes) > 64:
                self._boxes.clear()
            self._boxes[key] = self._measure(width)
        return self._boxes[key]

    def _measure(self, width: int) -> tuple[list[str], int]:
        dpi = self.renderer.GetRenderWindow().GetDPI() if self.renderer.GetRenderWindow() else 72
        title_prop = self.bar.GetTitleTextProperty()
        room = max(40, int(MOST_WIDTH * width) - 2 * MARGIN)
        lines = [elided(title_prop, self.heading, room, dpi), elided(title_prop, self.name, room, dpi)]
        label_width = max(text_width(self.bar.GetLabelTextProperty(), text, dpi) for text in self._labels())
        title_width = max(text_width(title_prop, line, dpi) for line in lines)
        return lines, max(title_width + 4, BAR_PIXELS + MARGIN // 2 + label_width + 4)

    def _layout(self, *_: Any) -> None:
        width, height = self.renderer.GetSize()
        if width <= 0 or height <= 0:
            return
        labels = self._labels()
        key = (width, height, tuple(labels))
        if key == self._key:
            return
        self._key = key
        bar = self.bar
        lines, box = self.box_width(width)
        bar.SetTitle("\n".join(lines))
        bar.SetBarRatio(min(0.9, BAR_PIXELS / box))
        bar.SetPosition(max(0.0, 1.0 - (box + MARGIN) / width), BOTTOM)
        bar.SetPosition2(min(1.0, box / width), HEIGHT)
