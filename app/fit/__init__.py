"""Curve through points (a view mode) and fit points from a file."""
