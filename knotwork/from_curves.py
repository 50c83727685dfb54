"""Verbs that make a surface from curves: the editor's Surface › From Curves (Extrude, Ruled,
Loft, Loft with Guides, Revolve, Sweep, Coons Patch, Network), each one undo step, each computed
with the same :mod:`core.construct` call and the same options as its dialog, so the line the
editor echoes for an accepted dialog replays to the same surface, bit for bit.

Curves are named (or given by position); the new surface is named after the construction
("Loft", "Loft 2", …) unless ``name`` is given, and the name is returned. ``hide_sources=True``
also hides the source curves in the same undo step (the dialog's "Hide the source curves")."""
from __future__ import annotations

from typing import Any, Sequence

import numpy as np
from numpy.typing import ArrayLike

from core import BSplineCurve, BSplineSurface
from core import coons as _coons
from core import extrude as _extrude
from core import gordon as _gordon
from core import loft as _loft
from core import revolve as _revolve
from core import ruled as _ruled
from core import sweep as _sweep
from core.construct.boundary import arrange_boundary, box_size
from core.construct.loft_guides import loft_guided as _loft_guided
from core.construct.loft_tangent import surface_under
from core.design.model import SurfaceObject, with_display
from core.errors import SplineError

from .lines import call
from .objects import ObjectRef, checked_name, find, ref_of, unique_name
from .session import current


def source_curves(refs: Sequence[ObjectRef], field: str = "curves") -> tuple[list[BSplineCurve], list[ObjectRef],
                                                                             list[int]]:
    """The curves ``refs`` name: their geometry, how a line names them, their positions."""
    s = current()
    if isinstance(refs, (str, int)):
        raise SplineError(f"{field}: must be a list of curves (names or positions), got {refs!r}")
    curves, names, indices = [], [], []
    for ref in refs:
        index, obj = find(s, ref)
        if len(obj.directions) != 1:
            raise SplineError(f"{field}: {obj.name} is a {obj.kind}, not a curve")
        curves.append(obj.geometry)
        names.append(ref_of(s.design(), index))
        indices.append(index)
    return curves, names, indices


def new_name(name: str | None, base: str) -> str:
    design = current().design()
    return unique_name(design, base) if name is None else checked_name(design, name)


def _add_surface(surface: BSplineSurface, name: str, family: str, indices: Sequence[int], hide: bool,
                 line: str) -> str:
    """Add the surface (after hiding the sources, when asked) as one undo step."""
    s = current()
    design = s.design()
    text = f"{family} of {', '.join(design.objects[i].name for i in indices)}"
    obj = SurfaceObject(name, surface)
    if not hide:
        s.insert(obj, None, text, line)
        return name
    with s.step(text):
        for index in dict.fromkeys(indices):
            source = s.design().objects[index]
            s.replace(index, with_display(source, visible=False), f"Hide {source.name}", "")
        s.insert(obj, None, text, line)
    return name


def _vector(value: ArrayLike, field: str) -> tuple[float, float, float]:
    vector = np.asarray(value, float).reshape(-1)
    if vector.shape != (3,) or not np.all(np.isfinite(vector)):
        raise SplineError(f"{field}: must be three finite numbers (x, y, z), got {value!r}")
    return (float(vector[0]), float(vector[1]), float(vector[2]))


def extrude(curve: ObjectRef, vector: ArrayLike, *, name: str | None = None, hide_sources: bool = False) -> str:
    """The curve moved along ``vector`` (x, y, z): an exact surface of degree 1 across.

    >>> knotwork.extrude("profile", (0.0, 0.0, 2.0), name="wall")
    """
    (geometry,), refs, indices = source_curves([curve])
    shift = _vector(vector, "vector")
    name = new_name(name, "Extrusion")
    return _add_surface(_extrude(geometry, shift), name, "Extrusion", indices, hide_sources,
                        call("extrude", refs[0], shift, name=name, hide_sources=hide_sources or None))


def ruled(first: ObjectRef, second: ObjectRef, *, name: str | None = None, hide_sources: bool = False) -> str:
    """Straight lines between two curves (P&T 10.2)."""
    (a, b), refs, indices = source_curves([first, second])
    name = new_name(name, "Ruled")
    return _add_surface(_ruled(a, b), name, "Ruled", indices, hide_sources,
                        call("ruled", *refs, name=name, hide_sources=hide_sources or None))


def _loft_end(value: Any, section: BSplineCurve, which: str) -> Any:
    """A loft end as the core takes it: None (free), "normal", a direction, or — for "tangent" —
    the surface of the design the section lies on (as the dialog's "tangent" finds it)."""
    if isinstance(value, str) and value == "tangent":
        surfaces = [o.geometry for o in current().design().objects if len(o.directions) == 2]
        return surface_under(section, surfaces, which)
    if value is None or isinstance(value, str):
        return value
    return _vector(value, which)


