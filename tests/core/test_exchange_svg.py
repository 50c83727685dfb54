"""SVG export: the file is parsed back and its paths sampled: exact Bézier paths coincide with
the projected curve, approximated ones stay within the stated tolerance."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from core.design.io import load_design
from core.design.model import Camera, CurveObject, Design
from core.exchange import ExchangeError, SvgOptions, export_design
from core.exchange.cubic_approximation import approximate_by_cubics, cubic_points
from core.exchange.svg import VIEWS, projected_curve, projection
from core.geometry.curve import BSplineCurve
from core.ops import to_bezier_segments
from tests.tolerances import orthonormal_bound

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "resources" / "examples").glob("*.json"))
CURVE_EXAMPLES = [p for p in EXAMPLES if any(isinstance(o, CurveObject) for o in load_design(p).objects)]
NS = {"svg": "http://www.w3.org/2000/svg"}
S = np.linspace(0.0, 1.0, 21)


def parse_paths(path: Path) -> dict[str, list[np.ndarray]]:
    """Object name -> list of Bézier segments (control points (k+1, 2)) of its curve's path."""
    out = {}
    for group in ET.parse(path).getroot().iterfind(".//svg:g[@class='object']", NS):
        d = group.find("svg:path", NS).get("d")                      # type: ignore[union-attr]
        tokens = re.findall(r"[MLQCZ]|-?[\d.]+(?:e[-+]?\d+)?", d)     # type: ignore[arg-type]
        segments, current, letter, numbers = [], None, None, []
        for token in tokens + ["Z"]:
            if token in "MLQCZ":
                if letter == "M":
                    current = np.array(numbers, float).reshape(1, 2)
                elif letter is not None and letter != "Z":
                    pts = np.array(numbers, float).reshape(-1, 2)
                    segments.append(np.vstack([current, pts]))
                    current = pts[-1:]
                letter, numbers = token, []
            else:
                numbers.append(float(token))
        out[group.get("data-name")] = segments
    return out


