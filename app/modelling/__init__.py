"""Modelling: surfaces from curves (Surface › From Curves) and curve-to-curve
commands (Curve menu), each on the selected curves, with a live preview and one undo step."""
