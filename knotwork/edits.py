"""Verbs that change one object, by name: the editor's Curve and Surface menus, the point drags,
the weight and display fields. Each is one undo step, computes its result with the same
:mod:`core.ops` routine as the editor's command, and changes nothing when it refuses (a
:class:`~core.errors.SplineError` naming the field and the rule)."""
from __future__ import annotations

from dataclasses import replace
from typing import Any, Sequence, cast

import numpy as np
from numpy.typing import ArrayLike

from core import bezier_form as _bezier_form
from core import elevate_degree as _elevate
from core import insert_knot as _insert_knot
from core import reduce_degree as _reduce
from core import remove_knot as _remove_knot
from core import reverse as _reverse
from core import split as _split
from core.design.io import object_from_dict
from core.design.model import DesignObject, following_colour, with_display
from core.errors import SplineError

from .lines import call
from .objects import ObjectRef, axis_of, checked_name, direction_of, find, in_direction, ref_of, unique_name
from .session import current


class ToleranceExceededError(SplineError):
    """An approximating edit (knot removal, degree reduction) would move the shape more than
    the tolerance allows."""


def _geometry(obj: DesignObject) -> Any:
    """The object's curve or surface: the operations of core.ops take either, along an axis."""
    return obj.geometry


def _apply(ref: ObjectRef, new: DesignObject, text: str, verb: str, *args: Any, **kwargs: Any) -> None:
    s = current()
    index, _ = find(s, ref)
    s.replace(index, new, text, call(verb, ref_of(s.design(), index), *args, **kwargs))


def _keys(obj: DesignObject, points: Any) -> list[Any]:
    """Point keys as the object takes them: an index (curves; 0 for a point object's one point),
    an (i, j) pair (surfaces), or a list."""
    if len(obj.directions) <= 1:
        keys = [points] if isinstance(points, (int, np.integer)) else list(points)
        keys = [int(k) if isinstance(k, (int, np.integer)) and not isinstance(k, bool) else k for k in keys]
    else:
        items = list(points)
        single = len(items) == 2 and all(isinstance(k, (int, np.integer)) for k in items)
        keys = [tuple(int(v) for v in k) for k in ([items] if single else items)]
    for key in keys:
        obj.flat_of(key)                                    # a clear PointKeyError for a missing one
    return keys


def insert_knot(obj: ObjectRef, value: float, multiplicity: int = 1, direction: str | None = None) -> None:
    """Insert the knot ``value`` ``multiplicity`` times (Boehm, A5.1): the shape is kept.

    >>> knotwork.insert_knot("seed cubic", 0.3, multiplicity=1)
    """
    _, o = find(current(), obj)
    axis = axis_of(o, direction)
    new = o.with_geometry(_insert_knot(_geometry(o), value, times=multiplicity, axis=axis))
    label = f" x{multiplicity}" if multiplicity > 1 else ""
    _apply(obj, new, f"Insert knot {value:.6g}{label}{in_direction(o, axis)}", "insert_knot", float(value),
           multiplicity=int(multiplicity), direction=direction_of(o, axis))


def remove_knot(obj: ObjectRef, value: float, direction: str | None = None, tolerance: float | None = None) -> float:
    """Remove the knot ``value`` once (A5.8); returns how far the shape moved. Refused when that
    is more than ``tolerance`` (default: the session's, as Curve › Set Tolerance… sets it)."""
    s = current()
    _, o = find(s, obj)
    axis = axis_of(o, direction)
    result, deviation = _remove_knot(_geometry(o), value, tolerance=None, axis=axis)
    limit = s.tolerance if tolerance is None else float(tolerance)
    if deviation > limit:
        raise ToleranceExceededError(f"tolerance: removing knot {value:.6g} moves the shape by {deviation:.3g}, "
                                     f"more than {limit:.3g}")
    _apply(obj, o.with_geometry(result), f"Remove knot {value:.6g}{in_direction(o, axis)} (deviation {deviation:.3g})",
           "remove_knot", float(value), direction=direction_of(o, axis), tolerance=tolerance)
    return float(deviation)


