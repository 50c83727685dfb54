"""Exchange with other programs: Rhino .3dm, DXF, SVG (pure Python; meshes are in app/scene)."""
