"""Curve › Rebuild… and Surface › Rebuild… (Rhino's Rebuild): the current object remade with a
typed point count and degree (:mod:`core.ops.rebuild`), previewed over the original while the
dialog is open, with the measured deviation in the dialog and, on OK, in the Results panel;
OK replaces the object in one undo step, Cancel leaves it as it was."""
from __future__ import annotations

from typing import Any, cast

from app.actions import CURVE, SURFACE, ActionSpec
from app.editor import EditorContext, Feature
from app.model.commands import ReplaceObject
from app.modelling.dialog import ConstructionDialog, Outcome
from app.modelling.fields import Field
from app.modelling.live_preview import LivePreview, SourceWatch
from app.results.feature import write
from core.ops.rebuild import MAX_POINTS, Rebuilt, rebuild_curve, rebuild_surface


def deviation_text(rebuilt: Rebuilt) -> str:
    where = rebuilt.where
    at = f"t = {where:.6g}" if isinstance(where, float) else f"(u, v) = ({where[0]:.6g}, {where[1]:.6g})"
    return f"deviation {rebuilt.deviation:.6g} at {at}"


class Rebuild:
    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.preview = LivePreview(ctx.doc)
        self.dialog: ConstructionDialog | None = None

    def cancel(self) -> None:
        if self.dialog is not None:
            self.dialog.reject()

    def open(self) -> None:
        doc = self.ctx.doc
        object_id = doc.selected_id
        obj = doc.selected_object()
        if obj is None or object_id is None or not obj.directions:       # a point object has nothing to rebuild
            return
        self.cancel()
        surface = len(obj.directions) == 2
        if surface:
            du, dv = obj.directions[0], obj.directions[-1]
            fields = [Field("points_u", "Points in u", du.n_user, "Control points in u after the rebuild",
                            low=2, high=MAX_POINTS),
                      Field("points_v", "Points in v", dv.n_user, "Control points in v after the rebuild",
                            low=2, high=MAX_POINTS),
                      Field("degree_u", "Degree in u", du.degree, "Degree in u (1 to 10)", low=1, high=10),
                      Field("degree_v", "Degree in v", dv.degree, "Degree in v (1 to 10)", low=1, high=10)]
        else:
            d = obj.directions[0]
            fields = [Field("points", "Points", d.n_user, "Control points after the rebuild", low=2, high=MAX_POINTS),
                      Field("degree", "Degree", d.degree, "Degree after the rebuild (1 to 10)", low=1, high=10)]

        def build(values: dict[str, Any]) -> Outcome:
            current = doc.object(object_id)
            if surface:
                rebuilt = rebuild_surface(cast(Any, current.geometry), (values["points_u"], values["points_v"]),
                                          (values["degree_u"], values["degree_v"]))
            else:
                rebuilt = rebuild_curve(cast(Any, current.geometry), values["points"], values["degree"])
            self.last = rebuilt
            return Outcome(current.with_geometry(cast(Any, rebuilt.geometry)), deviation_text(rebuilt), values)

        dialog = ConstructionDialog(self.ctx.parent, f"Rebuild {obj.name}", fields, build, self.preview, False,
                                    "The object on uniform knots with the point count and degree below; "
                                    "the deviation is the largest distance from the original.")
        dialog.setObjectName("rebuild")

        def gone(name: str) -> None:
            self.ctx.notify(f"Rebuild closed: {name} is no longer in the design")
            dialog.reject()

        watch = SourceWatch(doc, [object_id], dialog.schedule, gone)

        def accepted() -> None:
            outcome = dialog.outcome
            if outcome is None:
                return
            old = doc.object(object_id)
            text = f"Rebuild {old.name}"
            command = ReplaceObject(doc, object_id, old, outcome.obj, text)
            command.python = _line(doc, object_id, outcome.values, surface)
            self.ctx.undo.push(command)
            shape = outcome.obj.directions
            counts = " × ".join(str(x.n_user) for x in shape)
            degrees = " × ".join(str(x.degree) for x in shape)
            write(self.ctx, f"Rebuild {old.name}: {counts} points, degree {degrees}, {outcome.note}")

        def finished(*_: object) -> None:
            watch.close()
            dialog.deleteLater()
            if self.dialog is dialog:
                self.dialog = None

        dialog.accepted.connect(accepted)
        dialog.finished.connect(finished)
        self.dialog = dialog
        dialog.open_beside()


def build(ctx: EditorContext) -> tuple[Feature, Rebuild]:
    rebuild = Rebuild(ctx)
    specs = [ActionSpec("curve.rebuild", "Curve", "Rebuild Wit&h Points and Degree…", rebuild.open, "Ctrl+Shift+B",
                        "Rebuild the current curve with a chosen point count and degree (uniform knots), "
                        "showing the deviation", CURVE, section="rebuild"),
             ActionSpec("surface.rebuild", "Surface", "Rebuild Wit&h Points and Degree…", rebuild.open,
                        "Ctrl+Alt+Shift+B",
                        "Rebuild the current surface with chosen point counts and degrees (uniform knots), "
                        "showing the deviation", SURFACE, section="rebuild")]
    return Feature(actions=specs, reset=rebuild.cancel, close=rebuild.cancel), rebuild


def _line(doc: Any, object_id: int, values: dict[str, Any], surface: bool) -> str:
    """The echo's line: ``knotwork.rebuild(name, points, degree)`` with the dialog's numbers."""
    from app.modelling.echo_lines import refs
    from knotwork.lines import call

    if surface:
        return call("rebuild", refs(doc, [object_id])[0], (int(values["points_u"]), int(values["points_v"])),
                    (int(values["degree_u"]), int(values["degree_v"])))
    return call("rebuild", refs(doc, [object_id])[0], int(values["points"]), int(values["degree"]))
