"""Edit › Select All / Select None / Invert Selection / Select Previous."""
