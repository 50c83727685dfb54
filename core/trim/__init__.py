"""Trimmed surfaces: a B-spline surface with closed loops of 2-D curves in its (u, v) domain
(OpenCASCADE's face with pcurves, Rhino's BrepFace with trims).

:mod:`.model` holds the value (:class:`TrimLoop`, :class:`TrimmedSurface`), :mod:`.sampling`
the loops as polygons, :mod:`.classify` inside / outside / on, :mod:`.area` the area (Green's
theorem), :mod:`.edges` the loops as 3-D curves, :mod:`.closest` the closest point on the face
and :mod:`.tessellate` the triangles drawn.
"""
from .model import TrimError, TrimLoop, TrimmedSurface, domain_loop, line_pcurve, oriented_trim

__all__ = ["TrimError", "TrimLoop", "TrimmedSurface", "domain_loop", "line_pcurve", "oriented_trim"]