def elevate_degree(obj: ObjectRef, times: int = 1, direction: str | None = None) -> None:
    """Raise the degree by ``times`` (A5.9): the shape is kept."""
    _, o = find(current(), obj)
    axis = axis_of(o, direction)
    new = o.with_geometry(_elevate(_geometry(o), times=times, axis=axis))
    _apply(obj, new, f"Elevate degree{in_direction(o, axis)} to {new.directions[axis].degree}", "elevate_degree",
           times=int(times) if times != 1 else None, direction=direction_of(o, axis))


def reduce_degree(obj: ObjectRef, direction: str | None = None, tolerance: float | None = None) -> float:
    """Lower the degree by one (best fit); returns the deviation, refused above ``tolerance``."""
    s = current()
    _, o = find(s, obj)
    axis = axis_of(o, direction)
    result, deviation = _reduce(_geometry(o), axis=axis)
    limit = s.tolerance if tolerance is None else float(tolerance)
    if deviation > limit:
        raise ToleranceExceededError(f"tolerance: reducing the degree moves the shape by {deviation:.3g}, "
                                     f"more than {limit:.3g}")
    degree = o.directions[axis].degree - 1
    text = f"Reduce degree{in_direction(o, axis)} to {degree} (deviation {deviation:.3g})"
    _apply(obj, o.with_geometry(result), text, "reduce_degree", direction=direction_of(o, axis), tolerance=tolerance)
    return float(deviation)


def bezier_form(obj: ObjectRef, direction: str | None = None) -> None:
    """Every knot to multiplicity p (A5.6): the points become each span's Bézier points."""
    _, o = find(current(), obj)
    axis = axis_of(o, direction)
    new = o.with_geometry(_bezier_form(_geometry(o), axis=axis))
    _apply(obj, new, f"Bézier form{in_direction(o, axis)}", "bezier_form", direction=direction_of(o, axis))


def reverse(obj: ObjectRef, direction: str | None = None) -> None:
    """Traverse the other way (the shape is kept)."""
    _, o = find(current(), obj)
    axis = axis_of(o, direction)
    _apply(obj, o.with_geometry(_reverse(_geometry(o), axis=axis)), f"Reverse{in_direction(o, axis)}", "reverse",
           direction=direction_of(o, axis))


def split(obj: ObjectRef, value: float, direction: str | None = None) -> str:
    """Cut into two objects at ``value``; the second is placed after the first under a new name,
    which is returned."""
    s = current()
    index, o = find(s, obj)
    axis = axis_of(o, direction)
    first, second = _split(_geometry(o), value, axis=axis)
    name = unique_name(s.design(), o.name)
    text = f"Split {o.name}{in_direction(o, axis)} at {value:.6g}"
    line = call("split", ref_of(s.design(), index), float(value), direction=direction_of(o, axis))
    with s.step(text):
        s.replace(index, o.with_geometry(first), text, line)
        # the second half in the palette colour after the first's, as the editor's Split does
        half = with_display(o.with_geometry(second), color=following_colour(o.display.color))
        s.insert(replace(half, name=name), index + 1, text, "")
    return name


def move_points(obj: ObjectRef, points: Any, offset: ArrayLike) -> None:
    """Move control points by ``offset`` (x, y, z; z is dropped on a 2-D curve).

    >>> knotwork.move_points("seed cubic", [3], (0.5, 0, 0))
    """
    _, o = find(current(), obj)
    keys = _keys(o, points)
    shift = np.asarray(offset, float).reshape(-1)
    if shift.shape != (3,) or not np.all(np.isfinite(shift)):
        raise SplineError(f"offset: must be three finite numbers (x, y, z), got {offset!r}")
    xyz = o.points3d()[[o.flat_of(k) for k in keys]] + shift
    text = f"Move {o.describe(keys[0])}" if len(keys) == 1 else f"Move {len(keys)} points"
    _apply(obj, o.with_points(keys, xyz), text, "move_points", keys, tuple(shift.tolist()))


def set_points(obj: ObjectRef, points: Any, xyz: ArrayLike) -> None:
    """Place control points at the rows of ``xyz`` (one (x, y, z) per point)."""
    _, o = find(current(), obj)
    keys = _keys(o, points)
    rows = np.asarray(xyz, float).reshape(len(keys), -1)
    if rows.shape[1] != 3 or not np.all(np.isfinite(rows)):
        raise SplineError(f"xyz: must be one finite (x, y, z) per point ({len(keys)}), got {np.shape(xyz)}")
    text = f"Move {o.describe(keys[0])}" if len(keys) == 1 else f"Move {len(keys)} points"
    _apply(obj, o.with_points(keys, rows), text, "set_points", keys, rows.tolist())


