"""Other programs' formats: File › Import / Export (Rhino, DXF, SVG, PDF, meshes)."""
