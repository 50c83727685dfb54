"""Files of the editor: New / Open / Save / Revert, recent files, crash recovery."""
