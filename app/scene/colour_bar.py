"""The colour bar of a surface coloured by curvature, laid out in pixels so that its title and
labels stay whole inside the view at any view size.

VTK's ``vtkScalarBarActor`` centres its title over a box given as a share of the view; with
fixed font sizes a title wider than that box spills past the view's right edge. Here the box is
sized from the measured texts instead: a thin bar, the labels beside it, a title of two lines
(what is shown, then the surface's name, elided with "..." when the view is too narrow), all
right-aligned a margin from the view's edge, as ParaView places its colour legend. The layout is
checked at the start of every frame and changes only when the view's size or the texts do.
"""
from __future__ import annotations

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


class ColourBarLayout:
    """Keeps the scalar bar ``bar`` of ``renderer`` inside the view: ``heading`` (e.g. "Gaussian
    curvature K") over ``name``; call :meth:`close` when the bar is removed."""

    def __init__(self, renderer: Any, bar: Any, heading: str, name: str) -> None:
        self.renderer, self.bar, self.heading, self.name = renderer, bar, heading, name
        self._key: tuple[Any, ...] | None = None
        bar.SetBarRatio(0.3)
        bar.SetVerticalTitleSeparation(TITLE_GAP)
        for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
            prop.SetBackgroundColor(1.0, 1.0, 1.0)        # legible over the surface and the grid
            prop.SetBackgroundOpacity(0.65)
        bar.GetTitleTextProperty().SetLineSpacing(1.1)
        self._observer = renderer.AddObserver("StartEvent", self._layout)
        self._layout()

    def close(self) -> None:
        if self._observer is not None:
            self.renderer.RemoveObserver(self._observer)
            self._observer = None

    def _labels(self) -> list[str]:
        lo, hi = self.bar.GetLookupTable().GetRange()
        fmt = self.bar.GetLabelFormat()
        return [fmt % value for value in (lo, 0.5 * (lo + hi), hi)]

    def _layout(self, *_: Any) -> None:
        width, height = self.renderer.GetSize()
        if width <= 0 or height <= 0:
            return
        labels = self._labels()
        key = (width, height, tuple(labels))
        if key == self._key:
            return
        self._key = key
        dpi = self.renderer.GetRenderWindow().GetDPI() if self.renderer.GetRenderWindow() else 72
        bar, title_prop = self.bar, self.bar.GetTitleTextProperty()
        room = max(40, int(MOST_WIDTH * width) - 2 * MARGIN)
        lines = [elided(title_prop, self.heading, room, dpi), elided(title_prop, self.name, room, dpi)]
        bar.SetTitle("\n".join(lines))
        label_width = max(text_width(bar.GetLabelTextProperty(), text, dpi) for text in labels)
        title_width = max(text_width(title_prop, line, dpi) for line in lines)
        box = max(title_width + 4, BAR_PIXELS + MARGIN // 2 + label_width + 4)
        bar.SetBarRatio(min(0.9, BAR_PIXELS / box))
        bar.SetPosition(max(0.0, 1.0 - (box + MARGIN) / width), BOTTOM)
        bar.SetPosition2(min(1.0, box / width), HEIGHT)
