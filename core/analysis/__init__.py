"""What is measured on a curve or surface: curvature, arc length, singular points, hulls."""
