"""Hostile .dxf and .3dm files: every import ends in an ExchangeError naming the file, or in a
design that saves, reopens and draws; metadata is validated like a file (bad fields ignored with a
note, the geometry kept); the limits of a design file hold (mended and noted, or skipped and listed)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from core.design.io import load_design, save_design
from core.design.limits import MAX_OBJECTS, MIN_DOMAIN
from core.design.model import CurveObject, Design
from core.exchange import ExchangeError, ImportResult, export_design, import_design
from core.exchange.admission import unique_name
from core.geometry.curve import BSplineCurve
from tests.core.test_fuzz_loader import assert_drawable

ezdxf = pytest.importorskip("ezdxf")
r3 = pytest.importorskip("rhino3dm")
EXAMPLES = Path(__file__).resolve().parents[2] / "resources" / "examples"


def reopens(result: ImportResult, tmp_path: Path) -> Design:
    """The imported design saves, loads back equal and draws."""
    design = result.design
    save_design(design, tmp_path / "imported.json")
    assert load_design(tmp_path / "imported.json") == design
    assert_drawable(design)
    return design


def exported(tmp_path: Path, example: str, suffix: str) -> Path:
    out = tmp_path / f"{example}{suffix}"
    export_design(load_design(EXAMPLES / f"{example}.json"), out)
    return out


# ---------------------------------------------------------------------------- the reader's own failures
@pytest.mark.parametrize("cut", [954, 400, 2000, 9000, 16000])
def test_a_truncated_dxf_is_an_exchange_error_or_a_design_that_reopens(tmp_path: Path, cut: int) -> None:
    source = exported(tmp_path, "closed-cubic", ".dxf").read_bytes()
    assert len(source) > cut
    damaged = tmp_path / "cut.dxf"
    damaged.write_bytes(source[:cut])
    try:
        result = import_design(damaged)
    except ExchangeError as exc:
        assert str(damaged) in str(exc)
        return
    reopens(result, tmp_path)


@pytest.mark.parametrize("old, new, kind", [(" 71\n3\n", " 71\ninf\n", "OverflowError"),
                                            ("$INSBASE\n 10\n0.0\n", "$INSBASE\n 10\nabc\n", "ValueError")])
def test_a_value_the_reader_cannot_convert_is_an_exchange_error_naming_the_file(
        tmp_path: Path, old: str, new: str, kind: str) -> None:
    path = exported(tmp_path, "closed-cubic", ".dxf")
    text = path.read_text()
    assert old in text
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(ExchangeError) as info:
        import_design(path)
    assert str(path) in str(info.value) and kind in str(info.value)


def test_a_spline_without_knots_is_skipped_with_the_reason(tmp_path: Path) -> None:
    path = exported(tmp_path, "seven-point-cubic", ".dxf")
    lines = path.read_text().split("\n")
    kept: list[str] = []
    inside = False
    for code, value in zip(lines[0::2], lines[1::2]):
        inside = (inside or value == "SPLINE") and code.strip() != "1001"
        if inside and code.strip() in ("40", "72"):       # the spline's knots and knot count
            continue
        kept += [code, value]
    path.write_text("\n".join(kept) + "\n")
    result = import_design(path)
    assert result.design.objects == ()
    assert len(result.skipped) == 1 and "knots" in result.skipped[0][1], result.skipped


def test_repeated_entity_handles_are_said_once_with_their_count(tmp_path: Path) -> None:
    doc = ezdxf.new("R2010")
    for i in range(30):
        doc.modelspace().add_open_spline([(0, 0, 0), (1, i, 0), (2, 0, 0), (3, 1, 0)])
    doc.saveas(tmp_path / "many.dxf")
    text = (tmp_path / "many.dxf").read_text()
    handles = [h for h in (e.dxf.handle for e in doc.modelspace())]
    for handle in handles[1:]:
        text = text.replace(f"\nSPLINE\n  5\n{handle}\n", f"\nSPLINE\n  5\n{handles[0]}\n")
    (tmp_path / "many.dxf").write_text(text)
    result = import_design(tmp_path / "many.dxf")
    said = [n for n in result.notes if "non-unique" in n]
    assert len(said) == 1 and "29 times" in said[0], result.notes
    assert len(result.design.objects) == 30
    reopens(result, tmp_path)


# ---------------------------------------------------------------------------- metadata, validated like a file
def _with_metadata(tmp_path: Path, suffix: str, change: dict[str, object] | str) -> tuple[Path, Design]:
    """An export of the variable-tube example whose Knotwork metadata is replaced."""
    design = load_design(EXAMPLES / "tubes.json")
    design = Design(tuple(o for o in design.objects if isinstance(o, CurveObject) and o.display.radii)[:1])
    path = tmp_path / f"meta{suffix}"
    export_design(design, path)
    obj = design.objects[0]
    from core.exchange.common import metadata_of
    original = metadata_of(obj)
    text = change if isinstance(change, str) else json.dumps({**json.loads(original), **change})
    if suffix == ".3dm":
        model = r3.File3dm.Read(str(path))
        model.Objects[0].Attributes.SetUserString("knotwork", text)
        model.Objects[0].Attributes.Name = ""
        model.Write(str(path), 7)
    else:
        doc = ezdxf.readfile(str(path))
        entity = next(iter(doc.modelspace()))
        entity.set_xdata("KNOTWORK", [(1000, text[i:i + 250]) for i in range(0, len(text), 250)])
        doc.saveas(path)
    return path, design


DEEP = '{"type": "curve", "display": ' + "[" * 5000 + "]" * 5000 + "}"
BAD_METADATA: list[tuple[str, dict[str, object] | str]] = [
    ("display", {"display": 5}), ("radii", {"display": {"radii": 5}}), ("mode", {"mode": 5}),
    ("mode", {"mode": ["closed"]}), ("name", {"name": 5}), ("nested", DEEP),
    ("nested", '{"type": "curve", "name": ' + "[" * 5000 + "]" * 5000 + "}"),
    ("outer_knots", {"outer_knots": ["-inf", 5]}), ("dimension", {"dimension": "2"}),
    ("display", {"display": {"samples_per_span": "many", "visible": "yes"}}),
]


@pytest.mark.parametrize("suffix", [".dxf", ".3dm"])
@pytest.mark.parametrize("field, change", BAD_METADATA, ids=[f"{f}-{i}" for i, (f, _) in enumerate(BAD_METADATA)])
def test_bad_metadata_is_ignored_with_a_note_and_the_geometry_kept(
        tmp_path: Path, suffix: str, field: str, change: dict[str, object] | str) -> None:
    path, design = _with_metadata(tmp_path, suffix, change)
    result = import_design(path)
    assert result.skipped == ()
    (obj,) = reopens(result, tmp_path).objects
    assert isinstance(obj, CurveObject) and isinstance(obj.name, str)
    original = design.objects[0].curve
    t = np.linspace(*original.domain, 41)
    np.testing.assert_allclose(obj.curve.evaluate(np.linspace(*obj.curve.domain, 41))[:, :2],
                               original.evaluate(t)[:, :2], rtol=0, atol=1e-12)
    assert any(field.split("_")[0] in n or "display" in n or "nested" in n for n in result.notes), result.notes


# ---------------------------------------------------------------------------- the limits of a design file
def _rhino_file(path: Path, curves: list[tuple[str, np.ndarray, np.ndarray, np.ndarray | None]]) -> Path:
    """A .3dm of cubic curves given as (name, points, OpenNURBS knots, weights or None)."""
    model = r3.File3dm()
    for name, points, knots, weights in curves:
        rational = weights is not None
        curve = r3.NurbsCurve(3, rational, 4, len(points))
        w = np.ones(len(points)) if weights is None else weights
        for i, (p, wi) in enumerate(zip(points, w)):
            curve.Points[i] = r3.Point4d(*(np.asarray(p, float) * wi), wi)
        for i, k in enumerate(knots):
            curve.Knots[i] = float(k)
        attributes = r3.ObjectAttributes()
        attributes.Name = name
        model.Objects.AddCurve(curve, attributes)
    assert model.Write(str(path), 7)
    return path


POINTS = np.array([[0.0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 1, 0], [4, 0, 0]])
KNOTS = np.array([0, 0, 0, 0.5, 1, 1, 1])


def test_out_of_range_objects_are_skipped_and_listed_the_rest_reopens(tmp_path: Path) -> None:
    cases = [("fine", POINTS, KNOTS, None), ("far", POINTS * 1e41, KNOTS, None),
             ("heavy", POINTS, KNOTS, np.array([1, 1e101, 1, 1, 1])),
             ("light", POINTS, KNOTS, np.array([1, 1e-101, 1, 1, 1])),
             ("late", POINTS, KNOTS + 1e16, None)]
    result = import_design(_rhino_file(tmp_path / "range.3dm", cases))
    design = reopens(result, tmp_path)
    assert design.names() == ["fine"]
    reasons = dict(result.skipped)
    assert set(reasons) == {"far", "heavy", "light", "late"}
    assert "1e+40" in reasons["far"] and "knot" in reasons["late"], reasons
    assert "weight" in reasons["heavy"] and "weight" in reasons["light"], reasons


def test_long_and_repeated_names_are_mended_readably(tmp_path: Path) -> None:
    cases = [("x" * 300, POINTS, KNOTS, None), ("arc", POINTS, KNOTS, None), ("arc", POINTS, KNOTS, None),
             ("middle weight 5", POINTS, KNOTS, None), ("middle weight 5", POINTS, KNOTS, None),
             ("arc", POINTS, KNOTS, None)]
    result = import_design(_rhino_file(tmp_path / "names.3dm", cases))
    design = reopens(result, tmp_path)
    assert design.names() == ["x" * 200, "arc", "arc 2", "middle weight 5", "middle weight 5 (2)", "arc 3"]
    assert sum("shortened" in n for n in result.notes) == 1
    assert sum("already used" in n for n in result.notes) == 3


def test_unique_names_stay_within_the_name_limit() -> None:
    taken = {"y" * 200, "y" * 198 + " 2"}
    name = unique_name("y" * 200, taken)
    assert len(name) <= 200 and name not in taken and name.endswith(" 3")


def test_a_short_domain_is_rescaled_exactly(tmp_path: Path) -> None:
    tiny = KNOTS * 1e-14                       # a domain of 1e-14 < MIN_DOMAIN
    result = import_design(_rhino_file(tmp_path / "tiny.3dm", [("tiny", POINTS, tiny, None)]))
    (obj,) = reopens(result, tmp_path).objects
    low, high = obj.curve.domain
    assert high - low >= MIN_DOMAIN
    scale = obj.curve.knots[-2] / (tiny[-1])
    assert np.log2(scale) == int(np.log2(scale))             # a power of two: exact
    np.testing.assert_array_equal(obj.curve.knots[1:-1], tiny * scale)
    reference = BSplineCurve(POINTS, 3, np.concatenate([[0], KNOTS, [1]]))
    t = np.linspace(0, 1, 33)
    np.testing.assert_allclose(obj.curve.evaluate(t * (high - low) + low), reference.evaluate(t), rtol=0, atol=1e-12)
    assert any("2^" in n for n in result.notes), result.notes


@pytest.mark.slow
def test_more_objects_than_a_design_holds_keep_the_first_and_list_the_rest(tmp_path: Path) -> None:
    cases = [(f"c{i}", POINTS + i, KNOTS, None) for i in range(MAX_OBJECTS + 5)]
    result = import_design(_rhino_file(tmp_path / "many.3dm", cases))
    design = reopens(result, tmp_path)
    assert len(design.objects) == MAX_OBJECTS and design.names()[-1] == f"c{MAX_OBJECTS - 1}"
    assert len(result.skipped) == 1 and "5 object(s)" in result.skipped[0][1]
