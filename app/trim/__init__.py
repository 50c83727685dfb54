"""Trimmed surfaces in the editor: Surface > Trim with Curve, Split by Curve, Untrim; Curve >
Project onto Surface, Duplicate Edge (:mod:`.feature`, the edits in :mod:`.edits`)."""
