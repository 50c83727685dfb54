"""Curves and surfaces built from data or classic forms: fitting, cubics, conics, and surfaces
from curves (extrude, ruled, loft, revolve, sweep, Coons, Gordon; Piegl & Tiller ch. 8 and 10)."""
from .compatible import make_compatible
from .loft_guides import loft_guided
from .loft_tangent import end_tangency
from .surface_fitting import loft
from .surfaces import extrude, revolve, ruled
from .surfaces_network import coons, gordon
from .surfaces_sweep import sweep

__all__ = ["extrude", "ruled", "loft", "revolve", "sweep", "coons", "gordon", "make_compatible", "loft_guided",
           "end_tangency"]
