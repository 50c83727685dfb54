"""Running a script on a design: ``knotwork run``, Tools › Run Script… and a replayed log.

The script runs with ``knotwork``, ``core`` and ``np`` already imported (and whatever the caller
adds, e.g. the console's ``doc``). An error becomes a :class:`ScriptError` that names the
script's own line — the innermost frame of the script, not of the library — and says the error
in one line: ``vase.py, line 12: KnotValueError: value: must lie in the domain [0, 1], got 3.0``.
"""
from __future__ import annotations

import os
import sys
import traceback
from pathlib import Path
from types import TracebackType
from typing import Any


class ScriptError(Exception):
    """A script failed: ``line`` is its line number (0 if unknown), ``message`` the one-line error."""

    def __init__(self, filename: str, line: int, message: str, source_line: str = "") -> None:
        self.filename, self.line, self.message, self.source_line = filename, line, message, source_line
        where = f"{Path(filename).name}, line {line}" if line else Path(filename).name
        super().__init__(f"{where}: {message}")


def namespace(**extra: Any) -> dict[str, Any]:
    """What a script sees: ``knotwork``, ``core``, ``np``, plus ``extra``."""
    import numpy as np

    import core
    import knotwork

    return {"__name__": "__main__", "__builtins__": __builtins__, "knotwork": knotwork, "core": core, "np": np,
            **extra}


def run_source(source: str, filename: str, names: dict[str, Any] | None = None) -> dict[str, Any]:
    """Run ``source`` as the script ``filename`` in ``names`` (default :func:`namespace`);
    returns the namespace after. Raises :class:`ScriptError` naming the failing line."""
    scope = namespace() if names is None else names
    scope["__file__"] = filename
    try:
        code = compile(source, filename, "exec")
    except SyntaxError as exc:
        raise ScriptError(filename, exc.lineno or 0, f"SyntaxError: {exc.msg}", (exc.text or "").strip()) from None
    try:
        exec(code, scope)
    except SystemExit as exc:
        if exc.code not in (None, 0):
            raise ScriptError(filename, _line(exc.__traceback__, filename), f"exit status {exc.code}") from None
    except Exception as exc:
        line = _line(exc.__traceback__, filename)
        text = source.splitlines()[line - 1].strip() if 0 < line <= len(source.splitlines()) else ""
        raise ScriptError(filename, line, f"{type(exc).__name__}: {exc}", text) from exc
    return scope


def run_file(path: str | os.PathLike[str], names: dict[str, Any] | None = None) -> dict[str, Any]:
    """Run the script in ``path`` (its folder on ``sys.path`` while it runs, as ``python`` does)."""
    script = Path(path)
    try:
        source = script.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise ScriptError(str(script), 0, f"cannot read the script: {getattr(exc, 'strerror', None) or exc}") from None
    folder = str(script.resolve().parent)
    sys.path.insert(0, folder)
    try:
        return run_source(source, str(script), names)
    finally:
        if folder in sys.path:
            sys.path.remove(folder)


def _line(tb: TracebackType | None, filename: str) -> int:
    """The line of the innermost frame that belongs to the script."""
    line = 0
    for frame, number in traceback.walk_tb(tb):
        if frame.f_code.co_filename == filename:
            line = number
    return line
