"""Edits an editor makes to a net (points, rows, one direction), as functions returning new values."""
