"""The mathematics overlays: their toggles, the Construction at t dock, the curvature and 2-D basis tabs."""
