"""The Python line of an editor step: what the console's log shows for each change of the
design (a menu command, a drag, a panel edit), and what a macro records.

A step is known by the document before and after it (snapshots: ``(id, object)`` pairs in
design order) and by the lines its commands carried (the console's own verbs and the modelling
commands carry theirs). The line is, by preference, (1) the commands' own lines, (2) a verb
read off the change (a move of points by one offset, a weight, a display toggle, a rename, an
inserted knot, a raised degree, a split, a reversal…; an added object as a copy of one in the
design, else ``add_curve`` / ``add_surface`` / ``add_point`` with its data: :mod:`.echo_added`),
(3) the exact form (``replace_object`` / ``add_object`` with the object's design-file data).
Every candidate is *run* on the design before the step and kept only when it gives the design
after it byte for byte (the objects' JSON compared as text), so replaying a log on the design
it started from always gives the same design.
"""
from __future__ import annotations

import json
from typing import Any, Callable, Sequence

import numpy as np

from core.design.io import object_to_dict
from core.design.model import Design, DesignObject, moved_keys, same_structure

from .echo_added import added_lines
from .lines import call, literal
from .objects import direction_of, ref_of
from .session import MemorySession, use

#: the document as the echo sees it: (id, object) in design order
Snapshot = tuple[tuple[int, DesignObject], ...]


def design_of(snapshot: Snapshot) -> Design:
    return Design(tuple(obj for _, obj in snapshot))


def text_of(design: Design) -> str:
    """The objects as JSON text: equal text, equal design file (floats by repr, -0.0 kept)."""
    return json.dumps([object_to_dict(o) for o in design.objects])


def replay(design: Design, lines: Sequence[str], tolerance: float = float("inf")) -> Design:
    """The design after running ``lines`` on ``design`` (raises what they raise)."""
    import knotwork

    session = MemorySession(design, tolerance)
    with use(session):
        exec(compile("\n".join(lines) + "\n", "<echo>", "exec"), {"knotwork": knotwork})
    return session.design()


def replays(before: Design, after_text: str, lines: Sequence[str], tolerance: float) -> bool:
    try:
        return text_of(replay(before, lines, tolerance)) == after_text
    except Exception:                        # a candidate that fails is simply not the line
        return False


def step_lines(before: Snapshot, after: Snapshot, hints: Sequence[str] = (), text: str = "",
               tolerance: float = float("inf")) -> list[str]:
    """The Python lines that take ``before`` to ``after`` (one undo step: several lines are
    wrapped in ``with knotwork.step(text):``). Empty when nothing changed."""
    start, goal = design_of(before), text_of(design_of(after))
    if text_of(start) == goal:
        return []
    candidates: list[list[str]] = []
    if hints and all(hints):
        candidates.append(_wrapped(list(hints), text))
    candidates.append(_wrapped(inferred(before, after, tolerance), text))
    for lines in candidates:
        if lines and replays(start, goal, lines, tolerance):
            return lines
    return _wrapped(exact(before, after), text)


def _wrapped(lines: list[str], text: str) -> list[str]:
    if len(lines) <= 1:
        return lines
    return [f"with knotwork.step({literal(text or 'Step')}):"] + ["    " + line for line in lines]


def _diff(before: Snapshot, after: Snapshot) -> tuple[list[int], list[int], list[int]]:
    old, new = dict(before), dict(after)
    removed = [i for i, _ in before if i not in new]
    added = [i for i, _ in after if i not in old]
    changed = [i for i, obj in after if i in old and old[i] is not obj and old[i] != obj]
    return removed, changed, added


