"""Operations that return new geometry: knot insertion, refinement, splitting to Bézier pieces."""
from .insertion import insert_knot, refine_knots, to_bezier_segments

__all__ = ["insert_knot", "refine_knots", "to_bezier_segments"]
