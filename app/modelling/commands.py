"""The modelling commands on the selected curves: open a family's dialog with its live preview,
then push the accepted result as ONE undo step — a new surface (and, when asked, each source
curve hidden: a display change), a new curve, or the first curve changed. A refusal (too few
curves, a broken rule) changes nothing."""
from __future__ import annotations

from typing import Any, Sequence, cast

from core import BSplineCurve
from core.design.model import CurveObject, SurfaceObject, with_display

from app.editor import EditorContext
from app.model.commands import AddObject, ReplaceObject

from .curve_families import CURVE_FAMILIES, CurveFamily
from .dialog import ConstructionDialog, Outcome
from .live_preview import LivePreview
from .surface_families import FAMILIES, Family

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
    """Runs the families of :mod:`.surface_families` and :mod:`.curve_families` on ``ctx``; the
    dialog each opens is kept as :attr:`dialog` while open (tests answer it)."""

    def __init__(self, ctx: EditorContext) -> None:
        self.ctx = ctx
        self.preview = LivePreview(ctx.doc)
        self.dialog: ConstructionDialog | None = None

    def _ask(self, title: str, fields: Any, build: Any, hide_option: bool, intro: str) -> \
            tuple[Outcome, bool] | None:
        self.dialog = ConstructionDialog(self.ctx.parent, title, fields, build, self.preview, hide_option, intro)
        try:
            outcome = self.dialog.ask()
            hide = self.dialog.hide_sources.isChecked()
        finally:
            self.dialog.deleteLater()
            self.dialog = None
        return None if outcome is None else (outcome, hide)

    # ------------------------------------------------------------------ Surface › From Curves
    def surface(self, key: str) -> None:
        family: Family = FAMILIES[key]
        sources = sources_for(self.ctx, family.fewest, family.most)
        if sources is None:
            return
        curves = _geometries(sources)
        name = self.ctx.doc.unique_name(family.name)

        def build(values: dict[str, Any]) -> Outcome:
            surface, note = family.make(curves, values)
            return Outcome(SurfaceObject(name, surface), note)

        answer = self._ask(f"{family.name} from curves", family.fields(curves), build, True, family.intro)
        if answer is None:
            return
        outcome, hide = answer
        text = f"{family.name} of {', '.join(obj.name for _, obj in sources)}"
        undo = self.ctx.undo
        undo.beginMacro(text)
        if hide:
            for object_id, obj in sources:
                undo.push(ReplaceObject(self.ctx.doc, object_id, obj, with_display(obj, visible=False),
                                        f"Hide {obj.name}"))
        undo.push(AddObject(self.ctx.doc, outcome.obj, text))
        undo.endMacro()
        self.ctx.notify(f"{text}{': ' + outcome.note if outcome.note else ''}")

    # ------------------------------------------------------------------ Curve › Curve to curve
    def curve(self, key: str) -> None:
        family: CurveFamily = CURVE_FAMILIES[key]
        sources = sources_for(self.ctx, family.count, family.count)
        if sources is None:
            return
        curves = _geometries(sources)
        first_id, first = sources[0]
        name = self.ctx.doc.unique_name(family.name)

        def build(values: dict[str, Any]) -> Outcome:
            curve, note = family.make(curves, values)
            obj = first.with_geometry(curve) if family.replaces else CurveObject(name, curve)
            return Outcome(obj, note)

        answer = self._ask(family.name, family.fields(curves), build, False, family.intro)
        if answer is None:
            return
        outcome, _ = answer
        if family.replaces:
            text = f"{family.name} {first.name}"
            self.ctx.undo.push(ReplaceObject(self.ctx.doc, first_id, first, outcome.obj, text))
        else:
            text = f"{family.name} of {', '.join(obj.name for _, obj in sources)}"
            self.ctx.undo.push(AddObject(self.ctx.doc, outcome.obj, text))
        self.ctx.notify(f"{text}{': ' + outcome.note if outcome.note else ''}")
