"""Knotwork's spline engine: pure numpy (+ scipy), no GUI imports.

Public API::

    from core import BSplineCurve, BSplineSurface, basis_functions, SplineError

See README.md for the conventions (NURBS Book knot vectors with n + p + 1 entries, modes
open / clamped / closed, right-limit evaluation at interior knots).
"""
from core.analysis.arclength import arc_length, parameter_at_length
from core.analysis.differential import curvature, frenet_frame, surface_curvatures, torsion
from core.analysis.hull import Hull, convex_hull, strong_convex_hulls
from core.construct import coons, extrude, gordon, revolve, ruled, sweep
from core.construct.conics import circle, circular_arc, ellipse
from core.construct.cubics import catmull_rom, composite_bezier, cubic_through_four, hermite, natural_cubic
from core.construct.fitting import approximate, interpolate
from core.construct.surface_fitting import interpolate_grid, loft
from core.errors import (
    ControlPointError,
    DegreeError,
    EmptyDomainError,
    KnotCountError,
    KnotMultiplicityError,
    KnotOrderError,
    KnotPeriodicityError,
    KnotValueError,
    ModeError,
    ParameterError,
    PointCountError,
    RadiusError,
    SplineError,
    WeightError,
)
from core.geometry.basis import basis_functions
from core.geometry.bezier import bernstein, bezier_curve, bezier_surface, de_boor, de_casteljau
from core.geometry.cache import CurveSampler, SurfaceSampler
from core.geometry.curve import BSplineCurve
from core.geometry.knots import MAX_DEGREE, MODES, generate_knots
from core.geometry.sampling import breakpoints, sample_parameters
from core.geometry.surface import BSplineSurface
from core.ops import (
    AxisCrossingError,
    Continuity,
    CurveNetworkError,
    DegenerateParametersError,
    DegreeReductionError,
    EdgeContinuity,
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
    bezier_form,
    blend,
    closest_point,
    continuity,
    elevate_degree,
    extend,
    insert_knot,
    intersect,
    join,
    match,
    nearest_edges,
    offset,
    reduce_degree,
    refine_knots,
    remove_knot,
    reparametrize,
    reverse,
    split,
    surface_continuity,
    to_bezier,
)

__all__ = [
    "BSplineCurve", "BSplineSurface", "basis_functions", "SplineError",
    "ControlPointError", "DegreeError", "EmptyDomainError", "KnotCountError",
    "KnotMultiplicityError", "KnotOrderError", "KnotPeriodicityError", "KnotValueError",
    "ModeError", "ParameterError", "PointCountError", "RadiusError", "WeightError",
    "bernstein", "bezier_curve", "bezier_surface", "de_boor", "de_casteljau",
    "CurveSampler", "SurfaceSampler", "Hull", "convex_hull", "strong_convex_hulls",
    "MAX_DEGREE", "MODES", "generate_knots", "breakpoints", "sample_parameters",
    "arc_length", "parameter_at_length", "curvature", "frenet_frame", "surface_curvatures", "torsion",
    "insert_knot", "refine_knots", "remove_knot", "elevate_degree", "reduce_degree", "split",
    "to_bezier", "bezier_form", "reverse", "reparametrize", "interpolate", "approximate", "interpolate_grid", "loft",
    "natural_cubic", "hermite", "catmull_rom", "cubic_through_four", "composite_bezier",
    "circle", "circular_arc", "ellipse",
    "ToleranceError", "KnotRemovalError", "DegreeReductionError", "NotAKnotError",
    "RepeatedPointError", "DegenerateParametersError", "IncompatibleCurvesError",
    "extrude", "ruled", "revolve", "sweep", "coons", "gordon",
    "join", "extend", "offset", "blend", "match", "continuity", "Continuity", "intersect", "closest_point", "Plane",
    "ZeroLengthCurveError", "AxisCrossingError", "RailCuspError", "SelfBlendError", "OffsetSelfIntersectionError",
    "CurveNetworkError", "NoIntersectionError", "FrameError", "EdgeContinuity", "surface_continuity", "nearest_edges",
]

# --- editing like a CAD tool: transforms, point-on drags, edit points, arithmetic,
# proportional editing, working planes, measuring, snapping
from core.analysis.measure import MeasureError, angle, curve_piece_length, distance
from core.arithmetic import ParseError, parse_number
from core.edit.edit_points import edit_parameters, edit_points, move_edit_point
from core.edit.point_on import (
    ConstraintError,
    curve_point_support,
    move_curve_point,
    move_curve_points,
    move_surface_point,
    surface_point_support,
)
from core.edit.proportional import (
    ProportionalError,
    net_line,
    proportional_factors,
    proportional_offsets,
    symmetric_partners,
)
from core.geometry.planes import (
    Plane,
    PlaneError,
    best_fit_plane,
    curve_plane,
    is_planar,
    plane_from_points,
)
from core.geometry.snapping import Snap, SnapError, grid_snap, nearest_on_curve, snap
from core.transforms import (
    TransformError,
    map_points,
    mirror,
    mirror_matrix,
    radius_scale,
    rotate,
    rotation_matrix,
    scale,
    scale_matrix,
    transform,
    transform_points,
    translate,
    translation_matrix,
)

__all__ += [
    "TransformError", "map_points", "mirror", "mirror_matrix", "radius_scale", "rotate", "rotation_matrix",
    "scale", "scale_matrix", "transform", "transform_points", "translate", "translation_matrix",
    "ConstraintError", "curve_point_support", "move_curve_point", "move_curve_points", "move_surface_point",
    "surface_point_support", "edit_parameters", "edit_points", "move_edit_point", "ParseError", "parse_number",
    "ProportionalError", "net_line", "proportional_factors", "proportional_offsets", "symmetric_partners",
    "Plane", "PlaneError", "best_fit_plane", "curve_plane", "is_planar", "plane_from_points",
    "MeasureError", "angle", "curve_piece_length", "distance", "Snap", "SnapError", "grid_snap",
    "nearest_on_curve", "snap",
]
