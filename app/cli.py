"""``knotwork`` command line: open the editor, or validate / inspect / render / export / import
designs headless.

Exit codes: 0 ok, 1 invalid input, 2 usage. Errors go to stderr, one line each; no traceback
ever reaches the user.
"""
from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path
from typing import Sequence

import numpy as np

from core.design.io import DesignFileError, load_design, validate_file
from core.design.model import CurveObject, Design, PointObject

COMMANDS = ("validate", "info", "render", "export", "import", "run")
EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2


def _size(text: str) -> tuple[int, int]:
    match = re.fullmatch(r"(\d{1,5})x(\d{1,5})", text)
    if not match:
        raise argparse.ArgumentTypeError(f"size must look like 1600x1200, got {text!r}")
    w, h = int(match.group(1)), int(match.group(2))
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"size: width and height must be 16..8192, got {text}")
    return w, h


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="knotwork", description="Knotwork: B-spline, NURBS and "
                                     "Bézier curve and surface editor.")
    sub = parser.add_subparsers(dest="command")
    v = sub.add_parser("validate", help="check design files; exit 1 if any is invalid")
    v.add_argument("files", nargs="+", metavar="FILE")
    i = sub.add_parser("info", help="describe the objects of a design")
    i.add_argument("file", metavar="FILE")
    r = sub.add_parser("render", help="render a design to PNG without a display")
    r.add_argument("file", metavar="FILE")
    r.add_argument("-o", "--output", required=True, metavar="OUT.png")
    r.add_argument("--size", type=_size, default=(1600, 1200), metavar="WxH")
    r.add_argument("--view", choices=("iso", "top", "front", "side"), default=None)
    r.add_argument("--transparent", action="store_true", help="transparent background")
    e = sub.add_parser("export", help="write a design as .3dm, .dxf, .step/.stp, .igs/.iges, .svg, .pdf or a mesh "
                       "(.stl .obj .ply .gltf)")
    e.add_argument("file", metavar="IN.json")
    e.add_argument("output", metavar="OUT.ext")
    e.add_argument("--object", default=None, metavar="NAME", help="export only this object")
    e.add_argument("--tolerance", type=_tolerance, default=None, metavar="T",
                   help="chordal tolerance of meshes and approximated SVG / PDF curves (model units)")
    e.add_argument("--view", choices=("top", "front", "side", "iso", "camera"), default=None,
                   help="SVG, PDF: the orthographic view (default: top for flat designs, else iso)")
    e.add_argument("--polygon", action="store_true", help="SVG, PDF: draw the control polygons")
    e.add_argument("--points", action="store_true", help="SVG, PDF: draw the control points")
    m = sub.add_parser("import", help="read the NURBS curves and surfaces of a .3dm, .dxf, .step/.stp or "
                       ".igs/.iges file into a design")
    m.add_argument("file", metavar="IN.3dm|IN.dxf|IN.step|IN.igs")
    m.add_argument("output", metavar="OUT.json")
    m.add_argument("--force", action="store_true", help="replace OUT.json if it exists")
    s = sub.add_parser("run", help="run a Python script on a design (the knotwork module; docs/console.md)")
    s.add_argument("script", metavar="SCRIPT.py")
    s.add_argument("design", nargs="?", default=None, metavar="DESIGN.json")
    s.add_argument("-o", "--output", default=None, metavar="OUT.json", help="write the design the script leaves")
    return parser


