"""``knotwork export`` / ``knotwork import`` with STEP and IGES: a design comes back with the same
points, weights, knots and names; a hostile file is one refusal line and a failing exit status;
without OCP both commands name the package to install."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from app.cli import main
from core.design.io import load_design, save_design
from core.design.model import CurveObject, Design, SurfaceObject
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

ROOT = Path(__file__).resolve().parents[2]
BLOCK_OCP = '''import sys


class _NoOCP:
    """Stands for an environment without cadquery-ocp-novtk: 'import OCP' fails."""

    @staticmethod
    def find_spec(name, path=None, target=None):
        if name == "OCP" or name.startswith("OCP."):
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return None


sys.meta_path.insert(0, _NoOCP)
'''


def design() -> Design:
    rng = np.random.default_rng(24)
    return Design((
        CurveObject("rational clamped", BSplineCurve(rng.normal(size=(7, 3)), 3, None, rng.uniform(0.5, 2, 7))),
        CurveObject("closed", BSplineCurve(rng.normal(size=(6, 3)), 2, mode="closed")),
        CurveObject("given knots", BSplineCurve(rng.normal(size=(5, 3)), 2, [0, 0, 0, 0.3, 0.3, 1, 1, 1])),
        SurfaceObject("rational patch", BSplineSurface(rng.normal(size=(5, 4, 3)), (3, 2),
                                                       weights=rng.uniform(0.5, 2, (5, 4)))),
    ))


def knot_vectors(geometry: BSplineCurve | BSplineSurface) -> list[np.ndarray]:
    return list(geometry.knots) if isinstance(geometry, BSplineSurface) else [geometry.knots]


def run(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app.cli", *args], cwd=ROOT, capture_output=True, text=True,
                          env=env, timeout=300)


@pytest.mark.parametrize("suffix", [".step", ".igs"])
def test_export_then_import_gives_the_same_design(tmp_path: Path, suffix: str,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("OCP")
    original = design()
    if suffix == ".igs":        # OCCT's IGES reader clamps unclamped curves (same shape, other points)
        original = Design(tuple(o for o in original.objects if not isinstance(o, CurveObject)
                                or o.curve.mode == "clamped"))
    save_design(original, tmp_path / "in.json")
    assert main(["export", str(tmp_path / "in.json"), str(tmp_path / f"out{suffix}")]) == 0
    assert main(["import", str(tmp_path / f"out{suffix}"), str(tmp_path / "back.json")]) == 0
    assert f"({len(original.objects)} object(s) from" in capsys.readouterr().out
    back = load_design(tmp_path / "back.json")
    assert [o.name for o in back.objects] == [o.name for o in original.objects]
    for a, b in zip(original.objects, back.objects):
        x, y = (a.curve, b.curve) if isinstance(a, CurveObject) else (a.surface, b.surface)
        assert type(a) is type(b) and y.degree == x.degree and y.mode == x.mode
        assert np.array_equal(y.control_points, x.control_points)       # bit for bit: 17 digits written
        assert np.array_equal(y.weights, x.weights)
        assert len(knot_vectors(y)) == len(knot_vectors(x))
        assert all(np.array_equal(ky, kx) for ky, kx in zip(knot_vectors(y), knot_vectors(x)))


@pytest.mark.parametrize("content", [b"ISO-10303-21;\nHEADER;\n#1=FOO(", b"\x00\xff" * 40_000])
def test_a_hostile_file_is_one_line_and_a_failing_status(tmp_path: Path, content: bytes,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    pytest.importorskip("OCP")
    (tmp_path / "bad.step").write_bytes(content)
    status = main(["import", str(tmp_path / "bad.step"), str(tmp_path / "out.json")])
    err = capsys.readouterr().err
    assert status != 0 and not (tmp_path / "out.json").exists()
    assert err.count("\n") == 1 and err.startswith(f"knotwork import: {tmp_path / 'bad.step'}: ")
    assert "Traceback" not in err


def test_the_command_on_a_hostile_file(tmp_path: Path) -> None:
    pytest.importorskip("OCP")
    (tmp_path / "bad.igs").write_bytes(np.random.default_rng(3).integers(0, 256, 100_000, dtype=np.uint8).tobytes())
    proc = run("import", str(tmp_path / "bad.igs"), str(tmp_path / "out.json"))
    assert proc.returncode != 0 and proc.stdout == ""
    assert proc.stderr.count("\n") == 1 and "bad.igs" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("suffix", [".step", ".iges"])
def test_without_ocp_the_commands_name_the_package(tmp_path: Path, suffix: str) -> None:
    (tmp_path / "site").mkdir()
    (tmp_path / "site" / "sitecustomize.py").write_text(BLOCK_OCP)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path / "site"), str(ROOT)]))
    probe = subprocess.run([sys.executable, "-c", "import OCP"], env=env, capture_output=True, text=True)
    assert probe.returncode != 0 and "No module named 'OCP'" in probe.stderr       # the simulation holds
    save_design(design(), tmp_path / "in.json")
    (tmp_path / f"in{suffix}").write_text("ISO-10303-21;\n")
    for args in (("export", str(tmp_path / "in.json"), str(tmp_path / f"out{suffix}")),
                 ("import", str(tmp_path / f"in{suffix}"), str(tmp_path / "back.json"))):
        proc = run(*args, env=env)
        assert proc.returncode != 0 and "Traceback" not in proc.stderr
        assert proc.stderr.count("\n") == 1
        assert "cadquery-ocp-novtk" in proc.stderr and "pip install 'knotwork[step]'" in proc.stderr
    assert not (tmp_path / f"out{suffix}").exists() and not (tmp_path / "back.json").exists()
