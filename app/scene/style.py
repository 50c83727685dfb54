"""Colours and sizes of the scene, in one place."""
from __future__ import annotations

POLYGON_COLOR = "#6b6b6b"
POINT_COLOR = "#202020"
SELECTED_COLOR = "#ffcc00"
HOVER_COLOR = "#ff8800"
KNOT_COLOR = "#c2185b"          # a knot marker stands out on every curve colour of the palette
HULL_OPACITY = 0.15
POINT_SIZE = 13.0
SELECTED_SIZE = 20.0
KNOT_SIZE = 8.0
LINE_WIDTH = 3.0
SELECTED_RGB = (1.0, 0.8, 0.0)  # SELECTED_COLOR as VTK takes it (a selected surface's ambient colour)
HIGHLIGHT_WIDTH = 9.0           # the halo of a selected curve (its line drawn over it)
HIGHLIGHT_MOVING_UP_TO = 2_500  # a halo of more samples is left out of the cheap frames of a drag
POLYGON_WIDTH = 1.5
BACKGROUND = "#f4f4f2"
BACKGROUND_TOP = "#ffffff"
