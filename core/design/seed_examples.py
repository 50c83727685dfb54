"""More of the seeds' examples as designs: each builder returns a :class:`Design`
whose one-line description names its seed; ``core.design.examples.EXAMPLES`` registers them."""
from __future__ import annotations

import numpy as np

from core.construct.cubics import catmull_rom, composite_bezier, cubic_through_four, hermite, natural_cubic
from core.construct.fitting import interpolate
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.ops import to_bezier_segments

from .model import CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject

#: data points shared by the cubic constructions of seed 001 (x increasing, a wave in y)
WAVE = np.array([[0, 0, 0], [1, 2, 0], [2.5, 1.5, 0], [4, 3, 0], [5, 0.5, 0], [6.5, 1, 0]], float)
GREY = "#9e9e9e"


def _curve(name: str, curve: BSplineCurve, color: str, **display: object) -> CurveObject:
    return CurveObject(name, curve, CurveDisplay(color=color, **display))  # type: ignore[arg-type]


def _data_points(name: str, points: np.ndarray) -> CurveObject:
    """Data points drawn as points only (a degree-1 curve with its line and polygon hidden)."""
    return _curve(name, BSplineCurve(points, 1), "#000000", show_curve=False, show_polygon=False,
                  show_knots=False)


# ---------------------------------------------------------------------- seed 000
def surface_degree_one_by_three() -> Design:
    u, v = np.meshgrid(np.arange(4.0), np.arange(6.0), indexing="ij")
    z = np.sin(v) * (1 + 0.3 * u)
    net = np.stack([u * 1.5, v, z], axis=2)
    return Design((SurfaceObject("degree 1 x 3", BSplineSurface(net, (1, 3)),
                                 SurfaceDisplay(color="#2ca02c", show_isolines=True)),),
                  description="Seed 000: a surface of degree 1 in u (straight rulings between the "
                              "rows) and degree 3 in v")


def surface_clamped_closed() -> Design:
    angle = np.arange(8) * 2 * np.pi / 8
    heights = np.arange(5.0)
    radius = 1.5 + 0.5 * np.sin(heights)[:, None]
    net = np.stack([radius * np.cos(angle)[None, :], radius * np.sin(angle)[None, :],
                    np.broadcast_to(heights[:, None], (5, 8))], axis=2)
    surface = BSplineSurface(net, 3, mode=("clamped", "closed"))
    return Design((SurfaceObject("clamped in u, closed in v", surface, SurfaceDisplay(color="#1f77b4")),),
                  description="Seed 000: a bicubic surface clamped in u and closed in v: every "
                              "v-isoline is a closed curve, so the surface is a tube")


def weights_below_one() -> Design:
    pts = np.array([[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 2, 0], [4, -1, 0], [5, 2, 0], [6, 0, 0]], float)
    objects = [_curve("all weights 1", BSplineCurve(pts, 3), GREY, show_polygon=False)]
    for w, color in ((0.5, "#ff7f0e"), (0.1, "#d62728")):
        weights = [1, 1, 1, w, 1, 1, 1]
        objects.append(_curve(f"middle weight {w}", BSplineCurve(pts, 3, weights=weights), color,
                              show_polygon=w == 0.1, show_points=w == 0.1))
    return Design(tuple(objects), description="Seed 000: weights below 1 on the middle point push "
                  "the NURBS curve away from it (0.5 orange, 0.1 red; all weights 1 grey)")


def local_modification() -> Design:
    """Seed 000's local modification scheme: moving p3,2 of a clamped bicubic 10 x 9 net changes
    the surface only over [u3, u7) x [v2, v6), where N3,3(u) N2,3(v) is not zero."""
    u, v = np.meshgrid(np.arange(10.0), np.arange(9.0), indexing="ij")
    net = np.stack([u, v, 0.4 * np.sin(u) * np.cos(v / 2)], axis=2)
    moved = net.copy()
    moved[3, 2, 2] += 3.0
    return Design((
        SurfaceObject("before", BSplineSurface(net, 3), SurfaceDisplay(color=GREY, opacity=0.5, show_net=False,
                                                                       show_points=False)),
        SurfaceObject("p3,2 moved up by 3", BSplineSurface(moved, 3),
                      SurfaceDisplay(color="#ff7f0e", show_isolines=True)),
    ), description="Seed 000: the local modification scheme: moving p3,2 changes the bicubic surface "
                   "only where N3,3(u) N2,3(v) is not zero (grey: before)")


