"""``knotwork export`` / ``knotwork import`` and the mesh formats: every file is read back;
meshes keep their density promise; failures are one line and leave files untouched."""
from __future__ import annotations

import re
import zlib
from pathlib import Path

import numpy as np
import pytest
import pyvista as pv

from app.cli import main
from app.exchange.formats import MESH_SUFFIXES, export_design
from app.scene.mesh_export import object_mesh, surface_mesh
from core.design.io import dumps, load_design
from core.design.model import CurveObject, Design, SurfaceObject
from core.exchange.tessellation import circle_sides, surface_parameters

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "resources" / "examples").glob("*.json"))
MESHABLE = [p for p in EXAMPLES if any(isinstance(o, SurfaceObject) or o.display.tube_radius > 0
                                       or o.display.radii is not None for o in load_design(p).objects)]


def read_mesh(path: Path) -> pv.PolyData:
    mesh = pv.read(path)
    if isinstance(mesh, pv.MultiBlock):                        # glTF: one block per object
        mesh = mesh.combine(merge_points=False).extract_surface(algorithm="dataset_surface")
    return mesh


def normals_of(mesh: pv.PolyData) -> np.ndarray:
    for name in ("Normals", "NORMAL"):
        if name in mesh.point_data:
            return np.asarray(mesh.point_data[name])
    raise AssertionError(f"no normals in {list(mesh.point_data)}")


@pytest.mark.parametrize("suffix", MESH_SUFFIXES)
@pytest.mark.parametrize("example", MESHABLE, ids=[p.stem for p in MESHABLE])
def test_mesh_files_read_back_with_their_triangles_and_normals(example: Path, suffix: str, tmp_path: Path,
                                                                capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / f"mesh{suffix}"
    assert main(["export", str(example), str(out)]) == 0
    printed = capsys.readouterr().out
    design = load_design(example)
    report = export_design(design, tmp_path / f"again{suffix}")
    expected = [object_mesh(o, report.tolerance) for o in design.objects]      # type: ignore[arg-type]
    expected_mesh = pv.merge([m for m in expected if m is not None], merge_points=False)
    back = read_mesh(out)
    assert f"{expected_mesh.n_cells} triangles" in printed
    assert back.n_cells == expected_mesh.n_cells and back.is_all_triangles
    np.testing.assert_allclose(back.bounds, expected_mesh.bounds, atol=1e-5 * max(1.0, np.ptp(back.points)))
    if suffix == ".stl":                                        # STL keeps one normal per facet
        faces = back.faces.reshape(-1, 4)[:, 1:]
        stored = np.frombuffer(out.read_bytes()[84:], dtype=[("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")])
        edges = np.cross(back.points[faces[:, 1]] - back.points[faces[:, 0]],
                         back.points[faces[:, 2]] - back.points[faces[:, 0]])
        assert np.mean(np.einsum("ij,ij->i", stored["n"], edges) > 0) > 0.99
        return
    normals = normals_of(back)
    assert normals.shape == (back.n_points, 3)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)


@pytest.mark.parametrize("example", ["surface-modes", "bezier-patch", "right-angle-tube"])
@pytest.mark.parametrize("tolerance", [1e-2, 1e-3])
def test_surface_chords_stay_within_the_tolerance(example: str, tolerance: float) -> None:
    for obj in load_design(ROOT / "resources" / "examples" / f"{example}.json").objects:
        s = obj.surface                                                          # type: ignore[union-attr]
        u, v = surface_parameters(s, tolerance)
        grid = s.evaluate(u, v)
        along_u = np.linalg.norm(0.5 * (grid[1:] + grid[:-1]) - s.evaluate(0.5 * (u[1:] + u[:-1]), v), axis=-1)
        along_v = np.linalg.norm(0.5 * (grid[:, 1:] + grid[:, :-1]) - s.evaluate(u, 0.5 * (v[1:] + v[:-1])),
                                 axis=-1)
        assert max(along_u.max(), along_v.max()) <= tolerance
        mesh = surface_mesh(obj, tolerance)                                      # type: ignore[arg-type]
        np.testing.assert_array_equal(mesh.points, grid.reshape(-1, 3))
        finer = surface_parameters(s, tolerance / 4)
        assert finer[0].size >= u.size and finer[1].size >= v.size


