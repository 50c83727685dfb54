"""Measures of what an image shows, shared by the editor's and the command line's pixel tests."""
from __future__ import annotations

from typing import Any, Iterable

import numpy as np


def rendered(window: Any) -> np.ndarray:
    """The editor's view as a user sees it, (rows, columns, rgb), row 0 at the top."""
    window.plotter.render()
    return np.asarray(window.plotter.screenshot(None, return_img=True))[..., :3].astype(int)


def rendered_without(window: Any, actors: Iterable[Any]) -> np.ndarray:
    """The view rendered with ``actors`` hidden (shown again after)."""
    actors = list(actors)
    for actor in actors:
        actor.SetVisibility(False)
    try:
        return rendered(window)
    finally:
        for actor in actors:
            actor.SetVisibility(True)


def rendered_alone(window: Any, keep: list[Any]) -> np.ndarray:
    """The view rendered with only the actors ``keep`` of its renderer visible."""
    actors = window.plotter.renderer.GetActors()
    shown = (actors.GetItemAsObject(i) for i in range(actors.GetNumberOfItems()))
    return rendered_without(window, [a for a in shown if a.GetVisibility() and a not in keep])


def band_steps(mask: np.ndarray, left: int, right: int, gaps: bool = False) -> tuple[float, np.ndarray]:
    """Of a band of pixels (a drawn line) between the columns ``left`` and ``right``, where it runs
    nearly level (its top edge within 2 px over three columns): the share of columns where that
    edge bends by 2 px or more (a notch or a bead; a smooth edge bends by a pixel at most), and
    its thickness there. ``gaps``: columns where something else covers the band (a knot marker)
    are left out, and so are the triples of columns around them."""
    columns = mask[:, left:right]
    present = columns.any(axis=0)
    assert present.all() or (gaps and present.mean() > 0.8), "the band is unbroken"
    top = columns.argmax(axis=0).astype(int)
    whole = present[2:] & present[1:-1] & present[:-2]
    level = (np.abs(top[2:] - top[:-2]) <= 2) & whole
    assert level.sum() >= 20, "the band runs level somewhere"
    bends = np.abs(np.diff(top, 2))
    return float((bends[level] >= 2).mean()), columns.sum(axis=0)[1:-1][level]
