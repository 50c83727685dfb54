"""Rhino .3dm Breps come in face by face with their trims: rhino3dm gives no 2-D trim curves,
so the pcurves are the edges projected onto each face (core.exchange.rhino_breps); the areas
match the exact ones to the projection's tolerance, a cylinder's seam is handled, names are
"face N" through the file (the Brep's name before it when it has one)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

r3 = pytest.importorskip("rhino3dm")

from core.design.model import TrimmedSurfaceObject  # noqa: E402
from core.exchange import import_design  # noqa: E402
from core.exchange.rhino_breps import TOLERANCE  # noqa: E402
from core.trim.area import trimmed_area  # noqa: E402
from core.trim.model import TrimmedSurface, domain_loop  # noqa: E402


def area(obj) -> float:  # type: ignore[no-untyped-def]
    if isinstance(obj, TrimmedSurfaceObject):
        return trimmed_area(obj.trimmed)
    return trimmed_area(TrimmedSurface(obj.surface, domain_loop(obj.surface)))


def test_a_trimmed_plane_and_a_closed_cylinder_come_in_with_their_trims(tmp_path: Path) -> None:
    model = r3.File3dm()
    disc = r3.Brep.CreateTrimmedPlane(r3.Plane.WorldXY(), r3.Circle(r3.Point3d(1, 2, 0), 3.0).ToNurbsCurve())
    model.Objects.AddBrep(disc)
    cylinder = r3.Brep.CreateFromCylinder(r3.Cylinder(r3.Circle(2.0), 5.0), True, True)
    attributes = r3.ObjectAttributes()
    attributes.Name = "can"
    model.Objects.AddBrep(cylinder, attributes)
    path = tmp_path / "breps.3dm"
    assert model.Write(str(path), 7)
    result = import_design(path)
    objects = result.design.objects
    assert [o.name for o in objects] == ["face 1", "can face 1", "can face 2", "can face 3"]
    assert result.skipped == () and result.notes == ()
    kinds = [isinstance(o, TrimmedSurfaceObject) for o in objects]
    assert kinds == [True, False, True, True]            # the cylinder's side: its loop is its domain's edge
    # the projection is within TOLERANCE of each surface's size: the area within a band that wide
    # along the boundary (perimeter x tolerance), relative to the area
    for obj, exact, perimeter, size in ((objects[0], np.pi * 9, 6 * np.pi, 6 * np.sqrt(2)),
                                        (objects[2], np.pi * 4, 4 * np.pi, 4 * np.sqrt(2)),
                                        (objects[3], np.pi * 4, 4 * np.pi, 4 * np.sqrt(2))):
        assert area(obj) == pytest.approx(exact, abs=perimeter * TOLERANCE * size)
    assert area(objects[1]) == pytest.approx(2 * np.pi * 2 * 5, rel=1e-12)
