"""Whether a render shows anything of its design: ``knotwork render`` must not write a blank
image and say it wrote the design (a design with one coordinate of 1e16 wrote a blank PNG and
exited 0: framed whole, its surfaces are 9 wide in a view 1e16 high).

Two checks: before drawing, each visible object's width against one pixel of an image that frames
the whole design (:func:`scale_notes`: the 1e16 design's objects are 9 wide in a frame of 1e16,
the first a needle of that width); after drawing, the image against the same view drawn without
any actor (:func:`drawn_image`: equal pixel for pixel, it shows nothing of the design)."""
from __future__ import annotations

from typing import Any

import numpy as np

from core.design.model import Design, DesignObject


class NothingDrawn(RuntimeError):
    """The design has objects to show and the image would show none of them; the message says
    why in one line."""


def _background(plotter: Any, transparent: bool, size: list[int]) -> np.ndarray:
    """The same view drawn without any actor."""
    shown = [actor for actor in plotter.actors.values() if hasattr(actor, "GetVisibility") and actor.GetVisibility()]
    for actor in shown:
        actor.VisibilityOff()
    try:
        return np.asarray(plotter.screenshot(None, transparent_background=transparent, window_size=size,
                                             return_img=True))
    finally:
        for actor in shown:
            actor.VisibilityOn()


def _extent(obj: DesignObject) -> float:
    """How wide an object draws: a curve its largest extent, a surface its second largest (a
    surface thinner than a pixel is a line, however long)."""
    spans = np.sort(np.ptp(obj.points3d(), axis=0))[::-1]
    return float(spans[0] if len(obj.directions) == 1 else spans[1])


def too_small(design: Design, size: tuple[int, int]) -> list[tuple[str, float, float]]:
    """The visible objects narrower than one pixel of an image of ``size`` that frames the whole
    design: (name, its width, the design's size)."""
    shown = [o for o in design.objects if o.display.visible]
    if not shown:
        return []
    points = np.concatenate([o.points3d() for o in shown])
    whole = float(np.linalg.norm(np.ptp(points, axis=0)))
    pixel = whole / max(size)
    # a point object is a dot of a fixed pixel size, never too small to draw
    return [(o.name, _extent(o), whole) for o in shown if o.directions and _extent(o) < pixel]


def scale_notes(design: Design, size: tuple[int, int]) -> list[str]:
    """Notes on the objects an image of ``size`` shows as less than a pixel wide; NothingDrawn
    when that is every visible object (the image would be blank, or a speck)."""
    small = too_small(design, size)
    shown = [o for o in design.objects if o.display.visible]
    if shown and len(small) == len(shown):
        widest = max(small, key=lambda item: item[1])
        raise NothingDrawn(f"nothing drawn: every visible object is narrower than a pixel of a {size[0]}x{size[1]} "
                           f"image of the whole design (it spans {widest[2]:.3g}; the widest object, "
                           f"{widest[0][:60]!r}, {widest[1]:.3g} across); no image written")
    return [f"object {name[:60]!r}: narrower than a pixel in this image ({width:.3g} across, the design "
            f"{whole:.3g}); it shows as a dot or a line" for name, width, whole in small]


def drawn_image(plotter: Any, design: Design, transparent: bool, size: tuple[int, int]) -> np.ndarray:
    """The plotter's image of ``design``, or :class:`NothingDrawn` when the design has visible
    objects and the image is, pixel for pixel, the view without them (an empty design, or one
    with every object hidden, draws truthfully)."""
    window = list(size)
    image = np.asarray(plotter.screenshot(None, transparent_background=transparent, window_size=window,
                                          return_img=True))
    if any(o.display.visible for o in design.objects) and np.array_equal(image, _background(plotter, transparent,
                                                                                             window)):
        raise NothingDrawn("nothing drawn: none of its visible objects shows in the image; no image written")
    return image


def save_png(image: np.ndarray, target: Any) -> None:
    """Write the image as pyvista's screenshot does (PIL)."""
    from PIL import Image

    Image.fromarray(image).save(target)
