"""The program works when installed from its wheel, not only from the checkout.

The slow test builds the wheel (offline: ``--no-build-isolation`` with the test extra's
setuptools), installs it with ``--no-deps`` into a fresh venv that borrows the running venv's
packages through a ``.pth`` line (so nothing is downloaded and the checkout is not on the path),
and runs ``knotwork validate``, ``info``, ``render``, ``export`` and the editor's start-up from a
temporary folder.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text())
SHIPPED = ("schema/knotwork-design.schema.json", "examples/helix.json", "icons/knotwork.svg")


def package_folders() -> set[str]:
    return {".".join(init.parent.relative_to(ROOT).parts)
            for top in ("core", "app", "knotwork") for init in (ROOT / top).rglob("__init__.py")}


def test_every_package_folder_is_listed_for_the_wheel() -> None:
    listed = set(PYPROJECT["tool"]["setuptools"]["packages"])
    data = {name for name in listed if name.startswith("core.resource_files.")}
    assert package_folders() == listed - data
    assert {name.rsplit(".", 1)[1] for name in data} == {"schema", "examples", "icons", "scripts", "docs"}


def test_resources_are_mapped_into_core_and_the_helper_finds_them_in_the_checkout() -> None:
    from core.design.resources import ResourceError, resource

    assert PYPROJECT["tool"]["setuptools"]["package-dir"]["core.resource_files"] == "resources"
    for name in SHIPPED:
        assert resource(*name.split("/")) == ROOT / "resources" / name
    with pytest.raises(ResourceError, match="examples/no-such.json"):
        resource("examples", "no-such.json")


def _run(cmd: list[str], cwd: Path, env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    result = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=240)
    assert result.returncode == 0, f"{cmd}: {result.stdout}\n{result.stderr}"
    return result


def _build_wheel(tmp: Path, env: dict[str, str]) -> Path:
    """Wheel from a copy of the sources (the build must not leave build/ in the checkout)."""
    src = tmp / "src"
    ignore = shutil.ignore_patterns("__pycache__", "*.egg-info", "screenshots")
    for name in ("core", "app", "knotwork", "resources", "docs"):
        shutil.copytree(ROOT / name, src / name, ignore=ignore)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(ROOT / name, src / name)
    _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
          "-w", str(tmp / "dist"), str(src)], tmp, env)
    return next((tmp / "dist").glob("knotwork-*.whl"))


def _fresh_venv(tmp: Path, wheel: Path, env: dict[str, str]) -> Path:
    venv = tmp / "venv"
    _run([sys.executable, "-m", "venv", "--without-pip", str(venv)], tmp, env)
    python = venv / "bin" / "python"
    site = Path(_run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                     tmp, env).stdout.strip())
    # A plain path line: the borrowed folder's own .pth files (the editable checkout) are not run.
    borrowed = {sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]}
    (site / "borrowed-dependencies.pth").write_text("\n".join(sorted(borrowed)) + "\n")
    _run([sys.executable, "-m", "pip", "--python", str(python), "install", "--no-deps", "-q", str(wheel)],
         tmp, env)
    return venv


EDITOR_START = """
import sys
from PyQt6.QtCore import QTimer
from PyQt6.QtWidgets import QApplication
from app.main import run_editor
qt = QApplication(sys.argv[:1])
def report():
    shown = [w for w in qt.topLevelWidgets() if w.isVisible() and w.windowTitle()]
    print("editor:", [w.windowTitle() for w in shown], "icon:", not shown[0].windowIcon().isNull())
    qt.quit()
QTimer.singleShot(0, report)
raise SystemExit(run_editor(None))
"""


@pytest.mark.packaging
def test_installed_wheel_validates_renders_and_starts_the_editor(tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}
    env.update(HOME=str(tmp_path / "home"), XDG_DATA_HOME=str(tmp_path / "home" / "data"),
               QT_QPA_PLATFORM="xcb", PIP_DISABLE_PIP_VERSION_CHECK="1")
    wheel = _build_wheel(tmp_path, env)
    venv = _fresh_venv(tmp_path, wheel, env)
    work = tmp_path / "elsewhere"
    work.mkdir()
    python, knotwork = str(venv / "bin" / "python"), str(venv / "bin" / "knotwork")

    where = _run([python, "-c", "import core, app.main; from core.design.resources import resource; "
                  "print(core.__file__); print(app.main.EXAMPLES)"], work, env).stdout.split()
    assert all(Path(p).is_relative_to(venv) for p in where), where
    example = Path(where[1]) / "helix.json"
    assert example.parent.name == "examples" and example.is_file()

    assert ": ok" in _run([knotwork, "validate", str(example)], work, env).stdout
    assert "curve, degree" in _run([knotwork, "info", str(example)], work, env).stdout
    _run([knotwork, "render", str(example), "-o", "helix.png", "--size", "64x48"], work, env)
    assert (work / "helix.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"

    _run([knotwork, "export", str(example), "helix.svg"], work, env)
    assert (work / "helix.svg").read_text().startswith("<?xml")

    started = _run([python, "-c", EDITOR_START], work, env).stdout
    assert "editor: ['" in started and "icon: True" in started, started
