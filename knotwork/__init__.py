"""Knotwork's scripting verbs: edit a design by object name, as the editor's commands do.

The same module serves the editor's Python console (View › Python Console), where every command
of the editor is echoed as the line of this module that does the same thing; ``knotwork run
SCRIPT.py [DESIGN.json] [-o OUT.json]``; and any program of one's own::

    import knotwork

    knotwork.open("seven-point-cubic.json")
    knotwork.insert_knot("seed cubic", 0.3, multiplicity=1)
    knotwork.move_points("seed cubic", [3], (0.5, 0, 0))
    knotwork.save("edited.json")

Objects are named by their name (or their position, 0 = first). Every verb is one undo step and
raises a :class:`~core.errors.SplineError` naming the field and the rule when it refuses, having
changed nothing. The geometry underneath is :mod:`core` (``knotwork.curve(name)`` is a
:class:`core.BSplineCurve`). See ``docs/console.md``.
"""
from .building import (
                    add_curve,
                    add_object,
                    add_point,
                    add_surface,
                    approximate,
                    interpolate,
)
from .curve_ops import blend, extend, join, match, offset
from .edits import (
                    ToleranceExceededError,
                    append_points,
                    bezier_form,
                    delete,
                    delete_points,
                    duplicate,
                    elevate_degree,
                    explode,
                    hide,
                    insert_knot,
                    move_points,
                    rebuild,
                    reduce_degree,
                    remove_knot,
                    rename,
                    replace_object,
                    reverse,
                    set_display,
                    set_points,
                    set_weight,
                    show,
                    split,
)
from .files import (
                    curve,
                    data,
                    design,
                    export,
                    get,
                    mark,
                    names,
                    new,
                    open,
                    redo,
                    save,
                    set_tolerance,
                    step,
                    surface,
                    undo,
)
from .from_curves import coons, extrude, loft, loft_guided, network, revolve, ruled, sweep
from .objects import DirectionError, ObjectNameError
from .script import ScriptError
from .session import HistoryError, MemorySession, current, use

__all__ = [
    "add_curve", "add_object", "add_point", "add_surface", "approximate", "interpolate",
    "coons", "extrude", "loft", "loft_guided", "network", "revolve", "ruled", "sweep",
    "blend", "extend", "join", "match", "offset",
    "append_points", "bezier_form", "delete", "delete_points", "duplicate", "elevate_degree", "explode", "hide",
    "insert_knot", "move_points",
    "rebuild", "reduce_degree", "remove_knot", "rename", "replace_object", "reverse", "set_display", "set_points",
    "set_weight",
    "show", "split",
    "curve", "data", "design", "export", "get", "mark", "names", "new", "open", "redo", "save", "set_tolerance", "step",
    "surface", "undo",
    "DirectionError", "HistoryError", "ObjectNameError", "ScriptError", "ToleranceExceededError",
    "MemorySession", "current", "use",
]
