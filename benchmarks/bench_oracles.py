"""Intersection and closest point against OpenCASCADE in one run (ratio = Knotwork / OCCT;
< 1: Knotwork is faster). Each case checks that both agree first (OCCT's projection reports
interior extrema only, so the end / edge points are added to its answer). A closest point reuses
what it prepared for the same curve or surface object (geometry values are immutable); the
"first query" rows time it on a new object each time, preparation included.

Run: ``.venv/bin/python benchmarks/bench_oracles.py`` (needs OCP, the test extra).
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "core"))
from timing import best

from core import BSplineCurve, BSplineSurface, closest_point, intersect
from core.exchange.occt_geometry import to_geom_curve, to_geom_surface
from core.exchange.occt_knots import curve_data, surface_data

RNG = np.random.default_rng(2026)


def row(name: str, ours: float, theirs: float) -> None:
    print(f"{name:<44} {ours * 1e3:10.2f} ms {theirs * 1e3:10.2f} ms {ours / theirs:8.2f}")


def closest_curves() -> None:
    from OCP.GeomAPI import GeomAPI_ProjectPointOnCurve
    from OCP.gp import gp_Pnt

    for n, p in ((10, 3), (100, 3), (1000, 5)):
        curve = BSplineCurve(RNG.uniform(-1, 1, (n, 3)), p, weights=RNG.uniform(0.5, 2, n))
        geom = to_geom_curve(curve_data(curve))
        points = RNG.uniform(-1.5, 1.5, (10, 3))
        for q in points:
            d = closest_point(curve, q)[2]
            pr = GeomAPI_ProjectPointOnCurve(gp_Pnt(*q), geom)
            ends = float(np.linalg.norm(curve.evaluate(list(curve.domain)) - q, axis=1).min())
            ref = min(pr.LowerDistance() if pr.NbPoints() else np.inf, ends)
            if d > ref * (1 + 1e-12) + 1e-15:
                raise SystemExit(f"closest point, {n} points: {d} against OCCT's {ref}")
        ours = best(lambda c=curve, qs=points: [closest_point(c, q) for q in qs], 3) / len(points)
        theirs = best(lambda g=geom, qs=points: [GeomAPI_ProjectPointOnCurve(gp_Pnt(*q), g).NbPoints() for q in qs], 3)
        row(f"closest point, curve n={n} p={p} (per point)", ours, theirs / len(points))


def closest_surfaces() -> None:
    from OCP.GeomAPI import GeomAPI_ProjectPointOnSurf
    from OCP.gp import gp_Pnt

    from core.construct.conics import rational_sphere

    for n, p in ((6, 3), (20, 3), (0, 2)):
        surface = BSplineSurface(RNG.uniform(-1, 1, (n, n, 3)), p) if n else rational_sphere(1.0)
        geom = to_geom_surface(surface_data(surface))
        points = RNG.uniform(-1.5, 1.5, (5, 3))
        name = f"surface {n}x{n} p={p}" if n else "rational sphere (5x9, p=2)"
        (u0, u1), (v0, v1) = surface.domain
        grid = np.linspace(0, 1, 201)
        edges = [surface.evaluate(u0 + grid * (u1 - u0), [v0, v1]), surface.evaluate([u0, u1], v0 + grid * (v1 - v0))]
        first = 0.0
        for q in points:
            fresh = surface.with_control_net(surface.control_net)   # a new object: nothing cached
            start = time.perf_counter()
            d = closest_point(fresh, q)[2]
            first += time.perf_counter() - start
            pr = GeomAPI_ProjectPointOnSurf(gp_Pnt(*q), geom)
            edge = min(float(np.linalg.norm(e - q, axis=-1).min()) for e in edges)
            ref = min(pr.LowerDistance() if pr.NbPoints() else np.inf, edge)
            if d > ref * (1 + 1e-12) + 1e-15:
                raise SystemExit(f"closest point, {name}: {d} against OCCT's {ref}")
        ours = best(lambda s=surface, qs=points: [closest_point(s, q) for q in qs], 2) / len(points)
        theirs = best(lambda g=geom, qs=points: [GeomAPI_ProjectPointOnSurf(gp_Pnt(*q), g).NbPoints() for q in qs], 2)
        row(f"closest point, {name} (per point)", ours, theirs / len(points))
        row("  the same, first query on a new object", first / len(points), theirs / len(points))


def intersections() -> None:
    from OCP.Geom2dAPI import Geom2dAPI_InterCurveCurve
    from OCP.GeomAPI import GeomAPI_ExtremaCurveCurve
    from test_intersection import occt_2d  # the planar oracle of the tests

    for n in (10, 50, 200):
        a = BSplineCurve(RNG.uniform(-1, 1, (n, 2)), 3)
        b = BSplineCurve(RNG.uniform(-1, 1, (n, 2)), 3)
        ga, gb = occt_2d(a), occt_2d(b)
        found = intersect(a, b)
        solver = Geom2dAPI_InterCurveCurve(ga, gb, 1e-9)
        if solver.NbPoints() > len(found):
            raise SystemExit(f"intersect, {n} points: {len(found)} crossings against OCCT's {solver.NbPoints()}")
        ours = best(lambda x=a, y=b: intersect(x, y), 2)
        theirs = best(lambda x=ga, y=gb: Geom2dAPI_InterCurveCurve(x, y, 1e-9).NbPoints(), 2)
        row(f"intersect, planar cubics n={n} ({len(found)} crossings)", ours, theirs)
    for n in (10, 100, 500):
        a = BSplineCurve(RNG.uniform(-1, 1, (n, 3)), 3)
        b = BSplineCurve(RNG.uniform(-1, 1, (n, 3)), 3)
        ga, gb = to_geom_curve(curve_data(a)), to_geom_curve(curve_data(b))
        ours = best(lambda x=a, y=b: intersect(x, y), 2)
        theirs = best(lambda x=ga, y=gb: GeomAPI_ExtremaCurveCurve(x, y).NbExtrema(), 2)
        row(f"intersect, 3-D cubics n={n} (vs ExtremaCurveCurve)", ours, theirs)


if __name__ == "__main__":
    print(f"{'case':<44} {'Knotwork':>13} {'OCCT':>13} {'ratio':>8}")
    closest_curves()
    closest_surfaces()
    intersections()
