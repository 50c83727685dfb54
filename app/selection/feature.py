"""Edit › Select All / Select None / Invert Selection / Select Previous, declared as actions;
Escape is Select None's key everywhere, the 3-D view included (there a drag or a waiting tool
takes it first; right after an Escape closed a menu it does nothing, :mod:`.menu_escape`).
Clicks and rectangles in the view select through the band-and-click tool
(:mod:`app.interaction.band_select`); the scene highlights the selected objects
(``ObjectView.set_highlighted``), so a click on empty space that deselects shows it."""
from __future__ import annotations

from app.actions import OBJECTS, ActionSpec, Rule, Std
from app.editor import EditorContext, Feature
from app.interaction.band_select import BandSelect
from app.interaction.tool import BAND, ToolSpec

from .control import SelectionControl
from .menu_escape import MenuEscapeGuard

ANYTHING = Rule("a selection", lambda doc: bool(doc.selected_ids) or doc.selected_id is not None)


def build(ctx: EditorContext) -> tuple[Feature, SelectionControl]:
    control = SelectionControl(ctx.doc, ctx.notify)
    guard = MenuEscapeGuard(ctx.parent)

    def select_none() -> None:
        if guard.just_closed_a_menu():           # the second Escape of "close the menu"
            ctx.notify("Escape closed the menu; the selection stays (Escape again deselects)")
            return
        control.select_none()

    specs = [
        ActionSpec("edit.select_all", "Edit", "Select &All", control.select_all, Std.SelectAll,
                   "Select every point of the current object (again: every object; no object: every object)",
                   OBJECTS, section="select"),
        ActionSpec("edit.select_none", "Edit", "Select &None", select_none, "Esc",
                   "Select nothing (in the view, Escape first cancels a drag)", ANYTHING, section="select"),
        ActionSpec("edit.invert_selection", "Edit", "&Invert Selection", control.invert, "Ctrl+Shift+I",
                   "Select the other points of the current object, or the other objects when no point is selected",
                   OBJECTS, section="select"),
        ActionSpec("edit.select_previous", "Edit", "Select Pre&vious", control.select_previous, "Ctrl+Shift+D",
                   "Select again what was selected before the last deselect (an Escape too many, a click on "
                   "empty space)", Rule("an earlier selection", lambda doc: control.can_select_previous()),
                   section="select"),
    ]
    return Feature(actions=specs, tools=[ToolSpec(BandSelect(ctx.tools, ctx.scene.pick_actors), BAND)]), control
