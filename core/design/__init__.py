"""The design file: the document as data, JSON text, schema, limits, saves, examples."""