BASIS_ROW = 2


def basis_2d_row() -> Design:
    """Seed 000's figures of the 2-D basis functions of p2,0 .. p2,5 on a bicubic 6 x 6 net: along
    one row N2,3(u) stays the same while N_j,3(v) moves across the v domain."""
    u, v = np.meshgrid(np.arange(6.0), np.arange(6.0), indexing="ij")
    net = np.stack([u, v, 0.3 * np.cos(u) * np.sin(v)], axis=2)
    return Design((SurfaceObject(f"row i = {BASIS_ROW} of a bicubic net", BSplineSurface(net, 3),
                                 SurfaceDisplay(color="#9467bd", show_isolines=True)),),
                  description=f"Seed 000: the 2-D basis functions N{BASIS_ROW},3(u) N_j,3(v) of the row "
                              f"p{BASIS_ROW},0 .. p{BASIS_ROW},5: select a point of row i = {BASIS_ROW} "
                              "and see its function in the 2-D basis tab")


# ---------------------------------------------------------------------- seed 001
def local_control() -> Design:
    """Seed 001's uniform cubic on ten points, and P4 moved twice (P'4, P''4): each position
    changes only the four segments over [t4, t8)."""
    x = np.arange(10.0)
    pts = np.column_stack([x, np.where(x % 2 == 0, 0.0, 2.0), np.zeros(10)])
    objects = [_curve("P0..P9", BSplineCurve(pts, 3, mode="open"), "#1f77b4")]
    for name, dy, color in (("P'4", 2.5, "#ff7f0e"), ("P''4", 5.0, "#d62728")):
        moved = pts.copy()
        moved[4, 1] += dy
        objects.append(_curve(name, BSplineCurve(moved, 3, mode="open"), color, show_polygon=False,
                              show_points=False))
    return Design(tuple(objects), description="Seed 001: local control of a uniform cubic on ten "
                  "points: moving P4 (to P'4, P''4) changes only the four segments it scales")


def classic_cubics() -> Design:
    tangents = np.gradient(WAVE, np.linspace(0, 1, len(WAVE)), axis=0)
    below = np.array([0, -4.0, 0])
    return Design((
        _curve("natural cubic", natural_cubic(WAVE), "#1f77b4"),
        _data_points("data points", WAVE),
        _data_points("data points (Hermite)", WAVE + below),
        _curve("Hermite", hermite(WAVE + below, tangents, np.linspace(0, 1, len(WAVE))), "#ff7f0e"),
        _data_points("data points (Catmull-Rom)", WAVE + 2 * below),
        _curve("Catmull-Rom", catmull_rom(WAVE + 2 * below, ends="duplicate"), "#2ca02c"),
    ), description="Seed 001: the same six points through a natural cubic (C2, global), a Hermite "
                   "curve (C1, given tangents) and a Catmull-Rom spline (local)")


def rational_cubic_bezier() -> Design:
    pts = np.array([[0, 0, 0], [1, 3, 0], [4, 3, 0], [5, 0, 0]], float)
    return Design((
        _curve("weights 1, 1, 1, 1", BSplineCurve(pts, 3), GREY, show_polygon=False),
        _curve("weights 1, 4, 0.5, 1", BSplineCurve(pts, 3, weights=[1, 4, 0.5, 1]), "#9467bd",
               show_hull=True),
    ), description="Seed 001: a rational cubic Bezier curve (weights 1, 4, 0.5, 1) beside the "
                   "polynomial one on the same four points")


def quadratic_de_boor() -> Design:
    pts = np.array([[0, 0, 0], [1, 3, 0], [3, 3.5, 0], [4.5, 1, 0], [6, 3, 0], [7, 0, 0]], float)
    return Design((_curve("uniform quadratic", BSplineCurve(pts, 2, mode="open"), "#d62728"),),
                  description="Seed 001: a uniform quadratic B-spline, drawn by de Boor's two "
                              "interpolation steps (View › Construction at t)")


