"""What goes on the clipboard and what a paste may bring back (no Qt here).

* Objects go as a design file holding just them (``core.design.io.dumps``): a paste reads them
  back with the file loader (:func:`core.design.io.loads`) — every rule and limit of a design
  file holds for a paste.
* Control points go as ``x y z`` lines (17 significant digits: the floats come back exactly);
  text of such lines (spaces, tabs, commas; ``#`` comments) pastes as points, read by
  :mod:`core.design.point_files`.

The text is refused before it is parsed when it is longer than :data:`MAX_CHARS`, and a point
paste holds at most :data:`MAX_POINTS` points. A refusal is one :class:`ClipboardError` naming
the rule; nothing has been changed by then.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from core.design.io import DesignFileError, dumps, loads
from core.design.limits import MAX_COORDINATE
from core.design.model import Design, DesignObject
from core.design.point_files import PointFileError, parse_point_lines
from core.errors import SplineError

MIME = "application/x-knotwork-design+json"
MAX_CHARS = 16 * 2**20            # a 40 x 40 net is about 0.1 MB of design text
MAX_POINTS = 100_000


class ClipboardError(SplineError):
    """The clipboard's content cannot be pasted (the message says why)."""


@dataclass(frozen=True)
class Pasted:
    """What a paste brings: objects (from design text) or points (n, 2 or 3) — one of them."""

    objects: tuple[DesignObject, ...] = ()
    points: np.ndarray | None = None


def objects_text(objects: list[DesignObject]) -> str:
    """Design-file text holding just ``objects`` (what Copy puts on the clipboard)."""
    return dumps(Design(tuple(objects)))


def points_text(points: np.ndarray) -> str:
    """One ``x y z`` line per point, exact (``%.17g``)."""
    return "".join(" ".join(f"{float(c):.17g}" for c in row) + "\n" for row in np.atleast_2d(points))


def parse(text: str) -> Pasted:
    """Objects from design text (it starts with ``{``), else points from ``x y z`` lines."""
    if len(text) > MAX_CHARS:
        raise ClipboardError(f"clipboard: {len(text):,} characters is more than the {MAX_CHARS // 2**20} MB "
                             "a paste may hold")
    body = text.lstrip("\ufeff \t\r\n")
    if not body:
        raise ClipboardError("clipboard: it holds no text")
    if body.startswith("{"):
        try:
            design = loads(body)
        except DesignFileError as exc:
            shown = "; ".join(exc.errors[:3]) + (f" (and {len(exc.errors) - 3} more)" if len(exc.errors) > 3 else "")
            raise ClipboardError(f"clipboard: not a valid design — {shown}") from None
        if not design.objects:
            raise ClipboardError("clipboard: the design holds no objects")
        return Pasted(objects=design.objects)
    lines = body.splitlines()
    if len(lines) > MAX_POINTS + 1000:          # comments and blank lines allowed, within reason
        raise ClipboardError(f"clipboard: {len(lines):,} lines is more than the {MAX_POINTS:,} points a paste "
                             "may hold")
    try:
        points = parse_point_lines(lines)
    except PointFileError as exc:
        raise ClipboardError(f"clipboard: neither a design nor 'x y z' lines — {exc}") from None
    if len(points) == 0:
        raise ClipboardError("clipboard: no points in the text")
    if len(points) > MAX_POINTS:
        raise ClipboardError(f"clipboard: {len(points):,} points is more than the {MAX_POINTS:,} a paste may hold")
    if np.any(np.abs(points) > MAX_COORDINATE):
        raise ClipboardError(f"clipboard: a coordinate is beyond ±{MAX_COORDINATE:g}, the range of a design")
    return Pasted(points=points)
