"""Tests of the trimmed-surface room of the editor (app/trim, app/scene/trimmed_view.py)."""
