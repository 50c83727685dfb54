"""The ``knotwork`` command line: exit codes, messages, headless rendering of every example."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.cli import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = sorted((ROOT / "resources" / "examples").glob("*.json"))
ARTIFACTS = ROOT / "test-artifacts" / "render"


def run_cli(*args: str, display: bool = False) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ)
    if not display:
        env.pop("DISPLAY", None)
    return subprocess.run([sys.executable, "-m", "app.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, env=env, timeout=300)


def test_validate_all_examples_exit_0(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["validate", *map(str, EXAMPLES)]) == 0
    out = capsys.readouterr().out
    assert out.count(": ok") == len(EXAMPLES) >= 13


def _write(tmp_path: Path, name: str, content: str | bytes) -> str:
    path = tmp_path / name
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    return str(path)


HOSTILE = {
    "truncated.json": (ROOT / "resources/examples/helix.json").read_text()[:500],
    "not-json.json": "this is not json",
    "wrong-types.json": json.dumps({"format": "knotwork-design", "version": 2, "objects": [
        {"type": "curve", "name": 5, "degree": "three", "mode": "clamped", "control_points": "many"}]}),
    "huge.json": '{"format": "knotwork-design", "version": 2, "objects": [], "camera": {"position": [1e999, 0, 0]}}',
    "nan.json": '{"format": "knotwork-design", "version": 2, "objects": [NaN]}',
    "deep.json": "[" * 100000 + "]" * 100000,
    "binary.json": b"\x89PNG\r\n\x1a\n\x00\x00",
    "empty.json": "",
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_validate_hostile_files_exit_1_without_traceback(tmp_path: Path, name: str,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    path = _write(tmp_path, name, HOSTILE[name])
    assert main(["validate", path]) == 1
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.startswith(path + ": ")
    assert main(["info", path]) == 1


def test_validate_100_mb_of_points(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "big.json"
    row = "[0.123456789, 1.23456789, 2.3456789],"
    with path.open("w") as f:
        f.write('{"format": "knotwork-design", "version": 2, "objects": [{"type": "curve", "name": "big", '
                '"degree": 3, "mode": "clamped", "control_points": [')
        chunk = row * 10000
        while f.tell() < 100 * 2**20:
            f.write(chunk)
        f.write("[0, 0, 0]]}]}")
    assert main(["validate", str(path)]) == 1
    assert "larger than the 64 MB" in capsys.readouterr().err


def test_validate_mixes_good_and_bad_and_reports_each(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    data = json.loads((ROOT / "resources/examples/seven-point-cubic.json").read_text())
    data["objects"][0]["degree"] = 0
    bad = _write(tmp_path, "bad.json", json.dumps(data))
    assert main(["validate", str(EXAMPLES[0]), bad]) == 1
    captured = capsys.readouterr()
    assert ": ok" in captured.out and "objects[0].degree: must be >= 1, got 0" in captured.err


def test_info_prints_each_object(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["info", str(ROOT / "resources/examples/surface-modes.json")]) == 0
    out = capsys.readouterr().out
    assert "closed x closed" in out and "6x6 control points" in out and "domain [0, 1] x [0, 1]" in out
    assert main(["info", str(ROOT / "resources/examples/rational-circle.json")]) == 0
    assert "NURBS curve, degree 2" in capsys.readouterr().out


@pytest.mark.parametrize(("args", "code"), [
    (["render"], 2), (["render", "x.json"], 2), (["validate"], 2), (["info"], 2),
    (["render", "a.json", "-o", "b.png", "--size", "huge"], 2),
    (["render", "a.json", "-o", "b.png", "--view", "diagonal"], 2),
    (["a.json", "b.json"], 2), (["--frobnicate"], 2),
])
def test_usage_errors_exit_2(args: list[str], code: int, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(args) == code
    assert "Traceback" not in capsys.readouterr().err


def test_render_missing_file_and_bad_output(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["render", str(tmp_path / "none.json"), "-o", str(tmp_path / "x.png")]) == 1
    assert "does not exist" in capsys.readouterr().err
    assert main(["render", str(EXAMPLES[0]), "-o", str(tmp_path / "x.jpg")]) == 2
    assert main(["render", str(EXAMPLES[0]), "-o", str(tmp_path / "no" / "x.png")]) == 1


def _colour_fraction(png: Path, hex_colour: str, tol: int = 40) -> float:
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    rgb = np.array([int(hex_colour[i:i + 2], 16) for i in (1, 3, 5)])
    return float(np.mean(np.abs(img - rgb).max(axis=2) <= tol))


@pytest.mark.slow
def test_render_without_display_shows_the_curve_colour(tmp_path: Path) -> None:
    out = tmp_path / "seven.png"
    result = run_cli("render", str(ROOT / "resources/examples/seven-point-cubic.json"), "-o", str(out),
                     "--size", "640x480")
    assert result.returncode == 0, result.stderr
    assert Image.open(out).size == (640, 480)
    assert _colour_fraction(out, "#1f77b4", tol=70) > 0.001   # the curve's blue is drawn
    assert _colour_fraction(out, "#202020", tol=70) > 0.0002  # and the control points


def test_a_rendered_curve_is_a_smooth_band_as_wide_as_in_the_editor(tmp_path: Path) -> None:
    """A render draws the marks larger than the editor (scale_marks): the curve must be a smooth
    band as wide as in the editor (its samples' vertex cells had drawn a square at each one: the
    edge stepped in 24-26 % of its level columns), not a hairline."""
    from tests.pixels import band_steps

    out = tmp_path / "seven.png"
    assert main(["render", str(ROOT / "resources/examples/seven-point-cubic.json"), "-o", str(out),
                 "--size", "800x500", "--view", "top"]) == 0
    img = np.asarray(Image.open(out).convert("RGB")).astype(int)
    blue = np.abs(img - np.array([0x1f, 0x77, 0xb4])).max(axis=2) <= 70
    columns = np.nonzero(blue.any(axis=0))[0]
    left, right = columns.min(), columns.max()
    width = right - left
    steps, thickness = band_steps(blue, left + width // 8, right - width // 8, gaps=True)   # past the cone
    assert steps < 0.1, f"the curve's edge steps in {steps:.0%} of its level columns"
    assert 3 <= np.median(thickness) <= 8


def test_render_transparent_background(tmp_path: Path) -> None:
    out = tmp_path / "t.png"
    assert main(["render", str(ROOT / "resources/examples/rational-circle.json"), "-o", str(out),
                 "--size", "320x240", "--transparent", "--view", "top"]) == 0
    alpha = np.asarray(Image.open(out).convert("RGBA"))[..., 3]
    assert alpha.min() == 0 and alpha.max() == 255


@pytest.mark.slow
@pytest.mark.parametrize("example", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_every_example_renders_with_its_colours(example: Path) -> None:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    out = ARTIFACTS / f"{example.stem}.png"
    assert main(["render", str(example), "-o", str(out), "--size", "800x600"]) == 0
    data = json.loads(example.read_text())
    colours = {o["display"]["color"] for o in data["objects"]
               if o["type"] == "curve" or o["display"]["color_mode"] == "plain"}
    for colour in colours:
        # shaded surfaces are darker than their base colour; allow more tolerance there
        assert _colour_fraction(out, colour, tol=90) > 0.0005, f"{colour} missing in {out}"
    img = np.asarray(Image.open(out).convert("RGB"))
    assert img.std() > 5                                    # not a blank frame