def loft(curves: Sequence[ObjectRef], degree: int = 3, *, name: str | None = None,
         parameterization: str = "chord_length", closed: bool = False, start: Any = None, end: Any = None,
         magnitude: float = 1.0, hide_sources: bool = False) -> str:
    """A skinned surface through the curves, in order (P&T 10.3, Surface › From Curves › Loft).

    ``start`` / ``end``: None (free), ``"normal"`` (normal to the planar section), a direction
    (x, y, z), or ``"tangent"`` (tangent to the design's surface the section lies on);
    ``magnitude`` scales those end tangents.

    >>> knotwork.loft(["rib 1", "rib 2", "rib 3"], degree=2, name="hull")
    """
    geometries, refs, indices = source_curves(curves)
    first, last = _loft_end(start, geometries[0], "start"), _loft_end(end, geometries[-1], "end")
    surface = _loft(geometries, degree, parameterization, closed, start=first, end=last, magnitude=magnitude)
    name = new_name(name, "Loft")
    shown = {k: (v if v is None or isinstance(v, str) else _vector(v, k)) for k, v in (("start", start), ("end", end))}
    line = call("loft", refs, degree=int(degree) if degree != 3 else None, name=name,
                parameterization=None if parameterization == "chord_length" else parameterization,
                closed=closed or None, **shown, magnitude=float(magnitude) if magnitude != 1.0 else None,
                hide_sources=hide_sources or None)
    return _add_surface(surface, name, "Loft", indices, hide_sources, line)


def loft_guided(sections: Sequence[ObjectRef], guides: Sequence[ObjectRef], *, name: str | None = None,
                hide_sources: bool = False) -> str:
    """A loft through ``sections`` that also follows ``guides`` running across them (a Gordon
    surface of the network, P&T 10.5; Surface › From Curves › Loft with Guides)."""
    a, section_refs, first = source_curves(sections, "sections")
    b, guide_refs, second = source_curves(guides, "guides")
    if len(a) < 2 or not b:
        raise SplineError(f"sections: a guided loft takes at least 2 sections and 1 guide, got {len(a)} and {len(b)}")
    surface, _ = _loft_guided(a, b)
    name = new_name(name, "Guided loft")
    return _add_surface(surface, name, "Guided loft", first + second, hide_sources,
                        call("loft_guided", section_refs, guide_refs, name=name, hide_sources=hide_sources or None))


def revolve(curve: ObjectRef, axis_point: ArrayLike = (0.0, 0.0, 0.0), axis_direction: ArrayLike = (0.0, 0.0, 1.0),
            angle: float = 360.0, *, name: str | None = None, hide_sources: bool = False) -> str:
    """The curve turned by ``angle`` degrees (either sign, up to a full turn) about the axis
    through ``axis_point`` along ``axis_direction``: exact rational arcs (A8.1)."""
    (geometry,), refs, indices = source_curves([curve])
    point, direction = _vector(axis_point, "axis_point"), _vector(axis_direction, "axis_direction")
    surface = _revolve(geometry, point, direction, np.radians(float(angle)))
    name = new_name(name, "Revolution")
    return _add_surface(surface, name, "Revolution", indices, hide_sources,
                        call("revolve", refs[0], point, direction, float(angle), name=name,
                             hide_sources=hide_sources or None))


def sweep(profile: ObjectRef, rail: ObjectRef, frame: str = "rotation_minimizing", tolerance: float | None = None,
          *, name: str | None = None, hide_sources: bool = False) -> tuple[str, float]:
    """The ``profile`` swept along the ``rail`` (P&T 10.4), turning by ``frame``; within
    ``tolerance`` of the exact sweep (default 1e-4 of the curves' size, as the dialog). Returns
    the name and the largest deviation found (a sampled estimate)."""
    (a, b), refs, indices = source_curves([profile, rail])
    limit = 1e-4 * box_size([a, b]) if tolerance is None else float(tolerance)
    if not limit > 0:
        raise SplineError(f"tolerance: must be > 0, got {tolerance!r}")
    surface, error = _sweep(a, b, frame, limit)
    name = new_name(name, "Sweep")
    default = 1e-4 * box_size([a, b])
    line = call("sweep", *refs, frame=None if frame == "rotation_minimizing" else frame,
                tolerance=None if limit == default else limit, name=name,
                hide_sources=hide_sources or None)
    return _add_surface(surface, name, "Sweep", indices, hide_sources, line), float(error)


def coons(curves: Sequence[ObjectRef], *, name: str | None = None, hide_sources: bool = False) -> str:
    """A bilinearly blended Coons patch bounded by four curves, given in any order and
    direction (P&T 10.5)."""
    geometries, refs, indices = source_curves(curves)
    if len(geometries) != 4:
        raise SplineError(f"curves: a Coons patch takes 4 curves, got {len(geometries)}")
    name = new_name(name, "Coons patch")
    return _add_surface(_coons(*arrange_boundary(geometries)), name, "Coons patch", indices, hide_sources,
                        call("coons", refs, name=name, hide_sources=hide_sources or None))


def network(u_curves: Sequence[ObjectRef], v_curves: Sequence[ObjectRef], *, name: str | None = None,
            hide_sources: bool = False) -> str:
    """A Gordon surface through a network: ``u_curves`` crossed by ``v_curves`` (at least two
    of each, P&T 10.5; Surface › From Curves › Network)."""
    a, u_refs, first = source_curves(u_curves, "u_curves")
    b, v_refs, second = source_curves(v_curves, "v_curves")
    if len(a) < 2 or len(b) < 2:
        raise SplineError(f"u_curves: a network takes at least two curves each way, got {len(a)} and {len(b)}")
    name = new_name(name, "Network")
    return _add_surface(_gordon(a, b), name, "Network", first + second, hide_sources,
                        call("network", u_refs, v_refs, name=name, hide_sources=hide_sources or None))
