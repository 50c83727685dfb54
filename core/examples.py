"""The lecture notes' examples as designs (``python -m core.examples OUT_DIR`` writes the files
in ``resources/examples/``; a test checks that the committed files match this code)."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from .constructions import circle, quarter_cylinder
from .curve import BSplineCurve
from .design import CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject
from .fitting import interpolate
from .io import save_design
from .surface import BSplineSurface

SEVEN = np.array([[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 2, 0], [4, -1, 0], [5, 2, 0], [6, 0, 0]], float)
DEFAULT_EXAMPLE = "seven-point-cubic.json"


def _curve(name: str, curve: BSplineCurve, color: str, **display: object) -> CurveObject:
    return CurveObject(name, curve, CurveDisplay(color=color, **display))  # type: ignore[arg-type]


def seven_point_cubic() -> Design:
    return Design((_curve("cubic, 7 points", BSplineCurve(SEVEN, 3), "#1f77b4"),))


def repeated_middle_knot() -> Design:
    knots = [0, 0, 0, 0, 0.5, 0.5, 0.5, 1, 1, 1, 1]
    return Design((_curve("uniform knots", BSplineCurve(SEVEN, 3), "#9e9e9e", show_polygon=False),
                   _curve("middle knot x3", BSplineCurve(SEVEN, 3, knots=knots), "#d62728")))


def closed_seven_points() -> Design:
    return Design((_curve("closed cubic", BSplineCurve(SEVEN, 3, mode="closed"), "#2ca02c"),))


def weight_five() -> Design:
    w = [1, 1, 1, 5, 1, 1, 1]
    return Design((_curve("all weights 1", BSplineCurve(SEVEN, 3), "#9e9e9e", show_polygon=False),
                   _curve("middle weight 5", BSplineCurve(SEVEN, 3, weights=w), "#d62728")))


def degrees_side_by_side() -> Design:
    colors = ("#1f77b4", "#ff7f0e", "#2ca02c")
    return Design(tuple(_curve(f"degree {p}", BSplineCurve(SEVEN + [8.0 * (p - 1), 0, 0], p), colors[p - 1])
                        for p in (1, 2, 3)))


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
    return Design(tuple(objects))


def multiple_points_vs_knots() -> Design:
    base = np.array([[0, 0, 0], [1, 3, 0], [3, 4, 0], [5, 3, 0], [6, 0, 0]], float)
    doubled = np.insert(base, 2, base[2], axis=0)
    tripled = np.insert(doubled, 2, base[2], axis=0)
    knot_pts = np.array([[0, 0, 0], [0.5, 2, 0], [1, 3, 0], [3, 4, 0], [5, 3, 0], [5.5, 2, 0], [6, 0, 0]], float)
    knots = [0, 1, 2, 3, 4, 4, 4, 5, 6, 7, 8]
    return Design((
        _curve("uniform", BSplineCurve(base, 3, mode="open"), "#1f77b4"),
        _curve("double control point", BSplineCurve(doubled + [8, 0, 0], 3, mode="open"), "#ff7f0e"),
        _curve("triple control point", BSplineCurve(tripled + [16, 0, 0], 3, mode="open"), "#2ca02c"),
        _curve("triple knot t=4", BSplineCurve(knot_pts + [24, 0, 0], 3, knots=knots, mode="open"), "#d62728"),
    ))


def rational_circle() -> Design:
    c = circle(2.0)
    pts = np.column_stack([c.control_points, np.zeros(9)])
    return Design((_curve("circle r=2", c.with_control_points(pts), "#9467bd", show_hull=True),))


def helix() -> Design:
    t = np.linspace(0, 6 * np.pi, 37)
    pts = np.column_stack([2 * np.cos(t), 2 * np.sin(t), 0.4 * t])
    return Design((_curve("helix", interpolate(pts, 3), "#17becf", show_points=False),))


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
    return Design(tuple(objects))


def right_angle_tube() -> Design:
    return Design((SurfaceObject("right-angle cylindrical tube", quarter_cylinder(1.0, 2.0),
                                 SurfaceDisplay(color="#ff7f0e", show_isolines=True)),))


def tubes() -> Design:
    pts = SEVEN + np.column_stack([np.zeros(7), np.zeros(7), np.linspace(0, 3, 7)])
    radii = (0.1, 0.4, 0.15, 0.5, 0.15, 0.4, 0.1)
    return Design((
        _curve("tube r=0.2", BSplineCurve(pts, 3), "#1f77b4", tube_radius=0.2, show_polygon=False),
        _curve("tube, radius per point", BSplineCurve(pts + [0, 6, 0], 3), "#d62728", radii=radii),
    ))


def bezier_patch() -> Design:
    u, v = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    z = np.array([[0, 1, 1, 0], [1, 3, 3, 1], [1, 3, -1, 1], [0, 1, 1, 0]], float)
    net = np.stack([u, v, z], axis=2)
    return Design((SurfaceObject("bicubic Bezier patch", BSplineSurface(net, 3),
                                 SurfaceDisplay(color="#8c564b", color_mode="checker")),))


EXAMPLES = {
    "seven-point-cubic.json": seven_point_cubic,
    "repeated-middle-knot.json": repeated_middle_knot,
    "closed-cubic.json": closed_seven_points,
    "weight-five.json": weight_five,
    "degrees-1-2-3.json": degrees_side_by_side,
    "degree-6-interior-knots.json": degree_six_knots,
    "multiple-points-vs-knots.json": multiple_points_vs_knots,
    "rational-circle.json": rational_circle,
    "helix.json": helix,
    "surface-modes.json": surface_modes,
    "right-angle-tube.json": right_angle_tube,
    "tubes.json": tubes,
    "bezier-patch.json": bezier_patch,
}


def main(argv: list[str]) -> int:
    out = Path(argv[0]) if argv else Path(__file__).resolve().parents[1] / "resources" / "examples"
    out.mkdir(parents=True, exist_ok=True)
    for name, build in EXAMPLES.items():
        save_design(build(), out / name, backup=False)
        print(out / name)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
