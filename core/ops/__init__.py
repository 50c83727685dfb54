"""Operations returning new geometry, each a linear map along one direction (:mod:`.maps`):
knot insertion and refinement (A5.1, A5.4), removal (A5.8), degree elevation (A5.9) and
reduction, splitting, Bézier decomposition (A5.6), reversal and reparametrisation. Curves are
axis 0; surfaces take ``axis=0`` (u) or ``axis=1`` (v)."""
from .blending_curves import Continuity, blend, continuity, match
from .degree import elevate_degree, reduce_degree
from .errors import (
    AxisCrossingError,
    CurveNetworkError,
    DegenerateParametersError,
    DegreeReductionError,
    FrameError,
    IncompatibleCurvesError,
    KnotRemovalError,
    NoIntersectionError,
    NotAKnotError,
    OffsetSelfIntersectionError,
    RailCuspError,
    RepeatedPointError,
    SelfBlendError,
    ToleranceError,
    ZeroLengthCurveError,
)
from .insertion import bezier_form, insert_knot, refine_knots, to_bezier, to_bezier_segments
from .intersection import closest_point, intersect
from .joining import extend, join
from .maps import DirectionMap, apply_map, max_deviation
from .offset import offset
from .pieces import reparametrize, reverse, split
from .removal import remove_knot
from .surface_continuity import EdgeContinuity, nearest_edges, surface_continuity

__all__ = [
    "insert_knot", "refine_knots", "remove_knot", "elevate_degree", "reduce_degree", "split",
    "to_bezier", "to_bezier_segments", "bezier_form", "reverse", "reparametrize", "DirectionMap", "apply_map",
    "max_deviation", "ToleranceError", "KnotRemovalError", "DegreeReductionError", "NotAKnotError",
    "RepeatedPointError", "DegenerateParametersError", "IncompatibleCurvesError",
    "join", "extend", "offset", "blend", "match", "continuity", "Continuity", "intersect", "closest_point",
    "ZeroLengthCurveError", "AxisCrossingError", "RailCuspError", "SelfBlendError", "OffsetSelfIntersectionError",
    "CurveNetworkError", "NoIntersectionError", "FrameError", "EdgeContinuity", "surface_continuity", "nearest_edges",
]
