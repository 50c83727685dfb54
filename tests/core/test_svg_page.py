"""The exported SVG's page (minor 13 and polish 25): it has a physical size in mm with
the viewBox's aspect ratio, its box holds what is drawn and nothing else, and round-off noise is
written as 0. Checked on the parsed file's attributes, against the curve sampled independently
(scipy's B-spline evaluation) and against the PDF's page box."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import BSpline

from core.design.io import load_design
from core.exchange import SvgOptions, export_design

EXAMPLES = Path(__file__).resolve().parents[2] / "resources" / "examples"
NS = {"svg": "http://www.w3.org/2000/svg"}
NUMBER = r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?"


def page(path: Path) -> tuple[np.ndarray, float, float]:
    """The root's viewBox (x, y, w, h) and its width and height in mm."""
    root = ET.parse(path).getroot()
    box = np.array(root.get("viewBox").split(), float)                  # type: ignore[union-attr]
    sizes = []
    for name in ("width", "height"):
        value = root.get(name)
        assert value is not None and value.endswith("mm"), f"{name}={value!r}: a physical size in mm"
        sizes.append(float(value[:-2]))
    return box, sizes[0], sizes[1]


def curve_box(example: str) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) of the design's curves in top view, from scipy's evaluation of the same
    non-rational B-splines at 20 001 parameters."""
    samples = []
    for obj in load_design(EXAMPLES / f"{example}.json").objects:
        curve = obj.curve
        spline = BSpline(curve.knots, curve.control_points[:, :2], curve.degree)
        samples.append(spline(np.linspace(*curve.domain, 20001)))
    every = np.vstack(samples)
    return every.min(axis=0), every.max(axis=0)


@pytest.mark.parametrize("example", ["seven-point-cubic", "degrees-1-2-3", "joined-bezier-segments"])
def test_svg_has_a_physical_size_in_mm_with_the_view_box_aspect(example: str, tmp_path: Path) -> None:
    export_design(load_design(EXAMPLES / f"{example}.json"), tmp_path / "d.svg")
    box, width, height = page(tmp_path / "d.svg")
    assert width / height == pytest.approx(box[2] / box[3], rel=1e-5)
    # fitted into a printable A4 area (160 x 247 mm), touching it on one side, as Inkscape's "fit page"
    assert width <= 160 + 1e-6 and height <= 247 + 1e-6
    assert max(width / 160, height / 247) == pytest.approx(1.0, rel=1e-5)


def test_svg_page_box_holds_the_curve_not_its_hidden_control_points(tmp_path: Path) -> None:
    design = load_design(EXAMPLES / "seven-point-cubic.json")
    export_design(design, tmp_path / "plain.svg")
    box, _, _ = page(tmp_path / "plain.svg")
    low, high = curve_box("seven-point-cubic")
    size = float(np.linalg.norm(high - low))
    margin = 0.05 * size
    # the y axis is flipped by the file's group: the box's top is -max(y)
    expected = [low[0] - margin, -high[1] - margin, high[0] - low[0] + 2 * margin, high[1] - low[1] + 2 * margin]
    np.testing.assert_allclose(box, expected, atol=1e-5 * size)   # sampled: within 1e-5 of the size
    points = design.objects[0].curve.control_points[:, :2]
    inside = (points[:, 1] >= -(box[1] + box[3])) & (points[:, 1] <= -box[1])
    assert not inside.all()                         # the control points at y = 2 and -1 lie outside it
    export_design(design, tmp_path / "polygon.svg", svg=SvgOptions(polygon=True))
    box, _, _ = page(tmp_path / "polygon.svg")      # with the polygon drawn, the box holds it all
    assert (points[:, 0] > box[0]).all() and (points[:, 0] < box[0] + box[2]).all()
    assert (-points[:, 1] > box[1]).all() and (-points[:, 1] < box[1] + box[3]).all()


@pytest.mark.parametrize("example", ["seven-point-cubic", "closed-cubic", "polynomial-wiggle", "helix"])
def test_svg_writes_round_off_noise_as_zero(example: str, tmp_path: Path) -> None:
    export_design(load_design(EXAMPLES / f"{example}.json"), tmp_path / "d.svg")
    root = ET.parse(tmp_path / "d.svg").getroot()
    box = np.array(root.get("viewBox").split(), float)                  # type: ignore[union-attr]
    size = float(np.hypot(box[2], box[3]))
    for path in root.iterfind(".//svg:path", NS):
        values = np.abs(np.array(re.findall(NUMBER, path.get("d")), float))  # type: ignore[arg-type]
        assert not ((values > 0) & (values < 1e-9 * size)).any(), "noise such as -1.1e-16 in the path"
        assert "-0.0" not in path.get("d").split(" ")                          # type: ignore[union-attr]
    if example == "seven-point-cubic":              # the curve starts at the origin, written as such
        first = root.find(".//svg:path", NS).get("d")                           # type: ignore[union-attr]
        assert first.startswith("M 0.0,0.0 ")                                   # type: ignore[union-attr]


def test_pdf_page_has_the_svg_page_aspect(tmp_path: Path) -> None:
    pytest.importorskip("PyQt6.QtSvg")
    design = load_design(EXAMPLES / "seven-point-cubic.json")
    export_design(design, tmp_path / "d.svg")
    from app.exchange.pdf_export import export_pdf

    export_pdf(design, tmp_path / "d.pdf")
    media = re.search(rb"/MediaBox\s*\[\s*([-\d.\s]+)\]", (tmp_path / "d.pdf").read_bytes())
    assert media is not None
    x0, y0, x1, y1 = (float(v) for v in media.group(1).split())
    box, width, height = page(tmp_path / "d.svg")
    # the page is whole points tall: its aspect agrees to a point in height
    assert (y1 - y0) == pytest.approx((x1 - x0) * box[3] / box[2], abs=1.0)
