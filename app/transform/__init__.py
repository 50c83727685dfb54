"""Transforms of the selection: the Transform dock and the Edit › Transform actions."""
