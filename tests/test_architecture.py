"""The rooms keep their rules: core imports no GUI or VTK; the document and commands are pure Qt
model code; pyvista and VTK stay in the scene and interaction layers (and the window that hosts
the view)."""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GUI = {"PyQt6", "PySide6", "pyvista", "pyvistaqt", "vtk", "vtkmodules", "pyqtgraph"}
RENDER = {"pyvista", "pyvistaqt", "vtk", "vtkmodules"}


def imported_roots(path: Path) -> set[str]:
    tree = ast.parse(path.read_text())
    roots = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            roots |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            roots.add(node.module.split(".")[0])
    return roots


@pytest.mark.parametrize("path", sorted((ROOT / "core").rglob("*.py")), ids=lambda p: p.name)
def test_core_modules_import_no_gui_vtk_or_app(path: Path) -> None:
    assert not imported_roots(path) & (GUI | {"app"})


@pytest.mark.parametrize("name", ["document.py", "commands.py", "files.py", "object_edits.py", "messages.py"])
def test_model_modules_do_not_render(name: str) -> None:
    assert not imported_roots(ROOT / "app" / name) & RENDER


def test_render_libraries_only_in_scene_interaction_and_window() -> None:
    allowed = {"scene", "interaction"}
    for path in (ROOT / "app").rglob("*.py"):
        rel = path.relative_to(ROOT / "app")
        if rel.parts[0] in allowed or rel.name == "main_window.py":
            continue
        assert not imported_roots(path) & RENDER, f"{rel} imports a render library"


def test_files_stay_small() -> None:
    for path in list((ROOT / "core").rglob("*.py")) + list((ROOT / "app").rglob("*.py")):
        assert len(path.read_text().splitlines()) <= 420, f"{path} grew past ~400 lines"