def exact(before: Snapshot, after: Snapshot) -> list[str]:
    """The change as exact data: deletions, replacements, additions at their places."""
    removed, changed, added = _diff(before, after)
    design = design_of(before)
    ids = [i for i, _ in before]
    lines = [call("delete", ref_of(design, ids.index(i))) for i in removed]
    kept = [(i, obj) for i, obj in before if i not in removed]
    design, ids = Design(tuple(o for _, o in kept)), [i for i, _ in kept]
    objects = dict(after)
    lines += [call("replace_object", ref_of(design, ids.index(i)), object_to_dict(objects[i])) for i in changed]
    order = [i for i, _ in after]
    lines += [call("add_object", object_to_dict(objects[i]), index=order.index(i)) for i in added]
    return lines


def inferred(before: Snapshot, after: Snapshot, tolerance: float) -> list[str]:
    """Verbs read off the change, each checked on its own object; [] when none is found."""
    removed, changed, added = _diff(before, after)
    design, old, new = design_of(before), dict(before), dict(after)
    ids = [i for i, _ in before]
    if len(changed) == 1 and len(added) == 1 and not removed:
        line = _split(design, ids.index(changed[0]), new[changed[0]], new[added[0]], tolerance)
        if line:
            return [line]
    if len(removed) == 1 and added and not changed:
        line = call("explode", ref_of(design, ids.index(removed[0])))
        if replays(design, text_of(design_of(after)), [line], tolerance):
            return [line]
    if added and not removed and not changed:             # Add, Paste, Duplicate: copies and new objects
        order = [i for i, _ in after]
        placed = sorted(((order.index(i), new[i]) for i in added), key=lambda p: p[0])
        return added_lines(design, placed, lambda d, lines: replay(d, lines, tolerance))
    if removed or added:
        return []
    lines = []
    for i in changed:
        found = change_lines(design, ids.index(i), old[i], new[i], tolerance)
        if not found:
            return []
        lines += found
    return lines


def _split(design: Design, index: int, first: DesignObject, second: DesignObject, tolerance: float) -> str:
    obj = design.objects[index]
    for axis in range(len(obj.directions)):
        value = float(first.directions[axis].domain[1])
        line = call("split", ref_of(design, index), value, direction=direction_of(obj, axis))
        objects = list(design.objects)
        objects[index:index + 1] = [first, second]
        if replays(design, text_of(Design(tuple(objects))), [line], tolerance):
            return line
    return ""


def change_lines(design: Design, index: int, old: DesignObject, new: DesignObject, tolerance: float) -> list[str]:
    """Lines for one object's change, the first candidate that gives ``new`` exactly."""
    goal = text_of(Design((new,)))
    ref = ref_of(design, index)
    for make in _CANDIDATES:
        for lines in make(ref, old, new, tolerance):
            try:
                result = replay(design, lines, tolerance)
            except Exception:               # a candidate that fails is simply not the line
                continue
            if len(result.objects) == len(design.objects) and text_of(Design((result.objects[index],))) == goal:
                return lines
    return []


