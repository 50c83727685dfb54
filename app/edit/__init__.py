"""Edits of the design that are not one field of a panel: the Edit and Add menus."""
