"""The lecture notes' examples as designs (``python -m core.design.examples OUT_DIR`` writes the files
in ``resources/examples/``; a test checks that the committed files match this code)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from core.construct.conics import circle, quarter_cylinder
from core.construct.fitting import interpolate
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .io import save_design, write_shipped_digests
from .model import CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject
from .seed_examples import SEED_EXAMPLES

SEVEN = np.array([[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 2, 0], [4, -1, 0], [5, 2, 0], [6, 0, 0]], float)
DEFAULT_EXAMPLE = "seven-point-cubic.json"
#: the name of the curve the editor starts with and File › New makes (one name for the one curve)
SEED_CURVE_NAME = "seed cubic"
SEED_CURVE_COLOUR = "#1f77b4"


def _curve(name: str, curve: BSplineCurve, color: str, **display: object) -> CurveObject:
    return CurveObject(name, curve, CurveDisplay(color=color, **display))  # type: ignore[arg-type]


def seed_curve() -> CurveObject:
    """The seven-point cubic, as the editor starts with it and File › New makes it."""
    return _curve(SEED_CURVE_NAME, BSplineCurve(SEVEN, 3), SEED_CURVE_COLOUR)


def seven_point_cubic() -> Design:
    return Design((seed_curve(),),
                  description="Seed 000: a cubic B-spline on seven control points, clamped so it "
                              "passes through the end points")


def repeated_middle_knot() -> Design:
    knots = [0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1]
    return Design((_curve("uniform knots", BSplineCurve(SEVEN, 3), "#9e9e9e", show_polygon=False),
                   _curve("middle knot x3", BSplineCurve(SEVEN, 3, knots=knots), "#d62728")),
                  description="Seed 000: repeating the middle knot three times lowers the cubic's "
                              "smoothness there to C0 (red) against uniform knots (grey)")


def closed_seven_points() -> Design:
    return Design((_curve("closed cubic", BSplineCurve(SEVEN, 3, mode="closed"), "#2ca02c"),),
                  description="Seed 000: the seven points as a smoothly closed (periodic, C2) cubic")


def weight_five() -> Design:
    w = [1, 1, 1, 5, 1, 1, 1]
    return Design((_curve("all weights 1", BSplineCurve(SEVEN, 3), "#9e9e9e", show_polygon=False),
                   _curve("middle weight 5", BSplineCurve(SEVEN, 3, weights=w), "#d62728")),
                  description="Seed 000: weight 5 on the middle point pulls the NURBS curve (red) "
                              "towards it; all weights 1 in grey")


def degrees_side_by_side() -> Design:
    colors = ("#1f77b4", "#ff7f0e", "#2ca02c")
    return Design(tuple(_curve(f"degree {p}", BSplineCurve(SEVEN + [8.0 * (p - 1), 0, 0], p), colors[p - 1])
                        for p in (1, 2, 3)),
                  description="Seed 000: the seven points at degrees 1, 2 and 3: the higher the "
                              "degree, the smoother the curve")


def degree_six_knots() -> Design:
    i = np.arange(10)
    pts = np.column_stack([i, np.where(i % 2 == 0, 0.0, 3.0) + 0.3 * i, np.zeros(10)])
    patterns = (((0.25, 0.5, 0.75), "#d62728"), ((0.25, 0.25, 0.75), "#1f77b4"),
                ((0.25, 0.25, 0.25), "#000000"))
    objects = []
    for inner, color in patterns:
        knots = [0.0] * 7 + list(inner) + [1.0] * 7
        objects.append(_curve("interior " + ", ".join(map(str, inner)), BSplineCurve(pts, 6, knots=knots),
                              color, show_polygon=color == "#d62728", show_points=color == "#d62728"))
    return Design(tuple(objects), description="Seed 002: ten points, degree 6, interior knots "
                  "(0.25, 0.5, 0.75) red, (0.25, 0.25, 0.75) blue, (0.25, 0.25, 0.25) black")


def multiple_points_vs_knots() -> Design:
    """Seed 001's figures: (a)-(c) five points of a uniform cubic (segments Q3 and Q4) with P1 = P2,
    then P1 = P2 = P3 (Foley, van Dam); then multiple points against multiple knots on one
    control polygon (Watt): the seed's knots t = 0,1,2,3,4,4,4,5,6,7,8 on seven points, and the
    same seven points uniformly knotted with the interpolated point K3 given twice more."""
    base = np.array([[0, 0, 0], [1, 3, 0], [3, 4, 0], [5, 3, 0], [6, 0, 0]], float)
    double, triple = base.copy(), base.copy()
    double[2] = base[1]
    triple[2] = triple[3] = base[1]
    polygon = np.array([[0, 0, 0], [0.5, 2, 0], [1, 3, 0], [3, 4, 0], [5, 3, 0], [5.5, 2, 0], [6, 0, 0]], float)
    tripled_point = np.insert(polygon, 3, [polygon[3], polygon[3]], axis=0)
    knots = [0, 1, 2, 3, 4, 4, 4, 5, 6, 7, 8]
    below = [0, -7, 0]
    return Design((
        _curve("a: P0..P4", BSplineCurve(base, 3, mode="open"), "#1f77b4"),
        _curve("b: P1 = P2", BSplineCurve(double + [8, 0, 0], 3, mode="open"), "#ff7f0e"),
        _curve("c: P1 = P2 = P3", BSplineCurve(triple + [16, 0, 0], 3, mode="open"), "#2ca02c"),
        _curve("multiple knots t=4,4,4", BSplineCurve(polygon + below, 3, knots=knots, mode="open"),
               "#d62728"),
        _curve("multiple points K3 x3", BSplineCurve(tripled_point + below + [8, 0, 0], 3, mode="open"),
               "#9467bd"),
    ), description="Seed 001: multiple control points (a) distinct, (b) P1 = P2, (c) P1 = P2 = P3 "
                   "flatten the cubic; below, multiple knots vs multiple points on one polygon")


def rational_circle() -> Design:
    c = circle(2.0)
    pts = np.column_stack([c.control_points, np.zeros(9)])
    return Design((_curve("circle r=2", c.with_control_points(pts), "#9467bd", show_hull=True),),
                  description="Seed 001: an exact circle as a rational quadratic NURBS, four quarter "
                              "arcs of 9 points (weights 1, sqrt(2)/2, ...)")


def seed_circle_parametrisation() -> Design:
    """Seed 002's x = 2t/(1+t^2), y = (1-t^2)/(1+t^2) for t in [-1, 1]: the upper half circle as two
    rational quadratic Bezier arcs with weights 2, 1, 1 | 1, 1, 2 (the denominator 1 + t^2 in
    Bernstein form), the parameter t itself, beside the 9-point circle."""
    seed = BSplineCurve([[-1, 0, 0], [-1, 1, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]], 2,
                        knots=[-1, -1, -1, 0, 0, 1, 1, 1], weights=[2, 1, 1, 1, 2])
    nine = circle(1.0)
    nine = nine.with_control_points(np.column_stack([nine.control_points + [3.0, 0.0], np.zeros(9)]))
    return Design((_curve("x = 2t/(1+t^2), y = (1-t^2)/(1+t^2)", seed, "#d62728", show_hull=True),
                   _curve("9-point circle", nine, "#9467bd")),
                  description="Seed 002: the circle parametrisation x = 2t/(1+t^2), y = (1-t^2)/(1+t^2), "
                              "t in [-1, 1], as a rational quadratic, beside the 9-point circle")


HELIX_SAMPLES = 73   # 24 per turn: the interpolant's distance to the helix falls as h^4


def helix_deviation(curve: BSplineCurve, radius: float = 2.0, pitch: float = 0.4) -> float:
    """Largest distance from the curve (20001 samples) to the helix (r cos t, r sin t, pitch t):
    Newton's method on the foot point of each sample, started at t = z / pitch."""
    q = curve.evaluate(np.linspace(*curve.domain, 20001))
    t = q[:, 2] / pitch
    for _ in range(8):
        r = np.column_stack([radius * np.cos(t), radius * np.sin(t), pitch * t]) - q
        d1 = np.column_stack([-radius * np.sin(t), radius * np.cos(t), np.full_like(t, pitch)])
        d2 = np.column_stack([-radius * np.cos(t), -radius * np.sin(t), np.zeros_like(t)])
        t -= np.einsum("ij,ij->i", d1, r) / (np.einsum("ij,ij->i", d2, r) + np.einsum("ij,ij->i", d1, d1))
    foot = np.column_stack([radius * np.cos(t), radius * np.sin(t), pitch * t])
    return float(np.linalg.norm(foot - q, axis=1).max())


