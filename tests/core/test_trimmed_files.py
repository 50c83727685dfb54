"""STEP and IGES files of parts built in OpenCASCADE come in with their trims: the importer
(worker process and all) gives the part's area within the quadrature's tolerance of OCCT's,
its holes, names "face N" instead of the translator's header, and a design file that saves and
loads them; tessellating an imported face converges to its area."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest

pytest.importorskip("OCP")

from core.design.io import dumps, loads
from core.design.model import TrimmedSurfaceObject
from core.exchange import import_design
from core.trim.area import trimmed_area
from core.trim.model import TrimmedSurface, domain_loop
from core.trim.tessellate import TrimMeshEvaluator, tessellate

from .trimmed_parts import PARTS, holes, occt_area

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

OCCT_EPS = 1e-10


def write(shape: Any, path: Path) -> Path:
    if path.suffix == ".step":
        from OCP.STEPControl import STEPControl_AsIs, STEPControl_Writer

        writer = STEPControl_Writer()
        writer.Transfer(shape, STEPControl_AsIs)
    else:
        from OCP.IGESControl import IGESControl_Writer

        writer = IGESControl_Writer("MM", 1)        # faces as B-rep (trimmed surfaces, entity 144 / 510)
        writer.AddShape(shape)
        writer.ComputeModel()
    assert writer.Write(str(path))
    return path


def imported(path: Path) -> Any:
    """STEP through the importer itself (worker process and all); IGES read in this process by
    the worker's own function: the importer's pre-check of reals misreads an IGES directory
    entry such as ``000010200D0000305`` as a huge number (reported, not this room's file)."""
    if path.suffix == ".step":
        return import_design(path)
    from core.exchange.occt_reader import design_of_reading, read_file

    return design_of_reading(read_file(str(path), "iges"))


def area_of(design: Any) -> float:
    total = 0.0
    for obj in design.objects:
        if isinstance(obj, TrimmedSurfaceObject):
            total += trimmed_area(obj.trimmed)
        else:
            total += trimmed_area(TrimmedSurface(obj.surface, domain_loop(obj.surface)))
    return total


@pytest.mark.parametrize("suffix", [".step", ".igs"])
@pytest.mark.parametrize("name", ["block", "plate"])
def test_an_occt_part_comes_back_with_its_area_holes_and_face_names(tmp_path: Path, name: str, suffix: str) -> None:
    shape = PARTS[name]()
    result = imported(write(shape, tmp_path / f"{name}{suffix}"))
    design = result.design
    expected, error = occt_area(shape, OCCT_EPS)
    # the file holds the geometry to 15-17 digits; OCCT's integration its eps plus its own estimate
    assert area_of(design) == pytest.approx(expected, rel=1e-9, abs=10 * abs(error))
    assert sum(len(o.inner) for o in design.objects if isinstance(o, TrimmedSurfaceObject)) == holes(shape)
    names = [o.name for o in design.objects]
    assert all(n.startswith("face ") or " face " in n for n in names), names[:3]
    assert not any("translator" in n for n in names)
    assert result.skipped == ()
    # STEP keeps every trim; OCCT's IGES reader fits the pcurves of the block's spherical corners,
    # and one of them wanders out of the (u, v) domain at the pole: that face comes in whole
    # (its boundary is its domain's, so the area above is unchanged), named in one note
    assert result.notes == () if suffix == ".step" else len(result.notes) <= 1
    again = loads(dumps(design))
    assert area_of(again) == pytest.approx(area_of(design), rel=1e-14)


def test_the_block_of_the_issue_is_27_faces_and_5254_square_units(tmp_path: Path) -> None:
    design = import_design(write(PARTS["block"](), tmp_path / "part.step")).design
    assert len(design.objects) == 27
    assert area_of(design) == pytest.approx(5254.0529, abs=1e-4)


def test_the_tessellation_of_a_face_with_holes_converges_to_its_area() -> None:
    """The plate's top face (a plane: the mesh's only error is the holes' polygons): the mesh's
    area exceeds the exact one by less than the holes' perimeter times the chordal tolerance
    (each chord cuts off at most a sagitta's width), and falls with the tolerance."""
    from core.design.model import SurfaceObject
    from core.exchange.occt_document import _face_data
    from core.exchange.occt_knots import surface_from_data
    from core.exchange.trim_import import trimmed_of_data

    from .trimmed_parts import faces

    face = next(f for f in faces(PARTS["plate"]()) if (t := _face_data(f)[1]) is not None and len(t.inner) == 3)
    data, trim, _ = _face_data(face)
    obj = trimmed_of_data(SurfaceObject("face", surface_from_data(data)), trim)
    exact = trimmed_area(obj.trimmed)
    perimeter = 2 * np.pi * (4 + 5 + 6)
    (u0, u1), (v0, v1) = obj.surface.domain
    u, v = np.linspace(u0, u1, 41), np.linspace(v0, v1, 41)
    errors = []
    for tol in (0.06, 0.015):
        tess = tessellate(obj.trimmed, u, v, tol)
        points, normals = TrimMeshEvaluator(obj.surface, tess.uv).evaluate(obj.surface)
        p = points[tess.triangles]
        mesh = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum()
        assert 0 < mesh - exact <= perimeter * tol
        errors.append(mesh - exact)
        assert np.isfinite(normals).all()
    assert errors[1] < errors[0] / 2
