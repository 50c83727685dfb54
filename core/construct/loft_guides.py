"""A loft that also follows guide curves: the sections (in order) and one or more guides that
run across them, each guide meeting every section once. Built as the GORDON SURFACE of the
network (The NURBS Book section 10.5, :func:`.surfaces_network.gordon`): the sections are its
u curves, the guides its v curves, so the surface passes through every section and every guide
exactly -- this is a Gordon surface, reported as such, not a skinning with extra constraints.

Gordon's rule applies: the guides must meet each section at one common section parameter
``u_i`` (the sections parameterised alike, e.g. made from one template) and the sections must meet
each guide at one common guide parameter ``v_j``; the guides run from the first section to the
last. A network also needs curves along its two sides: where no guide runs through the sections'
starts (or ends), the loft's own side curve is added -- the curve through the sections' start
(end) points at the parameters ``v_j``, interpolated as the loft does (section 9.2.1) -- so
guides may lie anywhere across the sections. What cannot be met raises :class:`CurveNetworkError`
naming the curve.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface
from core.ops.errors import CurveNetworkError

from .compatible import as_3d, check_curve, make_compatible
from .surface_fitting import interpolate_along
from .surfaces_network import _meeting_parameter, gordon

#: a guide this close (in parameter) to a section's end is taken as the loft's side there
SIDE = 1e-9


def _side(sections: Sequence[BSplineCurve], end: int, v: np.ndarray) -> BSplineCurve:
    """The curve through the sections' first (``end`` 0) or last (``end`` -1) points at ``v``."""
    points = np.array([c.evaluate([c.domain[0 if end == 0 else 1]])[0] for c in sections])
    degree = min(3, len(sections) - 1)
    control, knots = interpolate_along(points, 0, degree, v)
    return BSplineCurve(control, degree, knots=knots)


def loft_guided(sections: Sequence[BSplineCurve], guides: Sequence[BSplineCurve],
                tolerance: float = 1e-9) -> tuple[BSplineSurface, list[str]]:
    """``(surface, notes)``: the Gordon surface through ``sections`` (at least 2, in loft order)
    and ``guides`` (at least 1, in any order: sorted by where they cross the sections); u runs
    along the sections, ``S(u, v_j)`` is section ``j`` and ``S(u_i, v)`` guide ``i``. ``notes``
    says which side curves were added."""
    if len(sections) < 2 or len(guides) < 1:
        raise CurveNetworkError(f"curves: a guided loft needs at least 2 sections and 1 guide, got {len(sections)} "
                                f"and {len(guides)}")
    secs = [as_3d(c) for c in make_compatible([check_curve(c, f"sections[{i}]") for i, c in enumerate(sections)],
                                              "sections")]
    gds = [as_3d(check_curve(g, f"guides[{i}]")) for i, g in enumerate(guides)]
    crossings = []
    for i, g in enumerate(gds):
        found = [_meeting_parameter(s, g, f"guides[{i}] and sections[{j}]", tolerance) for j, s in enumerate(secs)]
        crossings.append(np.array(found))                  # (sections, 2): (u on the section, v on the guide)
    order = np.argsort([c[0, 0] for c in crossings])
    gds, crossings = [gds[k] for k in order], [crossings[k] for k in order]
    v = crossings[0][:, 1]
    for k, c in enumerate(crossings):
        if np.max(np.abs(c[:, 1] - v)) > 1e-7:
            raise CurveNetworkError(f"guides[{int(order[k])}]: must cross the sections at the same guide parameters as "
                                    f"the other guides (Gordon's rule); off by {np.max(np.abs(c[:, 1] - v)):.3g}")
    (g0, g1) = gds[0].domain
    v = (v - g0) / (g1 - g0)
    notes = []
    v_curves = list(gds)
    if crossings[0][0, 0] > SIDE:
        v_curves.insert(0, _side(secs, 0, v))
        notes.append("the loft's side through the sections' starts added")
    if crossings[-1][0, 0] < 1 - SIDE:
        v_curves.append(_side(secs, -1, v))
        notes.append("the loft's side through the sections' ends added")
    surface = gordon(secs, v_curves, tolerance)
    plural = "s" if len(gds) > 1 else ""
    return surface, [f"a Gordon surface (P&T 10.5) of {len(secs)} sections and {len(gds)} guide{plural}"] + notes

