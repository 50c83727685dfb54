"""Memory between runs: window geometry, dock layout, view toggles; the History dock."""
