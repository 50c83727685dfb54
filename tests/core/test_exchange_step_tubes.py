"""Tubes in STEP and IGES: a constant-radius tube also goes out as a circle swept along its curve
(rotation-minimizing frame), within the deviation the export reports; the curve goes unchanged."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from core.design.model import CurveDisplay, CurveObject, Design
from core.exchange import export_design, import_design
from core.exchange.occt_tubes import RELATIVE_TOLERANCE, tube_profile
from core.geometry.curve import BSplineCurve

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

pytest.importorskip("OCP")


def distance_to_curve(curve: BSplineCurve, point: np.ndarray) -> float:
    """The point's distance from the curve: the nearest of 2001 samples, refined by a bounded search."""
    u = np.linspace(*curve.domain, 2001)
    k = int(np.argmin(np.linalg.norm(curve.evaluate(u) - point, axis=1)))
    low, high = u[max(k - 1, 0)], u[min(k + 1, u.size - 1)]
    found = minimize_scalar(lambda t: float(np.linalg.norm(curve.evaluate(np.array([t]))[0] - point)),
                            bounds=(low, high), method="bounded", options={"xatol": 1e-13})
    return float(found.fun)


def helix() -> BSplineCurve:
    t = np.linspace(0, 3 * np.pi, 9)
    return BSplineCurve(np.column_stack([2 * np.cos(t), 2 * np.sin(t), 0.4 * t]), 3)


def test_the_profile_is_the_exact_circle_normal_to_the_start_tangent() -> None:
    curve = helix()
    profile = tube_profile(curve, 0.3)
    start, tangent = (d[0] for d in curve.derivatives(np.array([0.0]), 1))
    points = profile.evaluate(np.linspace(*profile.domain, 200))
    np.testing.assert_allclose(np.linalg.norm(points - start, axis=1), 0.3, rtol=1e-14)
    np.testing.assert_allclose((points - start) @ tangent, 0.0, atol=1e-13)


@pytest.mark.parametrize("suffix", [".step", ".igs"])
def test_a_tube_goes_as_its_curve_and_its_swept_surface(tmp_path: Path, suffix: str) -> None:
    curve = helix()
    design = Design((CurveObject("spring", curve, CurveDisplay(tube_radius=0.3)),
                     CurveObject("wire", BSplineCurve(curve.control_points[::-1], 2), CurveDisplay(radii=(0.1,) * 9))))
    report = export_design(design, tmp_path / f"t{suffix}")
    assert report.exported == ("spring", "wire", "spring (tube)")
    assert report.tolerance is not None and 0 < report.tolerance <= RELATIVE_TOLERANCE * 0.3
    assert any("'wire': a tube of varying radius goes as its centre curve only" in n for n in report.notes)
    assert any(f"within {report.tolerance:.3g} of the exact tube" in n for n in report.notes)
    back, skipped = import_design(tmp_path / f"t{suffix}")
    assert skipped == () and [o.name for o in back.objects] == ["spring", "wire", "spring (tube)"]
    assert back.objects[0].curve == curve
    surface = back.objects[2].surface
    (u0, u1), (v0, v1) = surface.domain
    grid = surface.evaluate(np.linspace(u0, u1, 13), np.linspace(v0, v1, 41)).reshape(-1, 3)
    distances = np.array([distance_to_curve(curve, p) for p in grid])
    assert np.abs(distances - 0.3).max() <= report.tolerance * 1.01      # the measured deviation holds
    np.testing.assert_allclose(surface.evaluate(np.linspace(u0, u1, 7), np.array([v0]))[:, 0],
                               tube_profile(curve, 0.3).evaluate(np.linspace(*tube_profile(curve, 0.3).domain, 7)),
                               atol=1e-12)                                # it starts on the exact circle
