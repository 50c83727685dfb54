"""How a surface is shaded, apart from its view: zebra stripes, the checker texture and the
colour range of a curvature field (used by the surface and trimmed-surface views)."""
from __future__ import annotations

import numpy as np
import pyvista as pv

CHECKER_CELLS = 8
ZEBRA_STRIPES = 12                          # stripe pairs over the half turn of the normal
ZEBRA_DIRECTION = np.array([1.0, 0.0, 0.0])
ZEBRA_COLOURS = ("#151515", "#f2f2f2")


def zebra_field(normals: np.ndarray, stripes: int = ZEBRA_STRIPES) -> np.ndarray:
    """Zebra stripes: a value in [0, 1] that alternates with the angle between the unit normal
    and a fixed direction, so the stripes are continuous where the surface is G1 and bend
    smoothly where it is G2 — kinks and jumps in them show where continuity is lost."""
    angle = np.arccos(np.clip(normals @ ZEBRA_DIRECTION, -1.0, 1.0))
    return 0.5 + 0.5 * np.cos(2 * stripes * angle)


def checker_texture(cells: int = CHECKER_CELLS, pixels: int = 32) -> pv.Texture:
    """A cells x cells checkerboard covering the unit square of texture coordinates."""
    ij = np.add.outer(np.arange(cells * pixels) // pixels, np.arange(cells * pixels) // pixels) % 2
    image = np.where(ij[..., None] == 0, [235, 235, 235], [40, 40, 40]).astype(np.uint8)
    return pv.Texture(image)


def curvature_limits(field: np.ndarray) -> list[float]:
    """Colour range of a curvature field: robust percentiles of its finite values (creases and
    near-singular points produce a few huge values); a constant field is centred so it shows
    the middle colour."""
    field = field[np.isfinite(field)]
    if field.size == 0:
        return [-1.0, 1.0]
    lo, hi = (float(x) for x in np.percentile(field, [3, 97]))
    if hi - lo <= 1e-9 * max(1.0, abs(lo), abs(hi)):
        half = max(0.5 * abs(lo), 1e-6)
        return [lo - half, hi + half]
    if lo < 0 < hi:
        limit = max(-lo, hi)
        return [-limit, limit]
    return [lo, hi]
