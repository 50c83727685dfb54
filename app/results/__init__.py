"""View › Results: the lines Measure, Intersect, Continuity Check, Closest Point and Evaluate write."""
