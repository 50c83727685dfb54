"""The model: the Document (objects, selection, narrow signals) and the undo commands that change it."""
