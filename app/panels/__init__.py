"""Dock panels: they read the Document and push commands; they never change it directly."""
