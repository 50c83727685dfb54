"""Lines over surfaces: no z-fighting, and a surface's net in front in 2-D mode.

Depth rules, all through VTK's coincident-topology resolution:

* everywhere, lines and points are pulled forward a little in depth (:func:`resolve_coincident`,
  VTK's polygon-offset mode; ParaView's default): lines lying exactly on a surface's triangles
  no longer lose to them where the two rasterise to the same depth; the ground grid, just under
  its plane, keeps its depth (:func:`keep_depth`);
* in 2-D mode (top view, parallel projection) the actors registered with :func:`keep_in_front`
  (a surface's net, its points, the selection and the hover marker) are drawn over everything, as Rhino draws
  control points and polygons over shaded surfaces: seen from above, the part of a dish's net
  that lies under the surface was hidden by it, in dashes. VTK applies a line or point offset of
  ``u`` units as ``gl_FragDepth = gl_FragCoord.z + 0.000016 u`` (``vtkOpenGLPolyDataMapper``), so
  ``FRONT_UNITS`` moves every fragment to the near plane;
* in 2-D mode a surface is also pushed back by its depth slope (:func:`push_back_in_2d`): its
  isolines run along creases of its mesh, where the faces either side rise toward the eye within
  the line's width, and broke into dashes there. Isolines keep their depth otherwise (the back
  of a closed surface stays hidden).

In 3-D the net keeps its true depth, so a net behind the surface stays behind it, and surfaces
are not pushed back: seen obliquely, the slope term would push a surface lying in the ground
plane behind the grid just under it.
"""
from __future__ import annotations

import weakref
from typing import Any

from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkRenderingCore import vtkMapper

FRONT_UNITS = -66000.0
POLYGON_FACTOR = 2.0
POLYGON_UNITS = 2.0

_roles: "weakref.WeakKeyDictionary[Any, weakref.WeakKeyDictionary[Any, str]]" = weakref.WeakKeyDictionary()
_on: "weakref.WeakKeyDictionary[Any, bool]" = weakref.WeakKeyDictionary()


def resolve_coincident() -> None:
    """Lines and points ahead of the polygons they lie on (a process-wide VTK setting)."""
    vtkMapper.SetResolveCoincidentTopologyToPolygonOffset()


def keep_depth(actor: Any) -> None:
    """Cancel the pull forward that :func:`resolve_coincident` gives every line and point, for
    ``actor`` (the ground grid, just under the plane: it must stay under a surface lying in it)."""
    # VTK's out-parameters (its stubs type them as the floats they become)
    line_factor: Any = reference(0.0)
    line_units: Any = reference(0.0)
    vtkMapper.GetResolveCoincidentTopologyLineOffsetParameters(line_factor, line_units)
    point_units: Any = reference(0.0)
    vtkMapper.GetResolveCoincidentTopologyPointOffsetParameter(point_units)
    mapper = actor.GetMapper()
    mapper.SetRelativeCoincidentTopologyLineOffsetParameters(-float(line_factor), -float(line_units))
    mapper.SetRelativeCoincidentTopologyPointOffsetParameter(-float(point_units))


def _apply(actor: Any, role: str, on: bool) -> None:
    mapper = actor.GetMapper()
    if role == "surface":
        factor, units = (POLYGON_FACTOR, POLYGON_UNITS) if on else (0.0, 0.0)
        mapper.SetRelativeCoincidentTopologyPolygonOffsetParameters(factor, units)
        return
    units = FRONT_UNITS if on else 0.0
    mapper.SetRelativeCoincidentTopologyLineOffsetParameters(0.0, units)
    mapper.SetRelativeCoincidentTopologyPointOffsetParameter(units)


def _register(plotter: Any, actor: Any, role: str) -> None:
    _roles.setdefault(plotter, weakref.WeakKeyDictionary())[actor] = role
    _apply(actor, role, _on.get(plotter, False))


def keep_in_front(plotter: Any, actor: Any) -> None:
    """Draw ``actor`` (lines or points) over everything while ``plotter``'s view is in 2-D mode."""
    _register(plotter, actor, "front")


def push_back_in_2d(plotter: Any, actor: Any) -> None:
    """While ``plotter``'s view is in 2-D mode, push a surface's triangles back in depth by
    ``POLYGON_FACTOR`` times their depth slope (a pixel's worth of depth across them) plus
    ``POLYGON_UNITS``."""
    _register(plotter, actor, "surface")


def set_in_front(plotter: Any, on: bool) -> None:
    """2-D mode on or off: the registered lines and points drawn over everything and surfaces
    pushed back, or all at their own depth."""
    _on[plotter] = bool(on)
    for actor, role in list(_roles.get(plotter, {}).items()):
        _apply(actor, role, bool(on))


def in_front(plotter: Any) -> bool:
    """Whether ``plotter``'s registered actors are drawn in their 2-D mode depths now."""
    return _on.get(plotter, False)