def _renamed(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    if old.name != new.name:
        return [[call("rename", ref, new.name)]]
    return []


def _display(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    if old.display == new.display or old.geometry != new.geometry or old.name != new.name:
        return []
    a, b = vars(old.display), vars(new.display)
    changes = {k: v for k, v in b.items() if a[k] != v}
    return [[call("set_display", ref, **changes)]] if changes else []


def _points(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    if old.name != new.name or old.display != new.display:
        return []
    keys = moved_keys(old, new)
    if not keys:
        return []
    flat = [old.flat_of(k) for k in keys]
    keys_out = [list(k) if isinstance(k, tuple) else k for k in keys]
    same_weights = np.array_equal(old.flat_weights(), new.flat_weights())
    moved = not np.array_equal(old.points3d()[flat], new.points3d()[flat])
    out: list[list[str]] = []
    if same_weights and moved:
        shift = new.points3d()[flat] - old.points3d()[flat]
        if np.all(shift == shift[0]):
            out.append([call("move_points", ref, keys_out, tuple(shift[0].tolist()))])
        out.append([call("set_points", ref, keys_out, new.points3d()[flat])])
    elif not moved:
        w = new.flat_weights()[flat]
        out.append([call("set_weight", ref, keys_out, float(w[0]) if np.all(w == w[0]) else w)])
    return out


def _structure(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    """Knot insertion or removal, degree elevation or reduction, reversal, Bézier form."""
    if old.name != new.name or same_structure(old, new) and old.geometry == new.geometry:
        return []
    out: list[list[str]] = []
    for axis, (a, b) in enumerate(zip(old.directions, new.directions)):
        d = direction_of(old, axis)
        if b.degree > a.degree:
            out.append([call("elevate_degree", ref, times=b.degree - a.degree if b.degree - a.degree > 1 else None,
                              direction=d)])
        elif b.degree == a.degree - 1:
            out.append([call("reduce_degree", ref, direction=d, tolerance=tolerance)])
        elif b.knots.size > a.knots.size:
            extra = _multiset_difference(b.knots, a.knots)
            if extra is not None and len(set(extra)) == 1:
                out.append([call("insert_knot", ref, extra[0], multiplicity=len(extra) if len(extra) > 1 else None,
                                  direction=d)])
            out.append([call("bezier_form", ref, direction=d)])
        elif b.knots.size == a.knots.size - 1:
            gone = _multiset_difference(a.knots, b.knots)
            if gone is not None and len(gone) == 1:
                out.append([call("remove_knot", ref, gone[0], direction=d, tolerance=tolerance)])
    return out


def _reversed(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    """A reversal keeps the counts (and, on uniform knots, the whole structure)."""
    if old.name != new.name or old.geometry == new.geometry:
        return []
    return [[call("reverse", ref, direction=direction_of(old, axis))] for axis, (a, b)
            in enumerate(zip(old.directions, new.directions)) if a.degree == b.degree and a.knots.size == b.knots.size]


def _appended(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    """Control points added after a curve's last one (Edit › Paste of x y z lines)."""
    if old.name != new.name or old.display != new.display or len(old.directions) != 1 or len(new.directions) != 1:
        return []
    a, b = old.points3d(), new.points3d()
    if len(b) <= len(a) or not np.array_equal(a, b[:len(a)]):
        return []
    return [[call("append_points", ref, b[len(a):])]]


def _deleted(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    """Control points deleted from a curve: the old points the new ones skip, in order."""
    if old.name != new.name or old.display != new.display or len(old.directions) != 1 or len(new.directions) != 1:
        return []
    a, b = old.points3d(), new.points3d()
    if len(b) >= len(a):
        return []
    gone, k = [], 0
    for i, point in enumerate(a):
        if k < len(b) and np.array_equal(point, b[k]):
            k += 1
        else:
            gone.append(i)
    return [[call("delete_points", ref, gone)]] if k == len(b) else []


def _written_knots(ref: Any, old: DesignObject, new: DesignObject, tolerance: float) -> list[list[str]]:
    """The same degrees and knot counts, the knots now written out (no longer generated) and the
    points at most rounded: the Bézier form of a direction that already was one."""
    if old.name != new.name or old.display != new.display or not old.directions:
        return []
    if any(a.degree != b.degree or a.knots.size != b.knots.size for a, b in zip(old.directions, new.directions)):
        return []
    return [[call("bezier_form", ref, direction=direction_of(old, axis))] for axis in range(len(old.directions))]


def _multiset_difference(more: np.ndarray, fewer: np.ndarray) -> list[float] | None:
    """The values of ``more`` beyond those of ``fewer`` (both sorted), or None if ``fewer``
    is not contained in ``more``."""
    left = list(map(float, more))
    for value in map(float, fewer):
        if value not in left:
            return None
        left.remove(value)
    return left


_CANDIDATES: tuple[Callable[[Any, DesignObject, DesignObject, float], list[list[str]]], ...] = (
    _renamed, _display, _reversed, _points, _structure, _appended, _deleted, _written_knots)