def append_points(obj: ObjectRef, xyz: ArrayLike) -> None:
    """Add control points after the curve's last one, one per row of ``xyz`` (x, y, z; z must
    be 0 on a planar x y curve), as Edit › Paste does with x y z lines.

    >>> knotwork.append_points("seed cubic", [(4.5, 1, 0), (5.5, -0.25, 0)])
    """
    from core.edit.curve_edits import insert_point

    _, o = find(current(), obj)
    if len(o.directions) != 1:
        raise SplineError(f"object: {o.name} is a {o.kind}; points are appended to curves only")
    rows = np.asarray(xyz, float)
    if rows.ndim != 2 or rows.shape[1] != 3 or not rows.size or not np.all(np.isfinite(rows)):
        raise SplineError(f"xyz: must be one or more finite (x, y, z) rows, got shape {np.shape(xyz)}")
    curve = _geometry(o)
    if curve.dimension == 2 and np.any(rows[:, 2] != 0):
        raise SplineError(f"xyz: {o.name} is a planar (x y) curve and the points have z values other than 0")
    for point in rows:
        curve = insert_point(curve, curve.control_points.shape[0], point)
    count = len(rows)
    _apply(obj, o.with_geometry(curve), f"Paste {count} point{'s' if count > 1 else ''}", "append_points",
           rows.tolist())


def delete_points(obj: ObjectRef, points: Any) -> None:
    """Delete control points of a curve (Edit › Delete Point, Cut of selected points); the knots
    are kept where they can be. Refused, changing nothing, when the degree needs more points.

    >>> knotwork.delete_points("seed cubic", [2, 4])
    """
    from core.edit.curve_edits import remove_point

    _, o = find(current(), obj)
    if len(o.directions) != 1:
        raise SplineError(f"object: {o.name} is a {o.kind}; points are deleted from curves only (on a surface, "
                          "delete a whole row or column)")
    keys = _keys(o, points)
    if len(set(keys)) != len(keys):
        raise SplineError(f"points: a point is named twice, got {points!r}")
    curve = _geometry(o)
    for index in sorted(keys, reverse=True):
        curve = remove_point(curve, index)
    text = f"Delete point {keys[0]}" if len(keys) == 1 else f"Delete {len(keys)} points"
    _apply(obj, o.with_geometry(curve), text, "delete_points", sorted(keys))


def rebuild(obj: ObjectRef, points: int | tuple[int, int], degree: int | tuple[int, int]) -> float:
    """Remake the object on uniform knots with ``points`` control points of ``degree`` (a
    surface: (u, v) pairs), fitted to its shape (Curve / Surface › Rebuild…); returns the
    largest distance from the original. Closed stays closed.

    >>> knotwork.rebuild("seed cubic", 10, 3)
    """
    from core.ops.rebuild import rebuild_curve, rebuild_surface

    _, o = find(current(), obj)
    if not o.directions:
        raise SplineError(f"object: {o.name} is a point object; only curves and surfaces are rebuilt")
    if len(o.directions) == 2:
        pairs = [tuple(x) if isinstance(x, (tuple, list)) else () for x in (points, degree)]
        counts, degrees = pairs
        if len(counts) != 2 or len(degrees) != 2:
            raise SplineError(f"points, degree: a surface takes (u, v) pairs, got {points!r} and {degree!r}")
        rebuilt = rebuild_surface(_geometry(o), (int(counts[0]), int(counts[1])), (int(degrees[0]), int(degrees[1])))
        shown: tuple[Any, Any] = ((int(counts[0]), int(counts[1])), (int(degrees[0]), int(degrees[1])))
    else:
        rebuilt = rebuild_curve(_geometry(o), points, degree)        # type: ignore[arg-type]
        shown = (points, degree)
    _apply(obj, o.with_geometry(cast(Any, rebuilt.geometry)), f"Rebuild {o.name}", "rebuild", *shown)
    return float(rebuilt.deviation)


