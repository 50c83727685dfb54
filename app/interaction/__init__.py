"""Mouse interaction in the 3-D view: picking and dragging control points."""
