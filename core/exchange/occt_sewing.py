"""Surfaces that meet go out as one shape: their faces sewn into shells
(``BRepBuilderAPI_Sewing``), a closed shell made a solid (``ShapeFix_Solid.SolidFromShell``,
turned outward), each face's name and colour kept on a sub-shape label of the
XCAF document, so a part imported from STEP goes out as the solid it came in as.

Used by :func:`core.exchange.occt_document.document_of` when a design holds trimmed surfaces
(a design of untrimmed surfaces goes out as before, one label per object).
"""
from __future__ import annotations

from typing import Any, Callable

import numpy as np

from core.design.model import SurfaceObject
from core.errors import SplineError

#: the sewing tolerance, relative to the size of what is sewn (the faces' edges are built from
#: their pcurves to 1e-7 of it, so true neighbours are well within it and strangers far apart)
SEWING_TOLERANCE = 1e-6
PART_NAME = "part"


def _size(objects: list[SurfaceObject]) -> float:
    points = np.vstack([o.surface.control_net.reshape(-1, 3) for o in objects])
    return max(float(np.max(np.ptp(points, axis=0))), 1e-300)


def sew(faces: list[Any], tolerance: float) -> tuple[Any, Any]:
    """The sewn shape (closed shells made solids) and the sewing (to find each face's image)."""
    from OCP.BRep import BRep_Builder
    from OCP.BRepBuilderAPI import BRepBuilderAPI_Sewing
    from OCP.ShapeFix import ShapeFix_Solid
    from OCP.TopAbs import TopAbs_SHELL
    from OCP.TopExp import TopExp_Explorer
    from OCP.TopoDS import TopoDS, TopoDS_Compound

    sewing = BRepBuilderAPI_Sewing(tolerance)
    for face in faces:
        sewing.Add(face)
    sewing.Perform()
    sewn = sewing.SewedShape()
    compound, builder = TopoDS_Compound(), BRep_Builder()
    builder.MakeCompound(compound)
    explorer, shells = TopExp_Explorer(sewn, TopAbs_SHELL), 0
    while explorer.More():
        shell = TopoDS.Shell(explorer.Current())
        shells += 1
        if shell.Closed() or _closed(shell):
            fix = ShapeFix_Solid()
            builder.Add(compound, fix.SolidFromShell(shell))
        else:
            builder.Add(compound, shell)
        explorer.Next()
    free = TopExp_Explorer(sewn, TopAbs_SHELL)
    if shells == 0 and not free.More():
        return sewn, sewing
    # faces left out of every shell stay as they are
    from OCP.TopAbs import TopAbs_FACE

    loose = TopExp_Explorer(sewn, TopAbs_FACE, TopAbs_SHELL)
    while loose.More():
        builder.Add(compound, loose.Current())
        loose.Next()
    return compound, sewing


def _closed(shell: Any) -> bool:
    """Whether every edge of the shell is shared by two faces (BRep_Tool's closed flag may be unset)."""
    from OCP.BRepCheck import BRepCheck_Shell, BRepCheck_Status

    return BRepCheck_Shell(shell).Closed() == BRepCheck_Status.BRepCheck_NoError


def add_sewn(shapes: Any, colors: Any, objects: list[SurfaceObject], face_of: Callable[[Any], Any],
             name_label: Callable[[Any, str], None], color_label: Callable[[Any, str], None]
             ) -> tuple[list[str], list[tuple[str, str]]]:
    """Sew the objects' faces, add the result as one labelled shape with a named sub-shape per
    face; returns the exported names and the refused (name, why)."""
    from OCP.TDF import TDF_Label

    faces, kept, refused = [], [], []
    for obj in objects:
        try:
            faces.append(face_of(obj))
            kept.append(obj)
        except SplineError as exc:
            refused.append((obj.name, str(exc)))
    if not faces:
        return [], refused
    shape, sewing = sew(faces, SEWING_TOLERANCE * _size(kept))
    label = shapes.AddShape(shape, False)
    name_label(label, PART_NAME)
    for obj, face in zip(kept, faces):
        image = sewing.Modified(face) if sewing.IsModified(face) else face
        sub = TDF_Label()
        if shapes.FindSubShape(label, image, sub) or not (sub := shapes.AddSubShape(label, image)).IsNull():
            name_label(sub, obj.name)
            color_label(sub, obj.display.color)
            if not obj.display.visible:
                colors.SetVisibility(sub, False)
    if not any(o.display.visible for o in kept):        # STEP writes INVISIBILITY for whole shapes only
        colors.SetVisibility(label, False)
    return [o.name for o in kept], refused
