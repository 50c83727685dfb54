"""Rhino .3dm exchange: OpenNURBS' own evaluator agrees with Knotwork, and export -> import gives
the same design back, for every example; foreign files and failures behave."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import pytest

from core.design.io import dumps, load_design
from core.design.model import CurveObject, Design
from core.exchange import ExchangeError, MissingLibraryError, export_design, import_design
from core.exchange.rhino import curve_to_rhino, from_opennurbs_knots, to_opennurbs_knots
from core.geometry.curve import BSplineCurve
from core.geometry.knots import generate_knots
from tests.tolerances import gamma

r3 = pytest.importorskip("rhino3dm")

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "resources" / "examples").glob("*.json"))
IDS = [p.stem for p in EXAMPLES]


@pytest.mark.parametrize("mode", ["clamped", "open", "closed"])
@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_opennurbs_knots_drop_the_ends_and_come_back(mode: str, degree: int) -> None:
    n = 9
    full = generate_knots(n + degree if mode == "closed" else n, degree, mode)
    short = to_opennurbs_knots(full)
    assert short.size == full.size - 2 and np.array_equal(short, full[1:-1])
    back = from_opennurbs_knots(short, degree)
    assert np.array_equal(back[1:-1], short)
    if degree == 1:         # no repeated end knot to tell clamped from open: the ends are clamped
        assert (back[0], back[-1]) == (short[0], short[-1])
        return
    # the end knots come back by one subtraction and one addition of knots: two roundings of their size
    np.testing.assert_allclose(back, full, rtol=0, atol=2 * gamma(2) * float(np.abs(full).max()))
    if mode == "clamped":
        assert np.array_equal(back, full)


def test_outer_knots_kept_by_the_metadata_win_unless_they_are_inconsistent() -> None:
    short = np.array([0.0, 0.0, 1.0, 2.0, 2.0])
    assert from_opennurbs_knots(short, 3, (-7.0, 9.0))[[0, -1]].tolist() == [-7.0, 9.0]
    assert from_opennurbs_knots(short, 3, (0.5, 9.0))[[0, -1]].tolist() == [0.0, 2.0]


def _points_at(geometry: object, obj: object) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(obj, CurveObject):
        c = obj.curve
        t = np.linspace(*c.domain, 101)
        ours = c.evaluate(t)
        ours = np.pad(ours, ((0, 0), (0, 3 - ours.shape[1])))
        theirs = np.array([[q.X, q.Y, q.Z] for q in map(geometry.PointAt, t)])   # type: ignore[attr-defined]
        return ours, theirs
    s = obj.surface                                                               # type: ignore[attr-defined]
    (u0, u1), (v0, v1) = s.domain
    u, v = np.linspace(u0, u1, 23), np.linspace(v0, v1, 19)
    theirs = np.array([[[q.X, q.Y, q.Z] for q in (geometry.PointAt(a, b) for b in v)] for a in u])  # type: ignore
    return s.evaluate(u, v), theirs


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_rhino_point_at_agrees_with_knotwork(example: Path, tmp_path: Path) -> None:
    design = load_design(example)
    out = tmp_path / "out.3dm"
    report = export_design(design, out)
    assert report.exported == tuple(design.names()) and report.tolerance is None
    model = r3.File3dm.Read(str(out))
    items = list(model.Objects)
    assert len(items) == len(design.objects)
    for obj, item in zip(design.objects, items):
        ours, theirs = _points_at(item.Geometry, obj)
        scale = np.abs(ours).max()
        assert np.abs(ours - theirs).max() <= 1e-12 * scale, obj.name
        assert item.Attributes.Name == obj.name


@pytest.mark.parametrize("example", EXAMPLES, ids=IDS)
def test_export_then_import_gives_the_same_design(example: Path, tmp_path: Path) -> None:
    design = load_design(example)
    export_design(design, tmp_path / "out.3dm")
    back, skipped = import_design(tmp_path / "out.3dm")
    assert skipped == ()
    assert back.objects == design.objects
    # the design file too, byte for byte (generated knots stay generated; .3dm has no camera)
    assert dumps(Design(back.objects, design.camera, back.description)) == dumps(design)   # camera: not carried


def test_closed_objects_stay_periodic_in_rhino(tmp_path: Path) -> None:
    curve = load_design(EXAMPLES[IDS.index("closed-cubic")]).objects[0].curve
    geometry = curve_to_rhino(curve)
    assert geometry.IsPeriodic and len(geometry.Points) == curve.control_points.shape[0] + curve.degree
    design = load_design(EXAMPLES[IDS.index("surface-modes")])
    export_design(design, tmp_path / "s.3dm")
    periodic = {item.Attributes.Name: (item.Geometry.IsPeriodic(0), item.Geometry.IsPeriodic(1))
                for item in r3.File3dm.Read(str(tmp_path / "s.3dm")).Objects}
    assert periodic == {"clamped x clamped": (False, False), "closed x closed": (True, True),
                        "open x open": (False, False)}


def _foreign_file(path: Path, curves: list[BSplineCurve]) -> None:
    """A .3dm as another program writes it: no Knotwork user string, plus a point and a line."""
    model = r3.File3dm()
    for i, curve in enumerate(curves):
        attributes = r3.ObjectAttributes()
        attributes.Name = f"rhino {i}"
        if i == 0:
            attributes.ObjectColor = (255, 0, 128, 255)
            attributes.ColorSource = r3.ObjectColorSource.ColorFromObject
        model.Objects.AddCurve(curve_to_rhino(curve), attributes)
    model.Objects.AddPoint(r3.Point3d(1, 2, 3))
    model.Objects.AddLine(r3.Point3d(0, 0, 0), r3.Point3d(1, 1, 1))
    assert model.Write(str(path), 7)


def test_a_foreign_file_gets_modes_from_its_knots_and_skips_other_kinds(tmp_path: Path) -> None:
    rng = np.random.default_rng(7)
    curves = [BSplineCurve(rng.normal(size=(8, 3)), 3, mode=mode, weights=rng.uniform(0.5, 2, 8))
              for mode in ("clamped", "open", "closed")]
    _foreign_file(tmp_path / "f.3dm", curves)
    design, skipped = import_design(tmp_path / "f.3dm")
    *objects, point = design.objects                   # the file's Point is a point object
    assert [o.curve.mode for o in objects] == ["clamped", "open", "closed"]
    assert [o.name for o in objects] == ["rhino 0", "rhino 1", "rhino 2"]
    assert objects[0].display.color == "#ff0080"
    for obj, curve in zip(objects, curves):
        t = np.linspace(*curve.domain, 50)
        np.testing.assert_allclose(obj.curve.evaluate(t), curve.evaluate(t), rtol=0, atol=1e-12)
    assert point.kind == "point" and point.location == (1.0, 2.0, 3.0)
    assert [why.split()[0] for _, why in skipped] == ["LineCurve"]


def test_a_degree_knotwork_cannot_hold_is_skipped_with_the_reason(tmp_path: Path) -> None:
    model = r3.File3dm()
    high = r3.NurbsCurve(3, False, 13, 13)              # degree 12 > 10
    for i in range(13):
        high.Points[i] = r3.Point4d(float(i), float(i % 3), 0.0, 1.0)
    for i, k in enumerate([0.0] * 12 + [1.0] * 12):
        high.Knots[i] = k
    attributes = r3.ObjectAttributes()
    attributes.Name = "too high"
    model.Objects.AddCurve(high, attributes)
    model.Write(str(tmp_path / "h.3dm"), 7)
    design, skipped = import_design(tmp_path / "h.3dm")
    assert design.objects == () and skipped[0][0] == "too high" and "degree" in skipped[0][1]


def test_unreadable_input_and_unknown_objects_are_one_clear_error(tmp_path: Path) -> None:
    junk = tmp_path / "junk.3dm"
    junk.write_bytes(b"not a rhino file")
    with pytest.raises(ExchangeError, match=r"junk\.3dm: not a readable Rhino"):
        import_design(junk)
    with pytest.raises(ExchangeError, match=r"missing\.3dm: no such file"):
        import_design(tmp_path / "missing.3dm")
    design = load_design(EXAMPLES[0])
    target = tmp_path / "keep.3dm"
    target.write_bytes(b"older file")
    with pytest.raises(ExchangeError, match=r"keep\.3dm: object 'nope': no such object"):
        export_design(design, target, "nope")
    assert target.read_bytes() == b"older file" and sorted(p.name for p in tmp_path.iterdir()) == [
        "junk.3dm", "keep.3dm"]


def test_one_object_only_with_its_name(tmp_path: Path) -> None:
    design = load_design(EXAMPLES[IDS.index("weight-five")])
    export_design(design, tmp_path / "one.3dm", "middle weight 5")
    back, _ = import_design(tmp_path / "one.3dm")
    assert back == Design((design.objects[1],), description=design.description)


@pytest.mark.parametrize(("module", "suffix"), [("rhino3dm", ".3dm"), ("ezdxf", ".dxf")])
def test_a_missing_optional_library_is_one_line_naming_the_file_and_the_extra(
        module: str, suffix: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, module, None)          # import now raises ImportError
    design = load_design(EXAMPLES[IDS.index("helix")])
    with pytest.raises(MissingLibraryError, match=rf"x\{suffix}: .* need the Python package {module}: "
                                                  r"pip install 'knotwork\[exchange\]'"):
        export_design(design, tmp_path / f"x{suffix}")
    assert list(tmp_path.iterdir()) == []


def test_edits_made_in_rhino_win_over_the_metadata(tmp_path: Path) -> None:
    design = load_design(EXAMPLES[IDS.index("rational-circle")])
    export_design(design, tmp_path / "c.3dm")
    model = r3.File3dm.Read(str(tmp_path / "c.3dm"))
    item = next(iter(model.Objects))
    geometry = item.Geometry
    geometry.Points[1] = r3.Point4d(9.0, 9.0, 0.0, 3.0)                # moved and reweighted in Rhino
    edited = r3.File3dm()
    edited.Objects.AddCurve(geometry, item.Attributes)
    edited.Write(str(tmp_path / "e.3dm"), 7)
    curve = import_design(tmp_path / "e.3dm").design.objects[0].curve
    assert curve.control_points[1].tolist() == [3.0, 3.0, 0.0] and curve.weights[1] == 3.0
    t = np.linspace(*curve.domain, 40)
    theirs = np.array([[q.X, q.Y, q.Z] for q in map(geometry.PointAt, t)])
    np.testing.assert_allclose(curve.evaluate(t), theirs, rtol=0, atol=1e-12)


def test_exported_files_get_the_usual_permissions(tmp_path: Path) -> None:
    umask = os.umask(0o022)
    try:
        export_design(load_design(EXAMPLES[0]), tmp_path / "new.3dm")
        assert (tmp_path / "new.3dm").stat().st_mode & 0o777 == 0o644       # not mkstemp's 0600
        (tmp_path / "old.3dm").write_bytes(b"")
        (tmp_path / "old.3dm").chmod(0o640)
        export_design(load_design(EXAMPLES[0]), tmp_path / "old.3dm")
        assert (tmp_path / "old.3dm").stat().st_mode & 0o777 == 0o640       # a replaced file keeps its mode
    finally:
        os.umask(umask)
