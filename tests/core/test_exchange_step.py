"""STEP and IGES through OpenCASCADE: OCCT's own evaluator (Geom_BSplineCurve.D0 /
Geom_BSplineSurface.D0) agrees with Knotwork to 1e-12 relative on every shipped example and on
random curves and surfaces, and export -> import gives the same objects."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from core.design.io import load_design
from core.design.model import PALETTE, CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject
from core.exchange import export_design, import_design
from core.exchange.occt_knots import curve_data, curve_from_data, surface_data, surface_from_data
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

OCP = pytest.importorskip("OCP")
from OCP.gp import gp_Pnt  # noqa: E402

from core.exchange.occt_geometry import curve_data_of, surface_data_of, to_geom_curve, to_geom_surface  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "resources" / "examples").glob("*.json"))
RTOL = 1e-12


def occt_curve_points(curve: BSplineCurve, u: np.ndarray) -> np.ndarray:
    geom, out, q = to_geom_curve(curve_data(curve)), [], gp_Pnt()
    for t in u:
        geom.D0(float(t), q)
        out.append((q.X(), q.Y(), q.Z()))
    return np.array(out)


def occt_surface_points(surface: BSplineSurface, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    geom, q = to_geom_surface(surface_data(surface)), gp_Pnt()
    out = np.empty((u.size, v.size, 3))
    for i, a in enumerate(u):
        for j, b in enumerate(v):
            geom.D0(float(a), float(b), q)
            out[i, j] = q.X(), q.Y(), q.Z()
    return out


def assert_curve_agrees(curve: BSplineCurve) -> None:
    u = np.linspace(*curve.domain, 41)
    ours = curve.evaluate(u)
    ours = np.column_stack([ours, np.zeros((u.size, 3 - ours.shape[1]))])
    scale = max(1.0, float(np.abs(curve.control_points).max()))
    np.testing.assert_allclose(occt_curve_points(curve, u), ours, rtol=0, atol=RTOL * scale)


def assert_surface_agrees(surface: BSplineSurface) -> None:
    (u0, u1), (v0, v1) = surface.domain
    u, v = np.linspace(u0, u1, 13), np.linspace(v0, v1, 11)
    scale = max(1.0, float(np.abs(surface.control_net).max()))
    np.testing.assert_allclose(occt_surface_points(surface, u, v), surface.evaluate(u, v), rtol=0, atol=RTOL * scale)


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_occt_evaluates_every_example_as_knotwork_does(path: Path) -> None:
    for obj in load_design(path).objects:
        if isinstance(obj, CurveObject):
            assert_curve_agrees(obj.curve)
            assert curve_from_data(curve_data_of(to_geom_curve(curve_data(obj.curve)))) == obj.curve
        else:
            assert_surface_agrees(obj.surface)
            assert surface_from_data(surface_data_of(to_geom_surface(surface_data(obj.surface)))) == obj.surface


def random_knots(rng: np.random.Generator, n: int, p: int) -> np.ndarray:
    """Clamped knots with random interior values, some repeated up to multiplicity p."""
    inner = np.sort(rng.uniform(0.0, 4.0, n - p - 1))
    for _ in range(2):
        if inner.size >= p:
            k = int(rng.integers(0, inner.size - p + 1))
            inner[k:k + int(rng.integers(1, p + 1))] = inner[k]
    return np.concatenate([[0.0] * (p + 1), np.sort(inner), [4.0] * (p + 1)])


@pytest.mark.parametrize("seed", range(30))
def test_random_curves_agree_and_come_back_equal(seed: int) -> None:
    rng = np.random.default_rng(seed)
    p = int(rng.integers(1, 11))
    mode = ("clamped", "open", "closed", "given")[seed % 4]
    n = p + int(rng.integers(2, 8)) + (p if mode == "closed" else 0)
    weights = rng.uniform(0.2, 5.0, n) if seed % 3 else None
    if mode == "given":
        curve = BSplineCurve(rng.normal(size=(n, 3)) * 10, p, random_knots(rng, n, p), weights)
    else:
        curve = BSplineCurve(rng.normal(size=(n, 3)) * 10, p, None, weights, mode)
    assert_curve_agrees(curve)
    geom = to_geom_curve(curve_data(curve))
    assert geom.IsPeriodic() == (mode == "closed")
    assert geom.IsRational() == (weights is not None)
    assert curve_from_data(curve_data_of(geom)) == curve


@pytest.mark.parametrize("seed", range(16))
def test_random_surfaces_agree_and_come_back_equal(seed: int) -> None:
    rng = np.random.default_rng(100 + seed)
    p, q = int(rng.integers(1, 6)), int(rng.integers(1, 6))
    modes = (("clamped", "open", "closed")[seed % 3], ("closed", "clamped", "open", "clamped")[seed % 4])
    nu = p + int(rng.integers(2, 5)) + (p if modes[0] == "closed" else 0)
    nv = q + int(rng.integers(2, 5)) + (q if modes[1] == "closed" else 0)
    knots = (None, random_knots(rng, nv, q) if modes[1] == "clamped" and seed % 2 else None)
    weights = rng.uniform(0.3, 3.0, (nu, nv)) if seed % 2 else None
    surface = BSplineSurface(rng.normal(size=(nu, nv, 3)), (p, q), knots, weights, modes)
    assert_surface_agrees(surface)
    geom = to_geom_surface(surface_data(surface))
    assert (geom.IsUPeriodic(), geom.IsVPeriodic()) == (modes[0] == "closed", modes[1] == "closed")
    assert surface_from_data(surface_data_of(geom)) == surface


def mixed_design(seed: int) -> Design:
    rng = np.random.default_rng(seed)
    objects = []
    for i, mode in enumerate(("clamped", "open", "closed")):
        p = int(rng.integers(1, 8))
        n = p + 4 + (p if mode == "closed" else 0)
        curve = BSplineCurve(rng.normal(size=(n, 3)), p, None, rng.uniform(0.5, 2, n) if i % 2 else None, mode)
        objects.append(CurveObject(f"curve {mode} é/ü; x=1", curve, CurveDisplay(color=PALETTE[i])))
    clamped = BSplineCurve(rng.normal(size=(7, 3)), 3, random_knots(rng, 7, 3), rng.uniform(0.5, 2, 7))
    objects.append(CurveObject("given knots", clamped, CurveDisplay(color="#123456")))
    surface = BSplineSurface(rng.normal(size=(6, 5, 3)), (3, 2), None, rng.uniform(0.5, 2, (6, 5)), ("closed", "open"))
    objects.append(SurfaceObject("patch", surface, SurfaceDisplay(color="#abcdef")))
    objects.append(SurfaceObject("plain", BSplineSurface(rng.normal(size=(4, 3, 3)), (2, 1)),
                                 SurfaceDisplay(color=PALETTE[5])))
    return Design(tuple(objects))


def same_objects(a: Design, b: Design, generated: bool = True) -> None:
    assert [o.name for o in b.objects] == [o.name for o in a.objects]
    for x, y in zip(a.objects, b.objects):
        assert type(x) is type(y) and x.display.color == y.display.color
        if isinstance(x, CurveObject):
            assert y.curve == x.curve and y.curve.mode == x.curve.mode
            assert y.curve.knots_generated == x.curve.knots_generated or not generated
        else:
            assert y.surface == x.surface and y.surface.mode == x.surface.mode


@pytest.mark.parametrize("suffix", [".step", ".stp"])
def test_step_round_trip_keeps_points_weights_knots_modes_names_colours(tmp_path: Path, suffix: str) -> None:
    design = mixed_design(7)
    report = export_design(design, tmp_path / f"d{suffix}")
    assert report.exported == tuple(design.names()) and report.tolerance is None
    back, skipped = import_design(tmp_path / f"d{suffix}")
    assert skipped == ()
    same_objects(design, back)


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_step_round_trip_of_every_example(tmp_path: Path, path: Path) -> None:
    design = load_design(path)
    flat = Design(tuple(o if not isinstance(o, CurveObject) or o.curve.dimension == 3 else
                        CurveObject(o.name, BSplineCurve(np.column_stack([o.curve.control_points,
                                                                          np.zeros(len(o.curve.control_points))]),
                                                         o.curve.degree, o.curve.direction.given_knots,
                                                         o.curve.weights, o.curve.mode), o.display)
                        for o in design.objects))           # STEP is 3-D: a 2-D curve comes back at z = 0
    export_design(design, tmp_path / "e.step")
    back, skipped = import_design(tmp_path / "e.step")
    assert skipped == ()
    tubes = [o.name for o in back.objects if o.name.endswith(" (tube)")]       # constant-radius tubes' surfaces
    assert tubes == [f"{o.name} (tube)" for o in design.objects if isinstance(o, CurveObject)
                     and o.display.tube_radius > 0 and o.display.radii is None]
    back = Design(tuple(o for o in back.objects if o.name not in tubes))
    same_objects(flat, back, generated=False)      # given knots equal to generated ones come back generated


@pytest.mark.parametrize("suffix", [".igs", ".iges"])
def test_iges_round_trip_of_clamped_curves_and_all_surfaces(tmp_path: Path, suffix: str) -> None:
    design = mixed_design(11)
    design = Design(tuple(replace(o, name=o.name.replace("é/ü", "e/u")) for o in design.objects))   # IGES names: ASCII
    exact = Design(tuple(o for o in design.objects if not isinstance(o, CurveObject) or o.curve.mode == "clamped"))
    export_design(design, tmp_path / f"d{suffix}")
    back, skipped = import_design(tmp_path / f"d{suffix}")
    assert skipped == ()
    by_name = {o.name: o for o in back.objects}
    same_objects(exact, Design(tuple(by_name[o.name] for o in exact.objects)))
    # OCCT's IGES reader cuts an unclamped curve to its domain (knot insertion): the same curve,
    # clamped, so the open and closed curves come back with other control points but unchanged shape
    for obj in design.objects:
        if isinstance(obj, CurveObject) and obj.curve.mode != "clamped":
            other = by_name[obj.name].curve
            u = np.linspace(*obj.curve.domain, 33)
            assert other.domain == obj.curve.domain
            np.testing.assert_allclose(other.evaluate(u), obj.curve.evaluate(u), rtol=0, atol=1e-12 * 10)


def test_step_keeps_all_17_digits(tmp_path: Path) -> None:
    curve = BSplineCurve([[0.1 + 0.2, np.pi, 1 / 3], [1e-300, 6e30, -np.e], [1, 2, 3]], 2)
    export_design(Design((CurveObject("c", curve),)), tmp_path / "c.step")
    back, _ = import_design(tmp_path / "c.step")
    assert np.array_equal(back.objects[0].curve.control_points, curve.control_points)


def test_equal_weights_come_back_as_ones_of_the_same_curve(tmp_path: Path) -> None:
    """OCCT writes a curve whose weights are all equal as non-rational (it is the same curve)."""
    curve = BSplineCurve(np.random.default_rng(3).normal(size=(5, 3)), 3, None, np.full(5, 2.0))
    export_design(Design((CurveObject("c", curve),)), tmp_path / "c.step")
    back = import_design(tmp_path / "c.step").design.objects[0].curve
    assert np.array_equal(back.weights, np.ones(5)) and np.array_equal(back.control_points, curve.control_points)
    u = np.linspace(0, 1, 17)
    np.testing.assert_allclose(back.evaluate(u), curve.evaluate(u), rtol=0, atol=1e-14)
