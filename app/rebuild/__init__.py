"""Curve › Rebuild… and Surface › Rebuild…: a new point count and degree, with the deviation."""
