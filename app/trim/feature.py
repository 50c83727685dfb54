"""Surface > Trim with Curve, Trim with Curve Along Normal, Split by Curve, Untrim Last Hole,
Untrim All; Curve > Project onto Surface, Duplicate Edge — each an ActionSpec, greyed out unless
its objects are selected, each one undo step (:mod:`.edits`)."""
from __future__ import annotations

from typing import Any

import numpy as np

from app.actions import ActionSpec, Rule
from app.editor import EditorContext, Feature
from core.design.model import TrimmedSurfaceObject

from .edits import TrimEdits


def _kinds(doc: Any) -> tuple[int, int]:
    objects = doc.selected_objects()
    return sum(len(o.directions) == 1 for o in objects), sum(len(o.directions) == 2 for o in objects)


SURFACE_AND_CURVE = Rule("a selected surface and a selected curve", lambda doc: min(_kinds(doc)) >= 1)
TRIMMED = Rule("a selected trimmed surface", lambda doc: isinstance(doc.selected_object(), TrimmedSurfaceObject))


def view_direction(ctx: EditorContext) -> np.ndarray:
    camera = ctx.plotter.renderer.GetActiveCamera()
    return np.asarray(camera.GetFocalPoint(), float) - np.asarray(camera.GetPosition(), float)


def build(ctx: EditorContext) -> tuple[Feature, TrimEdits]:
    edits = TrimEdits(ctx.doc, ctx.undo, ctx.notify, lambda: view_direction(ctx))
    specs = [
        ActionSpec("surface.trim_with_curve", "Surface", "&Trim with Curve", lambda: edits.trim(False), "Ctrl+Shift+T",
                   tip="Cut a hole in the selected surface where the selected closed curve, projected along "
                       "the view, encloses", enabled_when=SURFACE_AND_CURVE, section="trim"),
        ActionSpec("surface.trim_along_normal", "Surface", "Trim with Curve Along Nor&mal", lambda: edits.trim(True),
                   tip="Cut a hole where the selected closed curve, carried to the surface along its normal, "
                       "encloses", enabled_when=SURFACE_AND_CURVE, section="trim"),
        ActionSpec("surface.split_by_curve", "Surface", "S&plit by Curve", edits.split,
                   tip="Split the selected surface in two along the selected closed curve (projected along "
                       "the view)", enabled_when=SURFACE_AND_CURVE, section="trim"),
        ActionSpec("surface.untrim_hole", "Surface", "Untrim &Last Hole", lambda: edits.untrim(False),
                   tip="Close the hole cut last in the selected trimmed surface", enabled_when=TRIMMED,
                   section="trim"),
        ActionSpec("surface.untrim_all", "Surface", "Untrim &All", lambda: edits.untrim(True), "Ctrl+Alt+U",
                   tip="Give back the whole surface under the selected trimmed surface", enabled_when=TRIMMED,
                   section="trim"),
        ActionSpec("curve.project_onto_surface", "Curve", "Project onto Surf&ace", edits.project,
                   tip="A new curve on the selected surface: the selected curve projected along the view",
                   enabled_when=SURFACE_AND_CURVE, section="trim"),
        ActionSpec("curve.duplicate_edge", "Curve", "Duplicate Ed&ge", edits.duplicate_edges,
                   tip="New curves along every trim edge of the selected trimmed surface", enabled_when=TRIMMED,
                   section="trim"),
    ]
    return Feature(actions=specs), edits
