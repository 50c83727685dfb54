"""Point objects through the exchange formats: .3dm (a Rhino Point), STEP (a free vertex, its
CARTESIAN_POINT), IGES (entity 116) and DXF (a POINT entity) carry them; each format's own
reader finds the location bit for bit and Knotwork's import gives the point object back. SVG
holds curves only: the points are listed as skipped, with the reason, and nothing fails."""
from __future__ import annotations

import re

import numpy as np
import pytest

from core.design.model import CurveObject, Design, PointDisplay, PointObject
from core.exchange import export_design, import_design
from core.geometry.curve import BSplineCurve

LOCATIONS = [(1 / 3, 1e-300, -2.5), (1e30, -7.0, 2.0 ** -40), (0.1, 0.2, 0.30000000000000004)]


def _design() -> Design:
    curve = CurveObject("c", BSplineCurve([[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 0, 0]], 3))
    points = tuple(PointObject(f"p{i}", xyz, PointDisplay(colour, visible=i != 1))
                   for i, (xyz, colour) in enumerate(zip(LOCATIONS, ("#d62728", "#2ca02c", "#17becf"))))
    return Design((curve,) + points)


def _points(design: Design) -> list[PointObject]:
    return [o for o in design.objects if isinstance(o, PointObject)]


def test_3dm_writes_rhino_points_and_reads_them_back(tmp_path) -> None:  # type: ignore[no-untyped-def]
    r3 = pytest.importorskip("rhino3dm")
    path = tmp_path / "points.3dm"
    report = export_design(_design(), path)
    assert report.skipped == () and set(report.exported) == {"c", "p0", "p1", "p2"}
    model = r3.File3dm.Read(str(path))
    found = {o.Attributes.Name: o.Geometry for o in model.Objects if isinstance(o.Geometry, r3.Point)}
    for p in _points(_design()):
        where = found[p.name].Location
        assert (where.X, where.Y, where.Z) == p.location                   # bit for bit
    assert _points(import_design(path).design) == _points(_design())      # name, colour, hidden


def test_step_writes_free_vertices_and_reads_them_back(tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    from OCP.BRep import BRep_Tool
    from OCP.IFSelect import IFSelect_RetDone
    from OCP.STEPControl import STEPControl_Reader
    from OCP.TopAbs import TopAbs_VERTEX
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    path = tmp_path / "points.step"
    report = export_design(_design(), path)
    assert report.skipped == () and set(report.exported) == {"c", "p0", "p1", "p2"}
    reader = STEPControl_Reader()
    assert reader.ReadFile(str(path)) == IFSelect_RetDone
    reader.TransferRoots()
    shape = reader.OneShape()
    explorer, vertices = TopExp_Explorer(shape, TopAbs_VERTEX), set()
    while explorer.More():
        p = BRep_Tool.Pnt_s(TopoDS.Vertex(explorer.Current()))
        vertices.add((p.X(), p.Y(), p.Z()))
        explorer.Next()
    assert set(LOCATIONS) <= vertices                                      # OCCT reads each exactly
    assert _points(import_design(path).design) == _points(_design())      # name, colour, hidden


def test_iges_writes_entity_116_with_the_exact_coordinates(tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    path = tmp_path / "points.igs"
    report = export_design(_design(), path)
    assert report.skipped == ()
    text = path.read_text(encoding="ascii")
    directory = [line for line in text.splitlines() if line[72:73] == "D"]
    assert sum(line[:8].strip() == "116" for line in directory) == 2 * len(LOCATIONS)    # two DE lines each
    imported = _points(import_design(path).design)
    # IGES carries the location (written with 17 digits: exact), the name (a Name property Knotwork
    # adds: OCCT's writer names no point entity) and the hidden state (the blank status); not every
    # colour comes back
    assert [p.location for p in imported] == LOCATIONS
    assert [(p.name, p.display.visible) for p in imported] == [(p.name, p.display.visible) for p in _points(_design())]
    assert re.search(r"^116,", text, re.MULTILINE)


def test_dxf_writes_point_entities_and_reads_them_back(tmp_path) -> None:  # type: ignore[no-untyped-def]
    ezdxf = pytest.importorskip("ezdxf")
    path = tmp_path / "points.dxf"
    report = export_design(_design(), path)
    assert report.skipped == () and set(report.exported) == {"c", "p0", "p1", "p2"}
    found = [tuple(e.dxf.location) for e in ezdxf.readfile(str(path)).modelspace() if e.dxftype() == "POINT"]
    assert found == LOCATIONS                                            # ezdxf reads each exactly
    assert _points(import_design(path).design) == _points(_design())      # name, colour, hidden (XDATA)


def test_svg_skips_points_with_the_reason(tmp_path) -> None:  # type: ignore[no-untyped-def]
    suffix = ".svg"
    report = export_design(_design(), tmp_path / f"points{suffix}")
    assert report.exported == ("c",)
    assert [name for name, _ in report.skipped] == ["p0", "p1", "p2"]
    assert all("curves only" in why for _, why in report.skipped)
    assert any("skipped" in line for line in report.lines())


def test_a_design_of_points_alone_exports_to_every_format_that_holds_them(tmp_path) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("OCP")
    pytest.importorskip("rhino3dm")
    alone = Design(tuple(_points(_design())))
    for suffix in (".3dm", ".step", ".igs", ".dxf"):
        export_design(alone, tmp_path / f"alone{suffix}")
        locations = sorted(p.location for p in _points(import_design(tmp_path / f"alone{suffix}").design))
        assert locations == sorted(LOCATIONS)
    assert np.all(np.isfinite(np.array(LOCATIONS)))
