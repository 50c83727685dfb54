"""``knotwork run SCRIPT.py [DESIGN.json] [-o OUT.json]``: the three shipped example scripts run
and print what they promise, an error names the script's line, nothing is written on an error,
and the command works from a folder with no display."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from app.cli import main
from core.design.io import dumps, load_design

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = ROOT / "resources" / "scripts"
EXAMPLES = ROOT / "resources" / "examples"
EPS = np.finfo(float).eps


def _run(args: list[str], folder: Path, capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    old = Path.cwd()
    os.chdir(folder)
    try:
        status = main(["run", *args])
    finally:
        os.chdir(old)
    captured = capsys.readouterr()
    return status, captured.out, captured.err


def test_the_degree_six_script_finds_each_knot_patterns_continuity(tmp_path: Path,
                                                                    capsys: pytest.CaptureFixture[str]) -> None:
    status, out, err = _run([str(SCRIPTS / "degree_six_knots.py")], tmp_path, capsys)
    assert status == 0, err
    assert out.count("the same curve as the shipped example") == 3
    found = re.findall(r"multiplicity (\d) at u = 0.25: C(\d) expected, C(\d) measured", out)
    # p = 6: multiplicities 1, 2, 3 leave C5, C4, C3 (NURBS Book, P2.5) and that is what is measured
    assert found == [("1", "5", "5"), ("2", "4", "4"), ("3", "3", "3")]


def test_the_vase_script_revolves_exports_step_and_writes_the_design(tmp_path: Path,
                                                                     capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("OCP")
    status, out, err = _run([str(SCRIPTS / "vase.py"), "-o", "vase.json"], tmp_path, capsys)
    assert status == 0, err
    deviation, radius = map(float, re.search(r"profile radius\| over a 9 x 13 grid: (\S+) \(of radii up to (\S+)\)",
                                             out).groups())
    # exact rational arcs: the radius is off by the rounding of a few operations on numbers of that size
    assert deviation <= 64 * EPS * radius
    assert (tmp_path / "vase.step").stat().st_size > 0
    from core.exchange import import_design

    imported, skipped = import_design(tmp_path / "vase.step")
    saved = load_design(tmp_path / "vase.json")
    assert [o.name for o in imported.objects] == [o.name for o in saved.objects] == ["profile", "vase"]
    vase_in, vase_out = imported.objects[1].surface, saved.objects[1].surface
    u, v = np.linspace(*vase_out.domain[0], 7), np.linspace(*vase_out.domain[1], 7)
    scale = np.abs(vase_out.control_net).max()
    assert np.abs(vase_in.evaluate(u, v) - vase_out.evaluate(u, v)).max() <= 1e3 * EPS * scale  # 17 digits in STEP


def test_the_noisy_fit_script_prints_an_error_below_the_noise(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    status, out, err = _run([str(SCRIPTS / "noisy_fit.py")], tmp_path, capsys)
    assert status == 0, err
    residual = float(re.search(r"largest residual to the noisy points: (\S+)", out).group(1))
    noise = float(re.search(r"largest noise added: (\S+)", out).group(1))
    gap = float(re.search(r"largest distance from the noise-free arc: (\S+)", out).group(1))
    assert 0 < gap < noise and residual < 2 * noise     # least squares averages the noise out


def test_an_error_names_the_scripts_line_and_writes_nothing(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "bad.py"
    script.write_text('import knotwork\n\nknotwork.insert_knot("seed cubic", 0.3)\n'
                      'knotwork.insert_knot("seed cubic", 7.0)\n')
    status, out, err = _run([str(script), str(EXAMPLES / "seven-point-cubic.json"), "-o", "out.json"], tmp_path, capsys)
    assert status == 1
    assert "bad.py, line 4: ParameterError: value: must lie in the domain" in err
    assert 'knotwork.insert_knot("seed cubic", 7.0)' in err and "Traceback" not in err
    assert not (tmp_path / "out.json").exists()


def test_an_error_inside_a_function_names_the_line_in_the_script(tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "deep.py"
    script.write_text("import knotwork\n\ndef go():\n    knotwork.elevate_degree('no such curve')\n\ngo()\n")
    status, _, err = _run([str(script)], tmp_path, capsys)
    assert status == 1 and "deep.py, line 4: ObjectNameError: object: no object named 'no such curve'" in err


def test_a_syntax_error_names_its_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "syntax.py"
    script.write_text("import knotwork\nx = 1\nknotwork.names(\n")
    status, _, err = _run([str(script)], tmp_path, capsys)
    assert status == 1 and re.search(r"syntax.py, line 3: SyntaxError", err)


def test_the_output_is_the_design_the_script_leaves(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "edit.py"
    script.write_text("knotwork.insert_knot('seed cubic', 0.3, multiplicity=2)\nknotwork.reverse('seed cubic')\n")
    status, _, err = _run([str(script), str(EXAMPLES / "seven-point-cubic.json"), "-o", "out.json"], tmp_path, capsys)
    assert status == 0, err
    from core import insert_knot, reverse
    from core.design.model import Design

    start = load_design(EXAMPLES / "seven-point-cubic.json")
    obj = start.objects[0]
    expected = Design((obj.with_geometry(reverse(insert_knot(obj.curve, 0.3, times=2))),), start.camera,
                      start.description)
    assert (tmp_path / "out.json").read_text() == dumps(expected)


def test_a_bad_design_or_output_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    script = tmp_path / "nothing.py"
    script.write_text("pass\n")
    (tmp_path / "broken.json").write_text("{not json")
    assert _run([str(script), "broken.json"], tmp_path, capsys)[0] == 1
    assert _run([str(script), "-o", "out.step"], tmp_path, capsys)[0] == 2
    status, _, err = _run([str(tmp_path / "missing.py")], tmp_path, capsys)
    assert status == 1 and "missing.py: cannot read the script" in err


def test_knotwork_run_works_from_a_folder_with_no_display(tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    script = tmp_path / "batch.py"
    script.write_text("import sys\nknotwork.add_curve([(0, 0), (1, 1), (2, 0)], 2, name='arc')\n"
                      "print(knotwork.names(), 'PyQt6.QtWidgets' in sys.modules)\n")
    done = subprocess.run([sys.executable, "-m", "app.cli", "run", "batch.py", "-o", "arc.json"], cwd=tmp_path,
                          env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "['arc'] False" in done.stdout                       # no Qt widgets loaded for a script
    assert load_design(tmp_path / "arc.json").names() == ["arc"]