def helix() -> Design:
    t = np.linspace(0, 6 * np.pi, HELIX_SAMPLES)
    curve = interpolate(np.column_stack([2 * np.cos(t), 2 * np.sin(t), 0.4 * t]), 3)
    return Design((_curve("helix", curve, "#17becf", show_points=False),),
                  description=f"Seed 002: the helix (2 cos u, 2 sin u, 0.4 u), three turns, as a cubic "
                              f"interpolating {HELIX_SAMPLES} samples (A9.1); it stays within "
                              f"{helix_deviation(curve):.1e} of the true helix")


def _torus_net(nu: int = 6, nv: int = 6) -> np.ndarray:
    a = np.arange(nu) * 2 * np.pi / nu
    b = np.arange(nv) * 2 * np.pi / nv
    major, minor = 3.0, 1.2
    x = (major + minor * np.cos(b)[None, :]) * np.cos(a)[:, None]
    y = (major + minor * np.cos(b)[None, :]) * np.sin(a)[:, None]
    z = np.broadcast_to(minor * np.sin(b)[None, :], x.shape)
    return np.stack([x, y, z], axis=2)


def surface_modes() -> Design:
    net = _torus_net()
    objects = []
    for k, (mode, color) in enumerate((("clamped", "#1f77b4"), ("closed", "#2ca02c"), ("open", "#d62728"))):
        surface = BSplineSurface(net + [10.0 * k, 0, 0], 3, mode=(mode, mode))
        objects.append(SurfaceObject(f"{mode} x {mode}", surface, SurfaceDisplay(color=color)))
    return Design(tuple(objects), description="Seed 000: one ring-shaped net as a bicubic surface "
                  "clamped, closed and open in both directions")


