"""The modelling commands on the selected curves: open a family's (non-modal) dialog with its live
preview, which follows the source curves while the user drags them, then push the accepted result
as ONE undo step — a new surface (and, when asked, each source
curve hidden: a display change), a new curve, or the first curve changed. A refusal (too few
curves, a broken rule) changes nothing."""
from __future__ import annotations

from typing import Any, Callable, Sequence, cast

from app.editor import EditorContext
from app.model.commands import AddObject, ReplaceObject
from core import BSplineCurve, BSplineSurface
from core.design.model import CurveObject, SurfaceObject, with_display

from .curve_families import CURVE_FAMILIES, CurveFamily
from .dialog import Build, ConstructionDialog, Outcome
from .echo_lines import curve_line, refs, surface_line
from .live_preview import LivePreview, SourceWatch
from .surface_families import FAMILIES, SURFACES, Family

Source = tuple[int, CurveObject]


def selected_curves(ctx: EditorContext) -> list[Source]:
    """The selected curves with their ids, in selection order (the current one last)."""
    doc = ctx.doc
    return [(i, cast(CurveObject, doc.object(i)))          # the test keeps curves only
            for i in doc.selected_ids if i in doc and len(doc.object(i).directions) == 1]


def sources_for(ctx: EditorContext, fewest: int, most: int | None) -> list[Source] | None:
    """The curves a command takes: one — the current curve (else the first selected one); more —
    the selected curves in selection order. None (and a note) when there are too few."""
    curves = selected_curves(ctx)
    if most == 1:
        current = ctx.doc.selected_id
        curves = [s for s in curves if s[0] == current] or curves[:1]
    if len(curves) < fewest:
        ctx.notify(f"Select {fewest} curve{'s' if fewest > 1 else ''} first (Ctrl+click adds one)")
        return None
    return curves if most is None else curves[:most]


def _geometries(sources: Sequence[Source]) -> list[BSplineCurve]:
    return [obj.geometry for _, obj in sources]


class Modelling:
    """Runs the families of :mod:`.surface_families` and :mod:`.curve_families` on ``ctx``. The
    dialog each opens is non-modal and kept as :attr:`dialog` while open (one at a time: a new
    command cancels the open one): its preview follows the source curves as the user drags their
    points in the view, OK pushes the result as one undo step, Cancel leaves everything as it
    was, and deleting a source curve (or opening another design) closes it."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.preview = LivePreview(ctx.doc)
        self.dialog: ConstructionDialog | None = None

    def _open(self, title: str, fields: Any, build: Build, hide_option: bool, intro: str, ids: Sequence[int],
              commit: Callable[[Outcome, bool], None]) -> None:
        self.cancel()
        dialog = ConstructionDialog(self.ctx.parent, title, fields, build, self.preview, hide_option, intro)
        dialog.setObjectName("construction")

        def gone(name: str) -> None:
            self.ctx.notify(f"{title} closed: {name} is no longer in the design")
            dialog.reject()

        watch = SourceWatch(self.ctx.doc, ids, dialog.schedule, gone)

        def finished(*_: object) -> None:
            watch.close()
            dialog.deleteLater()
            if self.dialog is dialog:
                self.dialog = None

        def accepted() -> None:
            if dialog.outcome is not None:
                commit(dialog.outcome, dialog.hide_sources.isChecked())

        dialog.accepted.connect(accepted)
        dialog.finished.connect(finished)
        self.dialog = dialog
        dialog.open_beside()

    def cancel(self) -> None:
        """Close the open dialog, if any, as Cancel does."""
        if self.dialog is not None:
            self.dialog.reject()

    def _surfaces(self) -> list[BSplineSurface]:
        """The design's surfaces (a loft may leave one of them tangentially)."""
        doc = self.ctx.doc
        return [cast(BSplineSurface, doc.object(i).geometry) for i in doc.ids() if len(doc.object(i).directions) == 2]

    def _current(self, ids: Sequence[int]) -> list[BSplineCurve]:
        doc = self.ctx.doc
        return [cast(CurveObject, doc.object(i)).geometry for i in ids]

    # ------------------------------------------------------------------ Surface › From Curves
    def surface(self, key: str) -> None:
        family: Family = FAMILIES[key]
        sources = sources_for(self.ctx, family.fewest, family.most)
        if sources is None:
            return
        ids = [i for i, _ in sources]
        name = self.ctx.doc.unique_name(family.name)

        def build(values: dict[str, Any]) -> Outcome:
            surface, note = family.make(self._current(ids), {**values, SURFACES: self._surfaces()})
            return Outcome(SurfaceObject(name, surface), note, values)

        def commit(outcome: Outcome, hide: bool) -> None:
            doc, undo = self.ctx.doc, self.ctx.undo
            text = f"{family.name} of {', '.join(doc.object(i).name for i in ids)}"
            line = surface_line(key, refs(doc, ids), self._current(ids), outcome.values, name, hide)
            undo.beginMacro(text)
            if hide:
                for object_id in ids:
                    obj = doc.object(object_id)
                    hidden = ReplaceObject(doc, object_id, obj, with_display(obj, visible=False), f"Hide {obj.name}")
                    hidden.python = "" if line else None          # the verb's hide_sources=True covers it
                    undo.push(hidden)
            added = AddObject(doc, outcome.obj, text)
            added.python = line
            undo.push(added)
            undo.endMacro()
            self.ctx.notify(f"{text}{': ' + outcome.note if outcome.note else ''}")

        self._open(f"{family.name} from curves", family.fields(_geometries(sources)), build, True, family.intro,
                   ids, commit)

    # ------------------------------------------------------------------ Curve › Curve to curve
    def curve(self, key: str) -> None:
        family: CurveFamily = CURVE_FAMILIES[key]
        sources = sources_for(self.ctx, family.count, family.count)
        if sources is None:
            return
        ids = [i for i, _ in sources]
        first_id = ids[0]
        name = self.ctx.doc.unique_name(family.name)

        def build(values: dict[str, Any]) -> Outcome:
            curve, note = family.make(self._current(ids), values)
            first = cast(CurveObject, self.ctx.doc.object(first_id))          # a source: a curve
            obj = first.with_geometry(curve) if family.replaces else CurveObject(name, curve)
            return Outcome(obj, note, values)

        def commit(outcome: Outcome, _: bool) -> None:
            doc = self.ctx.doc
            line = curve_line(key, refs(doc, ids), self._current(ids), outcome.values, name)
            command: ReplaceObject | AddObject
            if family.replaces:
                first = doc.object(first_id)
                text = f"{family.name} {first.name}"
                command = ReplaceObject(doc, first_id, first, outcome.obj, text)
            else:
                text = f"{family.name} of {', '.join(doc.object(i).name for i in ids)}"
                command = AddObject(doc, outcome.obj, text)
            command.python = line
            self.ctx.undo.push(command)
            self.ctx.notify(f"{text}{': ' + outcome.note if outcome.note else ''}")

        self._open(family.name, family.fields(_geometries(sources)), build, False, family.intro, ids, commit)
