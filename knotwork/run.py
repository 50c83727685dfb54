"""``knotwork run SCRIPT.py [DESIGN.json] [-o OUT.json]``: a script on a design, without a window.

The script sees the namespace of the editor's console less the editor (``knotwork``, ``core``,
``np``), with DESIGN.json (or an empty design) as the current design; ``-o`` writes the design
the script leaves. Exit status 0, or 1 with one line naming the script's failing line
(``vase.py, line 12: KnotValueError: …``) and that line's text, and nothing written.
"""
from __future__ import annotations

import sys
from pathlib import Path

from core.design.io import DesignFileError, load_design, save_design
from core.design.model import Design

from .script import ScriptError, run_file
from .session import MemorySession, use

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2


def run_command(script: str, design_file: str | None, output: str | None) -> int:
    if output is not None and Path(output).suffix.lower() != ".json":
        print(f"knotwork run: output must be a .json design, got {output}", file=sys.stderr)
        return EXIT_USAGE
    design = Design()
    if design_file is not None:
        try:
            design = load_design(design_file)
        except DesignFileError as exc:
            for error in exc.errors:
                print(f"{design_file}: {error}", file=sys.stderr)
            return EXIT_INVALID
    session = MemorySession(design)
    try:
        with use(session):
            run_file(script)
    except ScriptError as exc:
        print(f"knotwork run: {exc}", file=sys.stderr)
        if exc.source_line:
            print(f"    {exc.source_line}", file=sys.stderr)
        return EXIT_INVALID
    if output is not None:
        try:
            save_design(session.design(), output)
        except OSError as exc:
            print(f"knotwork run: cannot write {output}: {exc.strerror or exc}", file=sys.stderr)
            return EXIT_INVALID
        print(f"wrote {output} ({len(session.design().objects)} object(s))")
    return EXIT_OK
