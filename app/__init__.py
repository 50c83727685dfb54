"""Knotwork's desktop application: the Qt editor, its 3-D scene and the command line."""
