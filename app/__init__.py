"""Knotwork's desktop application: the Qt editor, its 3-D scene and the command line."""
from __future__ import annotations


def version() -> str:
    """The installed distribution's version ("development checkout" when run from a checkout).
    ``importlib.metadata`` is imported here, not with the package: it would lengthen the editor's
    start, and only Help › About and ``--version`` ask."""
    from importlib import metadata

    try:
        return metadata.version("knotwork")
    except metadata.PackageNotFoundError:
        return "development checkout"
