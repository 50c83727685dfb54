"""Curve / Surface › Closest Point… and Evaluate at Parameter…: typed input, a marked answer."""
