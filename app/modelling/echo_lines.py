"""The ``knotwork`` line of a modelling command, as the console's echo shows it: the verb a person
would write with the dialog's options as its arguments (``knotwork.loft(["a", "b"], name="Loft")``),
carried by the command it pushes (``command.python``). The echo keeps the line only when running
it gives the same design byte for byte (:func:`knotwork.echo.step_lines`), else the exact form.

:mod:`knotwork` is imported here on the first accepted command, not at the editor's start."""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np

from app.model.document import Document
from core.construct.boundary import box_size, nearest_ends
from core.geometry.curve import BSplineCurve


def refs(doc: Document, ids: Sequence[int]) -> list[Any]:
    """How a line names the objects ``ids``: their names (positions where a name is shared)."""
    from knotwork.objects import ref_of

    design, order = doc.design(), doc.ids()
    return [ref_of(design, order.index(i)) for i in ids]


def _vector(value: Any) -> tuple[float, ...]:
    return tuple(float(x) for x in np.asarray(value, float).reshape(-1))


def _end(values: dict[str, Any], which: str) -> Any:
    choice = values[which]
    if choice == "direction":
        return _vector(values[f"{which}_direction"])
    return None if choice == "free" else choice


def surface_line(key: str, names: list[Any], curves: Sequence[BSplineCurve], values: dict[str, Any], name: str,
                 hide: bool) -> str | None:
    """The verb of Surface › From Curves › ``key`` with the dialog's ``values``; None if none."""
    from knotwork.lines import call

    tail: dict[str, Any] = {"name": name, "hide_sources": hide or None}
    if key == "extrude":
        return call("extrude", names[0], _vector(values["vector"]), **tail)
    if key == "ruled":
        return call("ruled", names[0], names[1], **tail)
    if key == "loft":
        return call("loft", names, degree=None if values["degree"] == 3 else int(values["degree"]),
                    name=name, parameterization=None if values["parameterization"] == "chord_length"
                    else values["parameterization"], closed=bool(values["closed"]) or None,
                    start=_end(values, "start"), end=_end(values, "end"),
                    magnitude=None if values["magnitude"] == 1.0 else float(values["magnitude"]),
                    hide_sources=hide or None)
    if key == "loft_guided":
        k = int(values["sections"])
        return call("loft_guided", names[:k], names[k:], **tail)
    if key == "revolve":
        return call("revolve", names[0], _vector(values["axis_point"]), _vector(values["axis_direction"]),
                    float(values["angle"]), **tail)
    if key == "sweep":
        tolerance = float(values["tolerance"])
        return call("sweep", names[0], names[1], frame=None if values["frame"] == "rotation_minimizing"
                    else values["frame"], tolerance=None if tolerance == 1e-4 * box_size(curves) else tolerance,
                    **tail)
    if key == "coons":
        return call("coons", names, **tail)
    if key == "gordon":
        k = int(values["u_count"])
        return call("network", names[:k], names[k:], **tail)
    return None


def curve_line(key: str, names: list[Any], curves: Sequence[BSplineCurve], values: dict[str, Any],
               name: str) -> str | None:
    """The verb of Curve › ``key`` (Extend, Offset, Blend, Match) with the dialog's ``values``."""
    from knotwork.lines import call

    if key == "extend":
        return call("extend", names[0], float(values["length"]), end=None if values["end"] == "end" else values["end"],
                    kind=None if values["kind"] == "smooth" else values["kind"])
    if key == "offset":
        tolerance = float(values["tolerance"])
        return call("offset", names[0], float(values["distance"]), _vector(values["normal"]),
                    tolerance=None if tolerance == 1e-5 * box_size(curves[:1]) else tolerance, name=name)
    if key in ("blend", "match"):
        near = nearest_ends(curves[0], curves[1])
        ends = {"end_a": None if values["end_a"] == near[0] else values["end_a"],
                "end_b": None if values["end_b"] == near[1] else values["end_b"],
                "continuity": None if values["continuity"] == "G2" else values["continuity"]}
        if key == "match":
            return call("match", names[0], names[1], **ends)
        return call("blend", names[0], names[1], **ends,
                    bulge=None if values["bulge"] == 1.0 else float(values["bulge"]), name=name)
    return None


def join_line(names: list[Any], name: str) -> str:
    """The verb of Curve › Join (its tolerance is the verb's default)."""
    from knotwork.lines import call

    return call("join", names, name=name)
