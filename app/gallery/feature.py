"""Help › Examples…: the lecture notes' examples as a gallery; an example opens as a new,
untitled design (the shipped file is never the save target), with the overlay that makes its
point switched on."""
from __future__ import annotations

from pathlib import Path
from typing import Callable

from PyQt6.QtCore import Qt

from app.actions import ActionSpec
from app.editor import EditorContext, Feature
from app.files.controller import FileController
from core.design.io import load_shipped
from core.design.seed_examples import BASIS_ROW

from .gallery import ExamplesGallery

#: the overlay that makes an example's point, switched on when the gallery opens it:
#: (overlay, fraction of the domain for the construction)
EXAMPLE_OVERLAYS: dict[str, tuple[str, float | None]] = {
    "de-casteljau-075.json": ("construction", 0.75),
    "quadratic-de-boor.json": ("construction", 0.5),
    "seven-point-cubic.json": ("construction", 0.5),
    "rational-cubic-bezier.json": ("construction", 0.5),
    "polynomial-wiggle.json": ("comb", None),
    "joined-bezier-segments.json": ("comb", None),
    "natural-hermite-catmull-rom.json": ("comb", None),
    "repeated-middle-knot.json": ("strong_hull", None),
    "basis-2d-row.json": ("basis_2d", None),
}

#: the point of the first object an example selects when it opens (its overlay shows that point)
EXAMPLE_POINTS: dict[str, object] = {"basis-2d-row.json": (BASIS_ROW, 2)}


class Examples:
    """Opens examples; ``highlight(name, fraction)`` switches on the overlay an example needs."""

    def __init__(self, ctx: EditorContext, files: FileController,
                 highlight: Callable[[str, float | None], None]) -> None:
        self.ctx, self.files, self.highlight = ctx, files, highlight

    def show_gallery(self) -> ExamplesGallery:
        gallery = ExamplesGallery(self.open_example, self.ctx.parent)
        gallery.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        gallery.show()
        return gallery

    def open_example(self, path: Path) -> bool:
        if not self.files.new(load_shipped(path)):
            return False
        doc = self.ctx.doc
        if path.name in EXAMPLE_POINTS and doc.ids():
            doc.select(doc.ids()[0], EXAMPLE_POINTS[path.name])
        name, fraction = EXAMPLE_OVERLAYS.get(path.name, (None, None))
        if name is not None:
            self.highlight(name, fraction)
        return True


def build(ctx: EditorContext, files: FileController,
          highlight: Callable[[str, float | None], None]) -> tuple[Feature, Examples]:
    examples = Examples(ctx, files, highlight)
    spec = ActionSpec("help.examples", "Help", "&Examples…", examples.show_gallery,
                      tip="The lecture notes' examples: thumbnails, what each shows, which seed", section="learn")
    return Feature(actions=[spec]), examples
