"""Where the shipped files live: the JSON schema, the example designs and the icon.

In the repository they are in the top-level ``resources/`` folder. In an installed wheel that
folder is shipped as the package data ``core/resource_files/`` (``pyproject.toml`` maps the one
onto the other), because a wheel installs packages, not loose folders. Every lookup goes through
:func:`resource`, so the program finds its files in both layouts.

The package folder is tried first by location, not by importing ``core.resource_files``: in a
development checkout an editable install of *another* checkout could otherwise answer the import.
"""
from __future__ import annotations

from importlib.resources import files
from pathlib import Path

from core.errors import SplineError

INSTALLED_FOLDER = "resource_files"


class ResourceError(SplineError):
    """A shipped file is missing: the installation is incomplete."""


def resource_root() -> Path:
    """The folder holding ``schema/``, ``examples/`` and ``icons/``."""
    # Wheels install unpacked, so the package is a real folder and a Path is safe to hand to
    # code that opens files by name (load_design, QIcon).
    package = Path(str(files("core")))
    installed = package / INSTALLED_FOLDER
    if installed.is_dir():
        return installed
    return package.parent / "resources"


def resource(*parts: str) -> Path:
    """Path of a shipped file or folder, e.g. ``resource("schema", "knotwork-design.schema.json")``.

    Raises :class:`ResourceError` naming the file when it is not there."""
    path = resource_root().joinpath(*parts)
    if not path.exists():
        raise ResourceError(f"resource {'/'.join(parts)}: not found in {resource_root()} "
                            "(incomplete installation?)")
    return path
