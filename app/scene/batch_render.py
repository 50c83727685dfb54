"""Many designs to PNG in one process: ``knotwork render A.json B.json … --out DIR``
or ``knotwork render FOLDER --out DIR`` (every ``*.json`` in the folder, sorted).

One off-screen plotter draws them all: a plotter per design (as :func:`render.render_design`
makes for one file) gives each image a new GL context, and the process grew by tens of MB per
render until it hit a 6 GB cap after about 280 (hostile-file tests). Between designs the scene's
views are removed (and with them their actors and meshes) and the garbage collector runs, so the
memory stays flat however many designs go through (``benchmarks/bench_io.py --batch``).

Output: ``DIR/<name>.png`` for ``<name>.json``. A file that cannot be read is reported on stderr
and skipped; the others are still drawn, and the exit status is then 1.
"""
from __future__ import annotations

import argparse
import gc
import os
import re
import sys
from pathlib import Path
from typing import Any, Sequence, cast

from core.design.limits import drawable_camera
from core.design.model import Design

from .drawn_check import NothingDrawn, scale_notes
from .render import EDITOR_VIEW_PIXELS, SSAA_FACTOR, _prepare_headless, default_view, scale_marks

EXIT_OK, EXIT_INVALID, EXIT_USAGE = 0, 1, 2


class BatchRenderer:
    """One off-screen plotter, reused for every design (call :meth:`close` at the end)."""

    def __init__(self, size: tuple[int, int] = (1600, 1200), transparent: bool = False) -> None:
        _prepare_headless()
        import pyvista as pv

        from .scene import Scene

        self.size, self.transparent = size, transparent
        self.plotter = pv.Plotter(off_screen=True, window_size=list(size), lighting="three lights")
        self.plotter.enable_anti_aliasing("ssaa")      # FXAA is not supported by the EGL / OSMesa builds
        self.scene = Scene(self.plotter)
        if transparent:
            cast(Any, self.plotter).set_background("white")   # a gradient cannot be transparent
        self.count = 0

    def render(self, design: Design, out: str | os.PathLike[str], view: str | None = None) -> Path:
        """Draw ``design`` to ``out`` as :func:`render.render_design` would."""
        from .drawn_check import drawn_image, save_png
        from .views import apply_view

        plotter = self.plotter
        try:
            self.scene.show_design(design)
            scale_marks(plotter, SSAA_FACTOR * max(self.size) / EDITOR_VIEW_PIXELS)
            cam = drawable_camera(design.camera)
            if view is None and cam is not None:
                plotter.camera_position = [cam.position, cam.focal_point, cam.view_up]
            else:
                apply_view(plotter, view or default_view(design))
            target = Path(out)
            save_png(drawn_image(plotter, design, self.transparent, self.size), target)   # never a blank image
            return target
        finally:
            self.scene.clear()
            for name in list(plotter.scalar_bars.keys()):   # a curvature view's colour bar
                plotter.remove_scalar_bar(name)
            self.count += 1
            gc.collect()

    def close(self) -> None:
        self.scene.clear()
        self.plotter.close()


def inputs(names: Sequence[str]) -> list[Path]:
    """The design files named, a folder standing for its ``*.json`` files (sorted)."""
    files: list[Path] = []
    for name in names:
        path = Path(name)
        files.extend(sorted(path.glob("*.json")) if path.is_dir() else [path])
    return files


def _size(text: str) -> tuple[int, int]:
    """``WxH`` with 16 <= W, H <= 8192, as ``knotwork render --size`` takes it."""
    match = re.fullmatch(r"(\d{1,5})x(\d{1,5})", text)
    w, h = (int(match.group(1)), int(match.group(2))) if match else (0, 0)
    if not (16 <= w <= 8192 and 16 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"size must look like 1600x1200 (16..8192 each), got {text!r}")
    return w, h


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="knotwork render", description="render several designs to PNG "
                                     "in one process: DIR/<name>.png for each <name>.json")
    parser.add_argument("files", nargs="+", metavar="FILE|FOLDER")
    parser.add_argument("--out", required=True, metavar="DIR", help="folder for the images (must exist)")
    parser.add_argument("--size", type=_size, default=(1600, 1200), metavar="WxH")
    parser.add_argument("--view", choices=("iso", "top", "front", "side"), default=None)
    parser.add_argument("--transparent", action="store_true", help="transparent background")
    return parser


def run_batch(argv: Sequence[str]) -> int:
    """``knotwork render … --out DIR``: the exit status (0 all drawn, 1 some file bad, 2 usage)."""
    from core.design.io import DesignFileError, load_design

    parser = build_parser()
    try:
        args = parser.parse_args(list(argv))
    except SystemExit as exc:
        return int(exc.code or 0) if exc.code in (0, None) else EXIT_USAGE
    size = args.size
    out = Path(args.out)
    if not out.is_dir():
        print(f"knotwork render: --out {out} is not a folder", file=sys.stderr)
        return EXIT_INVALID
    files = inputs(args.files)
    stems: dict[str, Path] = {}
    for path in files:
        if path.stem in stems:
            print(f"knotwork render: {stems[path.stem]} and {path} would both write {path.stem}.png",
                  file=sys.stderr)
            return EXIT_USAGE
        stems[path.stem] = path
    status = EXIT_OK
    renderer = BatchRenderer(size, args.transparent)
    try:
        for path in files:
            try:
                design = load_design(path)
            except DesignFileError as exc:
                status = EXIT_INVALID
                for error in exc.errors:
                    print(f"{path}: {error}", file=sys.stderr)
                continue
            target = out / f"{path.stem}.png"
            try:
                for note in scale_notes(design, size):
                    print(f"{path}: {note}", file=sys.stderr)
                renderer.render(design, target, args.view)
            except OSError as exc:
                print(f"knotwork render: cannot write {target}: {exc.strerror or exc}", file=sys.stderr)
                status = EXIT_INVALID
                continue
            except NothingDrawn as exc:
                print(f"{path}: {exc}", file=sys.stderr)
                status = EXIT_INVALID
                continue
            except Exception as exc:  # one bad design must not stop the batch; never a traceback
                print(f"{path}: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
                status = EXIT_INVALID
                continue
            print(f"wrote {target} ({size[0]}x{size[1]})")
    finally:
        renderer.close()
    return status