def bezier(control: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Reference Bézier evaluation by de Casteljau (independent of the exporter's Bernstein form)."""
    pts = np.repeat(control[None], s.size, axis=0)
    for _ in range(control.shape[0] - 1):
        pts = (1 - s)[:, None, None] * pts[:, :-1] + s[:, None, None] * pts[:, 1:]
    return pts[:, 0]


def distance_to(samples: np.ndarray, dense: np.ndarray) -> float:
    """Largest distance from ``samples`` to the polyline through ``dense`` points: the exact
    distance to the segments beside the four nearest dense points (k-d tree)."""
    nearest = cKDTree(dense).query(samples, k=4)[1].T
    best = np.full(samples.shape[0], np.inf)
    for first in np.concatenate([np.maximum(nearest - 1, 0), np.minimum(nearest, dense.shape[0] - 2)]):
        a, ab = dense[first], dense[first + 1] - dense[first]
        length2 = np.maximum(np.einsum("kd,kd->k", ab, ab), 1e-300)        # repeated points at joins
        t = np.clip(np.einsum("kd,kd->k", samples - a, ab) / length2, 0, 1)
        best = np.minimum(best, np.linalg.norm(samples - a - t[:, None] * ab, axis=1))
    return float(best.max())


@pytest.mark.parametrize("example", CURVE_EXAMPLES, ids=[p.stem for p in CURVE_EXAMPLES])
@pytest.mark.parametrize("view", ["top", "iso"])
def test_svg_paths_follow_the_curves(example: Path, view: str, tmp_path: Path) -> None:
    design = load_design(example)
    report = export_design(design, tmp_path / "out.svg", svg=SvgOptions(view=view))
    paths = parse_paths(tmp_path / "out.svg")
    matrix = projection(view)
    for obj in design.objects:
        flat = projected_curve(obj.curve, matrix)
        segments = paths[obj.name]
        if obj.curve.degree > 3 or np.ptp(obj.curve.weights) > 0:    # approximated: within the tolerance
            assert report.tolerance is not None and repr(obj.name)[1:-1] in report.notes[0]
            drawn = np.concatenate([bezier(seg, np.linspace(0, 1, 201)) for seg in segments])
            dense = flat.evaluate(np.linspace(*flat.domain, 20001))
            assert distance_to(drawn[::10], dense) <= report.tolerance * 1.001
            assert distance_to(dense[::20], drawn) <= report.tolerance * 1.001
        else:                                                      # exact: the Bézier decomposition
            expected = to_bezier_segments(flat)
            assert len(segments) == len(expected)
            breaks = np.unique(flat.knots[(flat.knots >= flat.domain[0]) & (flat.knots <= flat.domain[1])])
            for seg, a, b in zip(segments, breaks[:-1], breaks[1:]):
                ours = flat.evaluate(a + S * (b - a))
                assert np.abs(bezier(seg, S) - ours).max() <= 1e-12 * max(1.0, np.abs(ours).max())


def test_projections_are_orthonormal_and_top_keeps_plane_coordinates() -> None:
    for view in VIEWS:
        m = projection(view)
        np.testing.assert_allclose(m @ m.T, np.eye(2), rtol=0, atol=orthonormal_bound(3))
    assert projection("top").tolist() == [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    cam = Camera((0.0, -5.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))
    np.testing.assert_allclose(projection("camera", cam), projection("front"), rtol=0, atol=orthonormal_bound(3))
    with pytest.raises(Exception, match="view: 'camera' needs a design with a camera"):
        projection("camera")


@settings(max_examples=25)
@given(st.integers(4, 7), st.floats(1e-6, 1e-2), st.integers(0, 2**16))
def test_cubic_approximation_meets_its_tolerance(degree: int, tolerance: float, seed: int) -> None:
    rng = np.random.default_rng(seed)
    curve = BSplineCurve(rng.uniform(-1, 1, (degree + 4, 2)), degree, weights=rng.uniform(0.3, 3, degree + 4))
    cubics, worst = approximate_by_cubics(curve, tolerance)
    assert worst <= tolerance
    drawn = cubic_points(cubics, np.linspace(0, 1, 41)).reshape(-1, 2)
    dense = curve.evaluate(np.linspace(*curve.domain, 40001))
    assert distance_to(drawn, dense) <= tolerance * 1.01
    np.testing.assert_array_equal(cubics[1:, 0], cubics[:-1, 3])    # pieces join


def test_the_file_states_its_tolerance_and_skips_surfaces(tmp_path: Path) -> None:
    circle = load_design(next(p for p in EXAMPLES if p.stem == "rational-circle")).objects
    patch = load_design(next(p for p in EXAMPLES if p.stem == "bezier-patch")).objects
    report = export_design(Design(circle + patch), tmp_path / "c.svg", svg=SvgOptions(tolerance=1e-5))
    assert report.tolerance == 1e-5 and report.skipped == (("bicubic Bezier patch", "SVG holds curves only"),)
    desc = ET.parse(tmp_path / "c.svg").getroot().find("svg:desc", NS).text    # type: ignore[union-attr]
    assert "within 1e-05" in desc and "circle r=2" in desc                      # type: ignore[operator]
    with pytest.raises(ExchangeError, match=r"p\.svg: nothing to export"):
        export_design(Design(patch), tmp_path / "p.svg")
    assert not (tmp_path / "p.svg").exists()


def test_control_polygon_and_points_are_optional(tmp_path: Path) -> None:
    design = load_design(next(p for p in EXAMPLES if p.stem == "seven-point-cubic"))
    export_design(design, tmp_path / "plain.svg")
    export_design(design, tmp_path / "full.svg", svg=SvgOptions(polygon=True, points=True))
    plain, full = (ET.parse(tmp_path / n).getroot() for n in ("plain.svg", "full.svg"))
    assert plain.find(".//svg:polyline", NS) is None and not plain.findall(".//svg:circle", NS)
    polygon = full.find(".//svg:polyline", NS).get("points")                   # type: ignore[union-attr]
    pts = np.array([p.split(",") for p in polygon.split()], float)             # type: ignore[union-attr]
    np.testing.assert_array_equal(pts, design.objects[0].curve.control_points[:, :2])
    assert len(full.findall(".//svg:circle", NS)) == 7


@pytest.mark.parametrize("text", ["a&b<c>d", 'say "hi", it\'s', "tab\there\nnew line\rreturn", "", "&amp; already"])
def test_names_are_escaped_as_the_standard_librarys_xml_writer_escapes_them(text: str) -> None:
    """svg.py escapes by hand (xml.sax.saxutils imports urllib.request: start-up); the
    standard library's escaping is the oracle."""
    from xml.sax.saxutils import escape as sax_escape
    from xml.sax.saxutils import quoteattr as sax_quoteattr

    from core.exchange.svg import escape, quoteattr

    assert escape(text) == sax_escape(text) and quoteattr(text) == sax_quoteattr(text)
