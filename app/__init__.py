"""Knotwork's desktop application: the Qt editor, its 3-D scene and the command line."""
from __future__ import annotations

from importlib import metadata


def version() -> str:
    """The installed distribution's version ("development checkout" when run from a checkout)."""
    try:
        return metadata.version("knotwork")
    except metadata.PackageNotFoundError:
        return "development checkout"
