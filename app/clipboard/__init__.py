"""Edit › Cut / Copy / Paste of objects and control points through the system clipboard."""
