"""DXF exchange: ezdxf's own B-spline evaluation of the written SPLINE entities agrees with
Knotwork, export -> import gives the same curves back, foreign drawings and failures behave."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from core.design.io import dumps, load_design
from core.design.model import CurveObject, Design
from core.exchange import ExchangeError, export_design, import_design
from core.exchange.dxf import layer_name
from core.geometry.curve import BSplineCurve

ezdxf = pytest.importorskip("ezdxf")
from ezdxf.math import BSpline  # noqa: E402

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "resources" / "examples").glob("*.json"))
CURVE_EXAMPLES = [p for p in EXAMPLES if all(isinstance(o, CurveObject) for o in load_design(p).objects)]
SURFACE_EXAMPLES = [p for p in EXAMPLES if p not in CURVE_EXAMPLES]


def ezdxf_points(entity: object, params: np.ndarray) -> np.ndarray:
    """ezdxf's evaluation of the entity's stored data. ezdxf rescales a knot vector that does not
    start at 0 to [0, 1] over all its knots, so such parameters are rescaled the same way."""
    knots = np.array(entity.knots)                                   # type: ignore[attr-defined]
    weights = list(entity.weights) or None                           # type: ignore[attr-defined]
    spline = BSpline(list(entity.control_points), entity.dxf.degree + 1, knots.tolist(), weights)  # type: ignore
    t = params if knots[0] == 0 else (params - knots[0]) / (knots[-1] - knots[0])
    return np.array(list(spline.points(t)))


@pytest.mark.parametrize("example", CURVE_EXAMPLES, ids=[p.stem for p in CURVE_EXAMPLES])
def test_ezdxf_evaluation_agrees_and_the_round_trip_is_exact(example: Path, tmp_path: Path) -> None:
    design = load_design(example)
    out = tmp_path / "out.dxf"
    report = export_design(design, out)
    assert report.exported == tuple(design.names()) and report.skipped == () and report.tolerance is None
    splines = list(ezdxf.readfile(str(out)).modelspace().query("SPLINE"))
    assert len(splines) == len(design.objects)
    for obj, entity in zip(design.objects, splines):
        c = obj.curve
        t = np.linspace(*c.domain, 101)
        ours = np.pad(c.evaluate(t), ((0, 0), (0, 3 - c.dimension)))
        assert np.abs(ezdxf_points(entity, t) - ours).max() <= 1e-12 * np.abs(ours).max(), obj.name
        assert entity.dxf.degree == c.degree and np.array_equal(entity.knots, c.knots)
    back, skipped = import_design(out)
    assert skipped == () and back.objects == design.objects
    assert dumps(Design(back.objects, design.camera, back.description)) == dumps(design)   # camera: not carried


def test_closed_curves_are_written_periodic_with_wrapped_points(tmp_path: Path) -> None:
    design = load_design(next(p for p in EXAMPLES if p.stem == "closed-cubic"))
    export_design(design, tmp_path / "c.dxf")
    entity = next(iter(ezdxf.readfile(str(tmp_path / "c.dxf")).modelspace().query("SPLINE")))
    c = design.objects[0].curve
    assert entity.closed and entity.dxf.flags & entity.PERIODIC
    np.testing.assert_array_equal(np.array(entity.control_points), c.wrapped_control_points)


@pytest.mark.parametrize("example", SURFACE_EXAMPLES, ids=[p.stem for p in SURFACE_EXAMPLES])
def test_surfaces_are_refused_with_one_line_and_no_file(example: Path, tmp_path: Path) -> None:
    out = tmp_path / "s.dxf"
    with pytest.raises(ExchangeError, match=r"s\.dxf: nothing to export: DXF holds curves only") as info:
        export_design(load_design(example), out)
    assert "\n" not in str(info.value) and not out.exists()


def test_mixed_designs_report_the_skipped_surface(tmp_path: Path) -> None:
    curves = load_design(next(p for p in EXAMPLES if p.stem == "helix")).objects
    surfaces = load_design(next(p for p in EXAMPLES if p.stem == "bezier-patch")).objects
    report = export_design(Design(curves + surfaces), tmp_path / "m.dxf")
    assert report.exported == ("helix",)
    assert report.skipped[0][0] == "bicubic Bezier patch" and "curves only" in report.skipped[0][1]
    assert "object 'bicubic Bezier patch' skipped" in report.lines()[1]


def test_a_foreign_drawing_imports_its_splines_and_skips_the_rest(tmp_path: Path) -> None:
    doc = ezdxf.new("R2010")
    msp = doc.modelspace()
    rng = np.random.default_rng(3)
    pts, w = rng.normal(size=(7, 3)), rng.uniform(0.5, 2.0, 7)
    knots = [0, 0, 0, 0, 1, 2, 2.5, 4, 4, 4, 4]
    spline = msp.add_rational_spline(pts.tolist(), w.tolist(), degree=3, knots=knots, dxfattribs={"color": 1})
    msp.add_line((0, 0), (1, 1))
    msp.add_spline(fit_points=[(0, 0, 0), (1, 2, 0), (3, 1, 0), (4, 4, 0)])
    doc.saveas(tmp_path / "f.dxf")
    design, skipped = import_design(tmp_path / "f.dxf")
    assert len(design.objects) == 1
    obj = design.objects[0]
    assert obj.curve.mode == "clamped" and obj.display.color == "#ff0000" and obj.name == "spline 1"
    expected = BSplineCurve(pts, 3, knots, w)
    t = np.linspace(0, 4, 60)
    np.testing.assert_allclose(obj.curve.evaluate(t), expected.evaluate(t), rtol=0, atol=1e-12)
    np.testing.assert_allclose(obj.curve.evaluate(t), ezdxf_points(spline, t), rtol=0, atol=1e-12)
    assert [why for _, why in skipped] == ["LINE is not a SPLINE or a POINT",
                                           "SPLINE defined by fit points only (no control points)"]


def test_unreadable_files_give_one_line_naming_the_file(tmp_path: Path) -> None:
    junk = tmp_path / "junk.dxf"
    junk.write_bytes(b"\x00\x01 not a drawing")
    with pytest.raises(ExchangeError, match=r"junk\.dxf: not a readable DXF file"):
        import_design(junk)
    with pytest.raises(ExchangeError, match=r"gone\.dxf: no such file"):
        import_design(tmp_path / "gone.dxf")


def test_layer_names_are_valid_dxf_names() -> None:
    assert layer_name("circle r=2") == "circle r_2"
    assert layer_name('a<b>/c\\d:e;f?g*h|i"j`k,l') == "a_b__c_d_e_f_g_h_i_j_k_l"
    assert layer_name(" = ") == "_"
