"""The View menu: standard views, Fit, 2-D mode and the grid, and the view toolbar."""
