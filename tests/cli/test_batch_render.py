"""``knotwork render A.json B.json … --out DIR`` / ``render FOLDER --out DIR``: one
process, one plotter, the same images as one ``render`` per file, memory that does not grow."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.cli import main
from app.scene.batch_render import BatchRenderer
from app.scene.render import render_design
from core.design.io import load_design

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "resources" / "examples"
#: a curve, a NURBS curve, surfaces in several colour modes: what one design leaves behind shows in the next
CHOSEN = ("surface-modes", "seven-point-cubic", "tubes", "rational-circle")


def pixels(path: Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert("RGBA")).astype(int)


def test_a_folder_renders_each_design_as_its_own_render_would(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    folder, out, single = tmp_path / "in", tmp_path / "out", tmp_path / "single"
    for d in (folder, out, single):
        d.mkdir()
    for name in CHOSEN:
        shutil.copy(EXAMPLES / f"{name}.json", folder)
    (folder / "broken.json").write_text("{not json")
    assert main(["render", str(folder), "--out", str(out), "--size", "320x240"]) == 1   # one bad file
    captured = capsys.readouterr()
    assert "broken.json" in captured.err and "Traceback" not in captured.err
    assert sorted(p.name for p in out.iterdir()) == sorted(f"{n}.png" for n in CHOSEN)
    for name in CHOSEN:                                 # the oracle: a fresh plotter per design
        render_design(load_design(EXAMPLES / f"{name}.json"), single / f"{name}.png", size=(320, 240))
        assert np.array_equal(pixels(out / f"{name}.png"), pixels(single / f"{name}.png")), name


def test_files_named_one_by_one_with_a_view_and_transparency(tmp_path: Path) -> None:
    files = [str(EXAMPLES / f"{n}.json") for n in CHOSEN[:2]]
    assert main(["render", *files, "--out", str(tmp_path), "--size", "200x150", "--view", "top",
                 "--transparent"]) == 0
    for name in CHOSEN[:2]:
        image = pixels(tmp_path / f"{name}.png")
        assert image.shape == (150, 200, 4)
        assert image[..., 3].min() == 0 and image[..., 3].max() == 255


@pytest.mark.parametrize("args, code", [
    (["--size", "10x10"], 2),                       # too small
    (["--view", "bottom"], 2),
    (["--out-of-place"], 2),                        # an unknown option
])
def test_usage_errors(tmp_path: Path, args: list[str], code: int) -> None:
    assert main(["render", str(EXAMPLES / "helix.json"), "--out", str(tmp_path), *args]) == code
    assert list(tmp_path.iterdir()) == []


def test_two_files_of_one_name_and_a_missing_folder_are_refused(tmp_path: Path,
                                                                capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "a").mkdir()
    shutil.copy(EXAMPLES / "helix.json", tmp_path / "a")
    assert main(["render", str(EXAMPLES / "helix.json"), str(tmp_path / "a" / "helix.json"),
                 "--out", str(tmp_path)]) == 2
    assert "helix.png" in capsys.readouterr().err
    assert main(["render", str(EXAMPLES / "helix.json"), "--out", str(tmp_path / "none")]) == 1
    assert not (tmp_path / "helix.png").exists()


def test_without_a_display_in_its_own_process(tmp_path: Path) -> None:
    # as on a server (EGL); in its own process, since a GL context of the test session's display
    # and an EGL one do not mix in one process
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    files = [str(EXAMPLES / f"{n}.json") for n in CHOSEN[:2]]
    result = subprocess.run([sys.executable, "-m", "app.cli", "render", *files, "--out", str(tmp_path),
                             "--size", "320x240"], capture_output=True, text=True, cwd=ROOT, env=env, timeout=300)
    assert result.returncode == 0, result.stderr
    for name in CHOSEN[:2]:
        image = pixels(tmp_path / f"{name}.png")
        assert image.shape == (240, 320, 4) and image[..., :3].std() > 5       # drawn, not blank


def resident_mb() -> float:
    return int(Path("/proc/self/statm").read_text().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def test_memory_stays_flat_over_many_renders(tmp_path: Path) -> None:
    # a plotter per render grew about 4-5 MB a render here (about 90 MB over these 20);
    # the batch keeps one and must not grow by more than a few MB once warm
    design = load_design(EXAMPLES / "surface-modes.json")
    renderer = BatchRenderer((320, 240))
    try:
        for _ in range(10):
            renderer.render(design, tmp_path / "x.png")
        warm = resident_mb()
        for _ in range(20):
            renderer.render(design, tmp_path / "x.png")
        assert resident_mb() - warm < 10
        assert renderer.plotter.renderer.GetActors().GetNumberOfItems() == 0    # nothing left behind
    finally:
        renderer.close()
