"""Help › Examples: the lecture notes' examples as thumbnails, opened as untitled copies."""