def test_tube_cross_sections_meet_the_tolerance() -> None:
    for radius, tol in [(1.0, 1e-3), (0.2, 1e-2), (5.0, 1e-4)]:
        sides = circle_sides(radius, tol)
        assert radius * (1 - np.cos(np.pi / sides)) <= tol or sides == 256
        assert sides == 8 or radius * (1 - np.cos(np.pi / (sides - 1))) > tol


def test_export_reports_curves_that_have_no_mesh(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    helix = ROOT / "resources" / "examples" / "helix.json"
    assert main(["export", str(helix), str(tmp_path / "h.stl")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "h.stl: nothing to export: no surface or tube" in err
    curves, patch = load_design(helix).objects, load_design(MESHABLE[0]).objects
    report = export_design(Design(curves + patch), tmp_path / "m.ply")
    assert report.skipped == (("helix", "a curve without a tube radius has no surface to mesh"),)


@pytest.mark.parametrize("suffix", [".3dm", ".dxf"])
def test_cli_export_then_import_round_trip(suffix: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("rhino3dm" if suffix == ".3dm" else "ezdxf")
    source = ROOT / "resources" / "examples" / "weight-five.json"
    assert main(["export", str(source), str(tmp_path / f"w{suffix}")]) == 0
    assert main(["import", str(tmp_path / f"w{suffix}"), str(tmp_path / "w.json")]) == 0
    assert "wrote" in capsys.readouterr().out
    assert (tmp_path / "w.json").read_text() == dumps(load_design(source))


def test_cli_svg_export_with_options(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    source = ROOT / "resources" / "examples" / "rational-circle.json"
    assert main(["export", str(source), str(tmp_path / "c.svg"), "--tolerance", "1e-5", "--polygon"]) == 0
    out = capsys.readouterr().out
    assert "within 1e-05" in out and "<polyline" in (tmp_path / "c.svg").read_text()


BAD = [
    (["export", "{src}", "{tmp}/x.3dm", "--object", "nope"], 1, "x.3dm: object 'nope': no such object"),
    (["export", "{src}", "{tmp}/x.xyz"], 1,
     "x.xyz: cannot export to .xyz; known: .3dm, .dxf, .step, .stp, .igs, .iges, .svg, .pdf, .stl"),
    (["export", "{tmp}/missing.json", "{tmp}/x.svg"], 1, "missing.json: "),
    (["export", "{src}", "{tmp}/x.svg", "--tolerance", "-1"], 2, "tolerance must be a number > 0"),
    (["import", "{tmp}/junk.dxf", "{tmp}/out.json"], 1, "junk.dxf: not a readable DXF file"),
    (["import", "{tmp}/junk.dxf", "{tmp}/out.txt"], 2, "output must be a .json design"),
    (["import", "{tmp}/junk.png", "{tmp}/out.json"], 1, "junk.png: cannot import .png; known: .3dm, .dxf"),
]


@pytest.mark.parametrize(("args", "code", "message"), BAD, ids=[b[2].split(":")[0] for b in BAD])
def test_bad_exports_and_imports_are_one_line_and_change_nothing(
        args: list[str], code: int, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "junk.dxf").write_text("not a drawing")
    for name in ("x.3dm", "out.json"):
        (tmp_path / name).write_text("older file")
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    src = str(ROOT / "resources" / "examples" / "weight-five.json")
    assert main([a.format(src=src, tmp=tmp_path) for a in args]) == code
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err
    if code == 1:
        assert err.count("\n") == 1
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_imported_curves_keep_names_and_colours(tmp_path: Path) -> None:
    pytest.importorskip("rhino3dm")
    design = load_design(ROOT / "resources" / "examples" / "degrees-1-2-3.json")
    assert main(["export", str(ROOT / "resources" / "examples" / "degrees-1-2-3.json"), str(tmp_path / "d.3dm")]) == 0
    assert main(["import", str(tmp_path / "d.3dm"), str(tmp_path / "d.json")]) == 0
    back = load_design(tmp_path / "d.json")
    assert [(o.name, o.display.color) for o in back.objects] == [(o.name, o.display.color) for o in design.objects]
    assert all(isinstance(o, CurveObject) for o in back.objects)


def pdf_path_points(path: Path) -> list[np.ndarray]:
    """Points of every stroked path in the PDF's (Flate-compressed) content streams: the ``m``
    point, then the three points of each ``c``."""
    paths = []
    for raw in re.findall(rb"stream\r?\n(.*?)\r?\nendstream", path.read_bytes(), re.S):
        try:
            text = zlib.decompress(raw).decode("latin-1")
        except zlib.error:
            continue
        for block in re.findall(r"([-\d.\s]+ m\s(?:[-\d.\s]+ c\s)+)", text):
            paths.append(np.array(re.findall(r"-?\d+(?:\.\d+)?", block), float).reshape(-1, 2))
    return paths


@pytest.mark.parametrize("example", ["seven-point-cubic", "degrees-1-2-3", "closed-cubic"])
def test_pdf_holds_the_exact_bezier_paths(example: str, tmp_path: Path) -> None:
    from core.exchange.svg import projected_curve, projection
    from core.ops import to_bezier_segments

    design = load_design(ROOT / "resources" / "examples" / f"{example}.json")
    assert main(["export", str(ROOT / "resources" / "examples" / f"{example}.json"), str(tmp_path / "d.pdf"),
                 "--view", "top"]) == 0
    found = pdf_path_points(tmp_path / "d.pdf")
    curved = [o for o in design.objects if o.curve.degree in (2, 3)]   # degree 1 is written with l
    assert len(found) == len(curved) >= 1
    for obj, points in zip(curved, found):
        segments = [pts for pts, _ in to_bezier_segments(projected_curve(obj.curve, projection("top")))]
        if obj.curve.degree == 2:                   # PDF has cubics only: the exact degree elevation
            segments = [np.array([q[0], q[0] + 2 / 3 * (q[1] - q[0]), q[2] + 2 / 3 * (q[1] - q[2]), q[2]])
                        for q in segments]
        expected = np.vstack([segments[0][:1]] + [pts[1:] for pts in segments])
        assert points.shape == expected.shape
        # page = model up to one uniform scale, a flip of y and a shift
        design_matrix = np.column_stack([expected, np.ones(len(expected))])
        fit, *_ = np.linalg.lstsq(design_matrix, points, rcond=None)
        assert abs(fit[0, 0] + fit[1, 1]) <= 1e-6 * abs(fit[0, 0]) and abs(fit[0, 1]) + abs(fit[1, 0]) <= 1e-6
        residual = np.abs(design_matrix @ fit - points).max()
        assert residual <= 1e-6 * np.ptp(points)


def test_mesh_export_reports_progress_and_can_be_cancelled(tmp_path: Path) -> None:
    from app.scene.mesh_export import ExportCancelled

    design = load_design(ROOT / "resources" / "examples" / "surface-modes.json")
    seen: list[float] = []

    def keep_going(fraction: float) -> bool:
        seen.append(fraction)
        return True

    def cancel_at_third(fraction: float) -> bool:
        seen.append(fraction)
        return len(seen) < 3

    export_design(design, tmp_path / "all.ply", tolerance=1e-3, progress=keep_going)
    assert seen == sorted(seen) and seen[-1] == 1.0 and len(seen) > len(design.objects) + 1
    seen.clear()
    with pytest.raises(ExportCancelled, match=r"cut\.ply: export cancelled; nothing was written"):
        export_design(design, tmp_path / "cut.ply", tolerance=1e-3, progress=cancel_at_third)
    assert len(seen) == 3 and sorted(p.name for p in tmp_path.iterdir()) == ["all.ply"]


def test_import_never_overwrites_a_file_without_force_and_version_is_printed(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    src = str(ROOT / "resources" / "examples" / "weight-five.json")
    assert main(["export", src, str(tmp_path / "w.dxf")]) == 0
    target = tmp_path / "w.json"
    target.write_text("mine")
    assert main(["import", str(tmp_path / "w.dxf"), str(target)]) == 2
    assert "exists; add --force" in capsys.readouterr().err and target.read_text() == "mine"
    assert main(["import", str(tmp_path / "w.dxf"), str(target), "--force"]) == 0
    assert target.read_text() != "mine"
    capsys.readouterr()
    assert main(["--version"]) == 0
    assert capsys.readouterr().out.startswith("knotwork ")
