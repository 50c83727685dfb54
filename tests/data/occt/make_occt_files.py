"""Writes the small STEP and IGES files that tests/core/test_exchange_occt_files.py imports, with
OpenCASCADE's own writers and their default settings (not Knotwork's exporter):

* line:      an edge on the segment (0, 0, 0) - (3, 4, 0) (Geom_Line, edge range [0, 5])
* circle:    an edge on the full circle of radius 2 about (1, 2, 3), axis z (Geom_Circle)
* cylinder:  a face on a cylinder of radius 1.5, axis z, height 0..2, a quarter turn (u in [0, pi/2])
* bspline:   a face on a non-rational bicubic B-spline surface, 4 x 4 poles z = (i - 1.5)(j - 1.5)

Run from the repository root: ``python tests/data/occt/make_occt_files.py``; commit the files.
"""
from __future__ import annotations

import math
from pathlib import Path

from OCP.BRepBuilderAPI import BRepBuilderAPI_MakeEdge, BRepBuilderAPI_MakeFace
from OCP.collections import Array1_double, Array1_int, Array2_gp_Pnt
from OCP.GC import GC_MakeSegment
from OCP.Geom import Geom_BSplineSurface, Geom_Circle, Geom_CylindricalSurface
from OCP.gp import gp_Ax2, gp_Ax3, gp_Dir, gp_Pnt
from OCP.IGESControl import IGESControl_Writer
from OCP.STEPControl import STEPControl_StepModelType, STEPControl_Writer

HERE = Path(__file__).resolve().parent


def shapes() -> dict[str, object]:
    line = BRepBuilderAPI_MakeEdge(GC_MakeSegment(gp_Pnt(0, 0, 0), gp_Pnt(3, 4, 0)).Value()).Edge()
    circle = BRepBuilderAPI_MakeEdge(Geom_Circle(gp_Ax2(gp_Pnt(1, 2, 3), gp_Dir(0, 0, 1)), 2.0)).Edge()
    cylinder = BRepBuilderAPI_MakeFace(Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 1.5),
                                       0.0, math.pi / 2, 0.0, 2.0, 1e-7).Face()
    poles = Array2_gp_Pnt(1, 4, 1, 4)
    for i in range(4):
        for j in range(4):
            poles.SetValue(i + 1, j + 1, gp_Pnt(i, j, (i - 1.5) * (j - 1.5)))
    knots, mults = Array1_double(1, 2), Array1_int(1, 2)
    knots.SetValue(1, 0.0), knots.SetValue(2, 1.0), mults.SetValue(1, 4), mults.SetValue(2, 4)
    bspline = BRepBuilderAPI_MakeFace(Geom_BSplineSurface(poles, knots, knots, mults, mults, 3, 3), 1e-7).Face()
    return {"line": line, "circle": circle, "cylinder": cylinder, "bspline": bspline}


def main() -> None:
    for name, shape in shapes().items():
        step = STEPControl_Writer()
        step.Transfer(shape, STEPControl_StepModelType.STEPControl_AsIs)
        step.Write(str(HERE / f"{name}.step"))
        iges = IGESControl_Writer("MM", 0)
        iges.AddShape(shape)
        iges.ComputeModel()
        iges.Write(str(HERE / f"{name}.igs"))


if __name__ == "__main__":
    main()