# ---------------------------------------------------------------------- seed 002
def twisted_cubic() -> Design:
    u = np.array([-1, -1 / 3, 1 / 3, 1])
    samples = np.column_stack([2 * u, 2 * u**2, 2 * u**3])
    return Design((_curve("twisted cubic (2u, 2u^2, 2u^3)", cubic_through_four(samples), "#17becf", show_hull=True),),
                  description="Seed 002: the twisted cubic (u, u^2, u^3), u in [-1, 1] (scaled by 2), "
                              "exactly, as one cubic Bezier curve")


def cubic_through_four_points() -> Design:
    data = np.array([[0, 0, 0], [1, 2, 0], [3, 2.5, 0], [4, 0, 0]], float)
    return Design((_data_points("p0..p3 at u = 0, 1/3, 2/3, 1", data),
                   _curve("interpolating cubic", cubic_through_four(data), "#1f77b4")),
                  description="Seed 002: the cubic through four points at u = 0, 1/3, 2/3, 1 (its "
                              "Bezier points solve the Bernstein system)")


def de_casteljau_three_quarters() -> Design:
    pts = np.array([[0, 0, 0], [1, 3, 0], [4, 3.5, 0], [5, 0.5, 0]], float)
    return Design((_curve("cubic Bezier", BSplineCurve(pts, 3), "#d62728"),),
                  description="Seed 002: a cubic Bezier curve; de Casteljau's construction at "
                              "u = 0.75 (View › Construction at t)")


def polynomial_wiggle() -> Design:
    x = np.arange(7.0)
    data = np.column_stack([x, np.where((x >= 2) & (x <= 4), 2.0, 0.0), np.zeros(7)])
    return Design((_curve("one polynomial of degree 6", interpolate(data, 6, "uniform"), "#d62728",
                          show_polygon=False, show_points=False, samples_per_span=192),
                   _curve("cubic B-spline", interpolate(data, 3, "uniform"), "#1f77b4",
                          show_polygon=False, show_points=False),
                   _data_points("data points", data)),
                  description="Seed 002: interpolating seven points with one polynomial of degree 6 "
                              "wiggles (red); a cubic B-spline through them wiggles far less (blue)")


def joined_bezier_segments() -> Design:
    """The Bézier pieces of a uniform cubic (C2 on equal intervals), bent at the joints; joining
    them with C0, C1 and C2 restores more and more of the original's smoothness."""
    smooth = BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 2, 0], [4, -1, 0], [6, -1, 0], [7, 1, 0]], 3, mode="open")
    segments = np.array([points for points, _ in to_bezier_segments(smooth)])
    segments[1] += [[0.5, 0.8, 0], [0, 0.6, 0], [0, -0.7, 0], [0, 0, 0]]
    segments[2] += [[0, -0.6, 0], [0.4, 0.9, 0], [0, -0.8, 0], [0, 0, 0]]
    colors = ("#d62728", "#ff7f0e", "#2ca02c")
    objects = tuple(_curve(f"C{k} joins", composite_bezier(segments + [0, -4.0 * k, 0], k), colors[k])
                    for k in range(3))
    return Design(objects, description="Seed 002: three cubic Bezier segments joined with C0 (red), "
                  "C1 (orange) and C2 (green) continuity")


SEED_EXAMPLES = {
    "surface-degree-1x3.json": surface_degree_one_by_three,
    "surface-clamped-closed.json": surface_clamped_closed,
    "weights-below-one.json": weights_below_one,
    "natural-hermite-catmull-rom.json": classic_cubics,
    "local-modification.json": local_modification,
    "basis-2d-row.json": basis_2d_row,
    "local-control.json": local_control,
    "rational-cubic-bezier.json": rational_cubic_bezier,
    "quadratic-de-boor.json": quadratic_de_boor,
    "twisted-cubic.json": twisted_cubic,
    "cubic-through-four-points.json": cubic_through_four_points,
    "de-casteljau-075.json": de_casteljau_three_quarters,
    "polynomial-wiggle.json": polynomial_wiggle,
    "joined-bezier-segments.json": joined_bezier_segments,
}