def right_angle_tube() -> Design:
    return Design((SurfaceObject("right-angle cylindrical tube", quarter_cylinder(1.0, 2.0),
                                 SurfaceDisplay(color="#ff7f0e", show_isolines=True)),),
                  description="Seed 000: the right-angle cylindrical tube, a NURBS surface (a quarter "
                              "circle swept along z)")


def tubes() -> Design:
    pts = SEVEN + np.column_stack([np.zeros(7), np.zeros(7), np.linspace(0, 3, 7)])
    radii = (0.1, 0.4, 0.15, 0.5, 0.15, 0.4, 0.1)
    return Design((
        _curve("tube r=0.2", BSplineCurve(pts, 3), "#1f77b4", tube_radius=0.2, show_polygon=False),
        _curve("tube, radius per point", BSplineCurve(pts + [0, 6, 0], 3), "#d62728", radii=radii),
    ), description="Seed 000: curves wrapped as tubes, of radius 0.2 and with one radius per "
                   "control point")


def bezier_patch() -> Design:
    u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    z = np.array([[0, 1, 1, 0], [1, 3, 3, 1], [1, 3, -1, 1], [0, 1, 1, 0]], float)
    net = np.stack([u, v, z], axis=2)
    return Design((SurfaceObject("bicubic Bezier patch", BSplineSurface(net, 3),
                                 SurfaceDisplay(color="#8c564b", color_mode="checker")),),
                  description="Seed 001: a bicubic Bezier patch (4 x 4 points, no interior knots), "
                              "checkered over its parameter domain")


EXAMPLES = {
    "seven-point-cubic.json": seven_point_cubic,
    "repeated-middle-knot.json": repeated_middle_knot,
    "closed-cubic.json": closed_seven_points,
    "weight-five.json": weight_five,
    "degrees-1-2-3.json": degrees_side_by_side,
    "degree-6-interior-knots.json": degree_six_knots,
    "multiple-points-vs-knots.json": multiple_points_vs_knots,
    "rational-circle.json": rational_circle,
    "circle-parametrisation.json": seed_circle_parametrisation,
    "helix.json": helix,
    "surface-modes.json": surface_modes,
    "right-angle-tube.json": right_angle_tube,
    "tubes.json": tubes,
    "bezier-patch.json": bezier_patch,
    **SEED_EXAMPLES,
}


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else Path(__file__).resolve().parents[2] / "resources" / "examples"
    out.mkdir(parents=True, exist_ok=True)
    for name, build in EXAMPLES.items():
        save_design(build(), out / name, backup=False)
        print(out / name)
    print(write_shipped_digests(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
