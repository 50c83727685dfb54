"""OpenCASCADE (OCP) counterparts of Knotwork curves, for the oracle tests and benchmarks."""
from __future__ import annotations

import numpy as np

from core.geometry.curve import BSplineCurve


def occt_curve(curve: BSplineCurve):
    """A Geom_BSplineCurve with the same points, weights and knots (3-D)."""
    from OCP.collections import Array1_double as TColStd_Array1OfReal
    from OCP.collections import Array1_gp_Pnt as TColgp_Array1OfPnt
    from OCP.collections import Array1_int as TColStd_Array1OfInteger
    from OCP.Geom import Geom_BSplineCurve
    from OCP.gp import gp_Pnt

    pts = np.pad(curve.control_points, ((0, 0), (0, 3 - curve.dimension)))
    poles = TColgp_Array1OfPnt(1, len(pts))
    for i, p in enumerate(pts):
        poles.SetValue(i + 1, gp_Pnt(*map(float, p)))
    weights = TColStd_Array1OfReal(1, len(pts))
    for i, w in enumerate(curve.weights):
        weights.SetValue(i + 1, float(w))
    values, counts = np.unique(curve.knots, return_counts=True)
    knots = TColStd_Array1OfReal(1, len(values))
    mults = TColStd_Array1OfInteger(1, len(values))
    for i, (v, m) in enumerate(zip(values, counts)):
        knots.SetValue(i + 1, float(v))
        mults.SetValue(i + 1, int(m))
    return Geom_BSplineCurve(poles, weights, knots, mults, curve.degree)