def set_weight(obj: ObjectRef, points: Any, weight: float | Sequence[float]) -> None:
    """Set the weight of control points (one value for all, or one per point); weights > 0."""
    _, o = find(current(), obj)
    keys = _keys(o, points)
    values = np.broadcast_to(np.asarray(weight, float), (len(keys),))
    new = o.with_point_weights(keys, values)
    shown: Any = float(values[0]) if np.all(values == values[0]) else values.tolist()
    _apply(obj, new, f"Weight of {o.describe(keys[0])}" if len(keys) == 1 else f"Weight of {len(keys)} points",
           "set_weight", keys, shown)


def set_display(obj: ObjectRef, **changes: Any) -> None:
    """Change display settings (``color="#d62728"``, ``show_hull=True``, ``tube_radius=0.1``…)."""
    _, o = find(current(), obj)
    try:
        new = with_display(o, **changes)
    except TypeError as exc:
        raise SplineError(f"display: {exc}") from None
    _apply(obj, new, f"Display of {o.name}", "set_display", **changes)


def show(obj: ObjectRef) -> None:
    """Show the object (as its tick in the Objects list)."""
    set_display(obj, visible=True)


def hide(obj: ObjectRef) -> None:
    """Hide the object."""
    set_display(obj, visible=False)


def rename(obj: ObjectRef, name: str) -> None:
    """Give the object a new, unique name."""
    s = current()
    _, o = find(s, obj)
    _apply(obj, replace(o, name=checked_name(s.design(), name, keep=o.name)), f"Rename to {name}", "rename", name)


def delete(obj: ObjectRef) -> None:
    """Delete the object."""
    s = current()
    index, o = find(s, obj)
    s.remove(index, f"Delete {o.name}", call("delete", ref_of(s.design(), index)))


def duplicate(obj: ObjectRef, *, name: str | None = None, index: int | None = None) -> str:
    """A copy of the object, named ``name`` (default "<name> copy"), placed at ``index`` in the
    design (default: right after the object; Edit › Paste places its copies last). Returns
    the copy's name.

    >>> knotwork.duplicate("seed cubic", name="seed cubic 2", index=1)
    """
    s = current()
    where, o = find(s, obj)
    design = s.design()
    new = unique_name(design, o.name + " copy") if name is None else checked_name(design, name)
    count = len(design.objects)
    if index is not None and (isinstance(index, bool) or not isinstance(index, int) or not 0 <= index <= count):
        raise SplineError(f"index: must be 0..{count}, got {index!r}")
    s.insert(replace(o, name=new), where + 1 if index is None else index, f"Duplicate {o.name}",
             call("duplicate", ref_of(design, where), name=name, index=index))
    return new


def replace_object(obj: ObjectRef, data: dict[str, Any]) -> None:
    """Replace the object by one given as its design-file form (what ``knotwork.data(obj)``
    returns): the exact line the log writes for an edit no other verb describes."""
    _, o = find(current(), obj)
    try:
        new = object_from_dict(data)
    except (KeyError, TypeError) as exc:
        raise SplineError(f"data: not an object of a design file ({exc})") from None
    _apply(obj, new, f"Edit {o.name}", "replace_object", data)


def explode(obj: ObjectRef) -> list[str]:
    """Replace a curve by its Bézier segments (A5.6), each its own palette colour, named
    "<name> 1", "<name> 2", …; returns their names."""
    from core import to_bezier
    from core.design.model import PALETTE

    s = current()
    index, o = find(s, obj)
    if len(o.directions) != 1:
        raise SplineError(f"object: {o.name} is a {o.kind}; only curves explode into Bézier segments")
    pieces = to_bezier(_geometry(o))
    text = f"Explode {o.name} into {len(pieces)} Bézier segments"
    names: list[str] = []
    with s.step(text):
        s.remove(index, text, call("explode", ref_of(s.design(), index)))
        for k, piece in enumerate(pieces):
            segment = with_display(o.with_geometry(piece), color=PALETTE[(index + k) % len(PALETTE)])
            segment = replace(segment, name=unique_name(s.design(), f"{o.name} {k + 1}"))
            s.insert(segment, index + k, text, "")
            names.append(segment.name)
    return names
