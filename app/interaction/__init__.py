"""Mouse interaction in the 3-D view: every gesture a tool (:mod:`.tool`) in a file of its own,
one dispatcher (:mod:`.view_tools`) that hands each press to the first tool claiming it."""
