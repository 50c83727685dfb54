"""Trimmed surfaces go out to STEP as faces with their wires, sewn into the solid they came from:
OCCT reads the file back as one valid solid (``BRepCheck_Analyzer``) with the part's faces,
holes and area (1e-6 relative, The bound: the 3-D edges are built from the pcurves to
OCCT's 1e-7), and Knotwork reads it back with the same trims."""
from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("OCP")

from core.design.model import TrimmedSurfaceObject
from core.exchange import export_design, import_design

from .test_trimmed_files import area_of, write
from .trimmed_parts import PARTS, faces, holes, occt_area

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`


def read_back(path: Path) -> Any:
    from OCP.STEPControl import STEPControl_Reader

    reader = STEPControl_Reader()
    reader.ReadFile(str(path))
    reader.TransferRoots()
    return reader.OneShape()


def solids(shape: Any) -> int:
    from OCP.TopAbs import TopAbs_SOLID
    from OCP.TopExp import TopExp_Explorer

    explorer, count = TopExp_Explorer(shape, TopAbs_SOLID), 0
    while explorer.More():
        count += 1
        explorer.Next()
    return count


@pytest.mark.parametrize("name", ["block", "plate", "cut_sphere"])
def test_a_part_goes_out_as_a_valid_solid_with_its_faces_holes_and_area(tmp_path: Path, name: str) -> None:
    from OCP.BRepCheck import BRepCheck_Analyzer

    shape = PARTS[name]()
    design = import_design(write(shape, tmp_path / "in.step")).design
    export_design(design, tmp_path / "out.step")
    back = read_back(tmp_path / "out.step")
    assert BRepCheck_Analyzer(back).IsValid()
    assert solids(back) == solids(shape) == 1
    assert len(faces(back)) == len(faces(shape)) and holes(back) == holes(shape)
    theirs, _ = occt_area(shape)
    assert occt_area(back)[0] == pytest.approx(theirs, rel=1e-6)
    again = import_design(tmp_path / "out.step").design
    assert area_of(again) == pytest.approx(area_of(design), rel=1e-6)
    assert sum(isinstance(o, TrimmedSurfaceObject) for o in again.objects) == \
        sum(isinstance(o, TrimmedSurfaceObject) for o in design.objects)
