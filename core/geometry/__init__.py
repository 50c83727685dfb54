"""Curves and surfaces as values: basis functions, knots, evaluation, caches."""