def _tolerance(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not (value > 0 and value < float("inf")):
        raise argparse.ArgumentTypeError(f"tolerance must be a number > 0, got {text!r}")
    return value


def cmd_validate(files: list[str]) -> int:
    status = EXIT_OK
    for name in files:
        errors = validate_file(name)
        if errors:
            status = EXIT_INVALID
            for error in errors:
                print(f"{name}: {error}", file=sys.stderr)
        else:
            print(f"{name}: ok")
    return status


def describe(design: Design) -> list[str]:
    lines = []
    for obj in design.objects:
        if isinstance(obj, PointObject):
            x, y, z = obj.location
            lines.append(f"{obj.name}: point at ({x!r}, {y!r}, {z!r})")
        elif isinstance(obj, CurveObject):
            c = obj.curve
            kind = "NURBS curve" if c.is_rational else "B-spline curve"
            pts = c.control_points
            lines.append(f"{obj.name}: {kind}, degree {c.degree}, {c.mode}, {pts.shape[0]} control points "
                         f"({c.dimension}-D), {c.knots.size} knots, domain [{c.domain[0]:g}, {c.domain[1]:g}], "
                         f"bbox {_bbox(pts)}")
        else:
            s = obj.surface
            kind = "NURBS surface" if s.is_rational else "B-spline surface"
            nu, nv = s.control_net.shape[:2]
            (u0, u1), (v0, v1) = s.domain
            lines.append(f"{obj.name}: {kind}, degree {s.degree[0]}x{s.degree[1]}, {s.mode[0]} x {s.mode[1]}, "
                         f"{nu}x{nv} control points, knots {s.knots[0].size}+{s.knots[1].size}, "
                         f"domain [{u0:g}, {u1:g}] x [{v0:g}, {v1:g}], bbox {_bbox(s.control_net.reshape(-1, 3))}")
    return lines or ["(no objects)"]


def _bbox(points: np.ndarray) -> str:
    lo, hi = points.min(axis=0), points.max(axis=0)
    return "[" + ", ".join(f"{a:g}..{b:g}" for a, b in zip(lo, hi)) + "]"


def _load(name: str) -> Design | None:
    try:
        return load_design(name)
    except DesignFileError as exc:
        for error in exc.errors:
            print(f"{name}: {error}", file=sys.stderr)
        return None


def cmd_info(name: str) -> int:
    design = _load(name)
    if design is None:
        return EXIT_INVALID
    print(f"{name}: {len(design.objects)} object(s)")
    for line in describe(design):
        print("  " + line)
    return EXIT_OK


def cmd_render(args: argparse.Namespace) -> int:
    design = _load(args.file)
    if design is None:
        return EXIT_INVALID
    out = Path(args.output)
    if out.suffix.lower() != ".png":
        print(f"knotwork render: output must be a .png file, got {out}", file=sys.stderr)
        return EXIT_USAGE
    if not out.parent.exists():
        print(f"knotwork render: folder {out.parent} does not exist", file=sys.stderr)
        return EXIT_INVALID
    from app.scene.drawn_check import NothingDrawn, scale_notes
    from app.scene.render import drawing_budget, render_design

    design, notes = drawing_budget(design)
    try:
        notes += scale_notes(design, args.size)
    except NothingDrawn as exc:
        print(f"knotwork render: {args.file}: {exc}", file=sys.stderr)
        return EXIT_INVALID
    for note in notes:
        print(f"{args.file}: {note}", file=sys.stderr)
    try:
        render_design(design, out, size=args.size, view=args.view, transparent=args.transparent)
    except OSError as exc:
        print(f"knotwork render: cannot write {out}: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_INVALID
    except NothingDrawn as exc:
        print(f"knotwork render: {args.file}: {exc}", file=sys.stderr)
        return EXIT_INVALID
    print(f"wrote {out} ({args.size[0]}x{args.size[1]})")
    return EXIT_OK


def cmd_export(args: argparse.Namespace) -> int:
    design = _load(args.file)
    if design is None:
        return EXIT_INVALID
    from app.exchange.formats import export_design
    from app.scene.render import default_view
    from core.exchange import ExchangeError, SvgOptions

    view = args.view or default_view(design)
    try:
        report = export_design(design, args.output, args.object, args.tolerance,
                               SvgOptions(view=view, tolerance=args.tolerance, polygon=args.polygon,
                                          points=args.points))
    except ExchangeError as exc:
        print(f"knotwork export: {exc}", file=sys.stderr)
        return EXIT_INVALID
    for line in report.lines():
        print(line)
    return EXIT_OK


def cmd_import(args: argparse.Namespace) -> int:
    from core.design.io import save_design
    from core.exchange import ExchangeError, import_design

    out = Path(args.output)
    if out.suffix.lower() != ".json":
        print(f"knotwork import: output must be a .json design, got {out}", file=sys.stderr)
        return EXIT_USAGE
    try:
        result = import_design(args.file)
    except ExchangeError as exc:
        print(f"knotwork import: {exc}", file=sys.stderr)
        return EXIT_INVALID
    design, skipped = result
    for name, why in skipped:
        print(f"{args.file}: object {name!r} skipped: {why}", file=sys.stderr)
    for note in result.notes:
        print(f"{args.file}: {note}", file=sys.stderr)
    if not design.objects:
        print(f"knotwork import: {args.file}: no NURBS curve or surface to import", file=sys.stderr)
        return EXIT_INVALID
    if out.exists() and not args.force:
        print(f"knotwork import: {out} exists; add --force to replace it", file=sys.stderr)
        return EXIT_USAGE
    try:
        save_design(design, out)
    except OSError as exc:
        print(f"knotwork import: cannot write {out}: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_INVALID
    print(f"wrote {out} ({len(design.objects)} object(s) from {args.file}, {len(skipped)} skipped)")
    return EXIT_OK


def open_editor(file: str | None) -> int:
    from .main import run_editor  # the GUI's imports only when the editor opens

    return run_editor(file)


def main(argv: Sequence[str] | None = None) -> int:
    args_list = list(sys.argv[1:] if argv is None else argv)
    if args_list in (["--version"], ["-V"]):
        from . import version

        print(f"knotwork {version()}")
        return EXIT_OK
    if not args_list or args_list[0] not in COMMANDS and args_list[0] not in ("-h", "--help"):
        if len(args_list) > 1 or (args_list and args_list[0].startswith("-")):
            print("usage: knotwork [FILE] | knotwork {validate,info,render,export,import,run} ...", file=sys.stderr)
            return EXIT_USAGE
        return open_editor(args_list[0] if args_list else None)
    if args_list[0] == "render" and any(a == "--out" or a.startswith("--out=") for a in args_list):
        from app.scene.batch_render import run_batch  # many designs in one process

        return run_batch(args_list[1:])
    parser = build_parser()
    try:
        args = parser.parse_args(args_list)
    except SystemExit as exc:
        return int(exc.code or 0) if exc.code in (0, None) else EXIT_USAGE
    try:
        if args.command == "validate":
            return cmd_validate(args.files)
        if args.command == "info":
            return cmd_info(args.file)
        if args.command == "export":
            return cmd_export(args)
        if args.command == "import":
            return cmd_import(args)
        if args.command == "run":
            from knotwork.run import run_command

            return run_command(args.script, args.design, args.output)
        return cmd_render(args)
    except KeyboardInterrupt:
        return 130
    except Exception as exc:  # last line of defence: a message, never a traceback
        print(f"knotwork: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        return EXIT_INVALID


if __name__ == "__main__":
    raise SystemExit(main())
