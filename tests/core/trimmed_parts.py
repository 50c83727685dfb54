"""Parts built in OpenCASCADE for the trimmed-surface tests (the oracle builds them, Knotwork
reads them): the filleted block with a hole, a plate with three holes, a sphere cut
by a plane and a revolved part; plus OCCT's area and face classifier to compare with."""
from __future__ import annotations

from typing import Any

import numpy as np


def _faces(shape: Any) -> list[Any]:
    from OCP.TopAbs import TopAbs_FACE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    out, explorer = [], TopExp_Explorer(shape, TopAbs_FACE)
    while explorer.More():
        out.append(TopoDS.Face(explorer.Current()))
        explorer.Next()
    return out


def block() -> Any:
    """40 x 30 x 20, every edge filleted r = 3, a hole r = 6 drilled through (OCCT area 5,254)."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepFilletAPI import BRepFilletAPI_MakeFillet
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt
    from OCP.TopAbs import TopAbs_EDGE
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS

    box = BRepPrimAPI_MakeBox(40, 30, 20).Shape()
    fillet = BRepFilletAPI_MakeFillet(box)
    explorer = TopExp_Explorer(box, TopAbs_EDGE)
    while explorer.More():
        fillet.Add(3.0, TopoDS.Edge(explorer.Current()))
        explorer.Next()
    drill = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(20, 15, -5), gp_Dir(0, 0, 1)), 6, 30).Shape()
    return BRepAlgoAPI_Cut(fillet.Shape(), drill).Shape()


def plate() -> Any:
    """A 60 x 40 x 5 plate with three holes of radii 4, 5, 6."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeCylinder
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    shape = BRepPrimAPI_MakeBox(60, 40, 5).Shape()
    for (x, y), r in (((12, 12), 4.0), ((30, 26), 5.0), ((48, 14), 6.0)):
        drill = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, -1), gp_Dir(0, 0, 1)), r, 7).Shape()
        shape = BRepAlgoAPI_Cut(shape, drill).Shape()
    return shape


def cut_sphere() -> Any:
    """A sphere of radius 5 with the cap above z = 2 cut away by a plane."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Cut
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeBox, BRepPrimAPI_MakeSphere
    from OCP.gp import gp_Pnt

    sphere = BRepPrimAPI_MakeSphere(5.0).Shape()
    return BRepAlgoAPI_Cut(sphere, BRepPrimAPI_MakeBox(gp_Pnt(-10, -10, 2), gp_Pnt(10, 10, 10)).Shape()).Shape()


def revolved() -> Any:
    """A revolved part: a cylinder r = 4 fused with a sphere r = 5 (a cylinder fused with a sphere)."""
    from OCP.BRepAlgoAPI import BRepAlgoAPI_Fuse
    from OCP.BRepPrimAPI import BRepPrimAPI_MakeCylinder, BRepPrimAPI_MakeSphere
    from OCP.gp import gp_Ax2, gp_Dir, gp_Pnt

    cylinder = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -10), gp_Dir(0, 0, 1)), 4.0, 20.0).Shape()
    return BRepAlgoAPI_Fuse(cylinder, BRepPrimAPI_MakeSphere(5.0).Shape()).Shape()


PARTS = {"block": block, "plate": plate, "cut_sphere": cut_sphere, "revolved": revolved}


def occt_area(shape: Any, eps: float = 1e-10) -> tuple[float, float]:
    """OCCT's area of a shape and its own error estimate (``BRepGProp.SurfaceProperties`` with ``eps``)."""
    from OCP.BRepGProp import BRepGProp
    from OCP.GProp import GProp_GProps

    props = GProp_GProps()
    error = BRepGProp.SurfaceProperties_s(shape, props, eps)
    return float(props.Mass()), float(error)


def holes(shape: Any) -> int:
    """Inner wires over all faces."""
    from OCP.BRepTools import BRepTools
    from OCP.TopAbs import TopAbs_WIRE
    from OCP.TopExp import TopExp_Explorer

    count = 0
    for face in _faces(shape):
        outer, explorer = BRepTools.OuterWire_s(face), TopExp_Explorer(face, TopAbs_WIRE)
        while explorer.More():
            count += not explorer.Current().IsSame(outer)
            explorer.Next()
    return count


def occt_states(face: Any, uv: np.ndarray, tolerance: float) -> np.ndarray:
    """``BRepClass_FaceClassifier`` of each (u, v): 1 IN, 0 ON, -1 OUT."""
    from OCP.BRepClass import BRepClass_FaceClassifier
    from OCP.gp import gp_Pnt2d
    from OCP.TopAbs import TopAbs_IN, TopAbs_ON

    out = np.empty(uv.shape[0], np.int8)
    for k, (u, v) in enumerate(uv.tolist()):
        state = BRepClass_FaceClassifier(face, gp_Pnt2d(u, v), tolerance).State()
        out[k] = 1 if state == TopAbs_IN else (0 if state == TopAbs_ON else -1)
    return out


def faces(shape: Any) -> list[Any]:
    return _faces(shape)
