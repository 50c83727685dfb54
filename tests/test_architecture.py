"""The rooms keep their rules: core imports no GUI or VTK; the document and commands are pure Qt
model code; pyvista and VTK stay in the scene and interaction layers (and the window that hosts
the view)."""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GUI = {"PyQt6", "PySide6", "pyvista", "pyvistaqt", "vtk", "vtkmodules", "pyqtgraph"}
RENDER = {"pyvista", "pyvistaqt", "vtk", "vtkmodules"}


def _module_name(path: Path) -> str:
    return ".".join(path.relative_to(ROOT).with_suffix("").parts).removesuffix(".__init__")


def imported_modules(path: Path) -> set[str]:
    """Absolute names of everything ``path`` imports, relative imports resolved."""
    tree = ast.parse(path.read_text())
    package = _module_name(path).rsplit(".", 1)[0] if path.name != "__init__.py" else _module_name(path)
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            names.add(module)
            names |= {f"{module}.{alias.name}" for alias in node.names}
    return names


def imported_roots(path: Path) -> set[str]:
    return {name.split(".")[0] for name in imported_modules(path)}


def project_file(module: str) -> Path | None:
    base = ROOT.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.exists():
            return candidate
    return None


def reachable_roots(path: Path) -> set[str]:
    """External roots imported by ``path`` and, transitively, by the project modules it imports."""
    seen: set[Path] = set()
    roots: set[str] = set()
    stack = [path]
    while stack:
        current = stack.pop()
        if current in seen:
            continue
        seen.add(current)
        for name in imported_modules(current):
            local = project_file(name)
            if local is not None:
                stack.append(local)
            elif name.split(".")[0] not in ("core", "app"):
                roots.add(name.split(".")[0])
    return roots


@pytest.mark.parametrize("path", sorted((ROOT / "core").rglob("*.py")), ids=lambda p: p.name)
def test_core_modules_import_no_gui_vtk_or_app(path: Path) -> None:
    assert not imported_roots(path) & (GUI | {"app"})


@pytest.mark.parametrize("name", ["model/document.py", "model/commands.py", "files/controller.py",
                                  "edit/object_edits.py", "messages.py", "files/recovery.py",
                                  "operations/operations.py"])
def test_model_modules_do_not_render_even_through_what_they_import(name: str) -> None:
    assert not reachable_roots(ROOT / "app" / name) & RENDER


def test_relative_imports_are_followed() -> None:
    # the scene imports pyvista: a module importing the scene through "..scene" must be caught
    assert "pyvista" in reachable_roots(ROOT / "app" / "scene" / "document_scene.py")


def loaded_by(imports: str, modules: tuple[str, ...]) -> list[str]:
    """Which of ``modules`` a fresh interpreter has loaded after ``import <imports>``."""
    import subprocess
    import sys

    code = f"import sys, {imports}; print(sorted(m for m in {modules!r} if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    return list(ast.literal_eval(out.stdout))


def test_importing_the_model_loads_no_render_library() -> None:
    model = "core, app.model.document, app.model.commands, app.files.controller, app.operations.operations"
    assert loaded_by(model, ("pyvista", "pyvistaqt", "vtk", "vtkmodules")) == []


def test_starting_the_editor_loads_no_solver_it_does_not_need() -> None:
    """Start-up: the linear solvers are loaded with the first fit or projection;
    building the window does not import them (about 45 ms of a 1.5 s start)."""
    assert loaded_by("app.main_window", ("scipy.linalg", "scipy.sparse.linalg")) == []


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


#: the app's rooms, lowest first: a module may import its own room and the rooms below it
APP_LAYERS = {
    "model": 0, "messages": 0,
    "scene": 1,
    "panels": 2, "interaction": 2,
    "editor": 3, "actions": 3,
    "files": 4, "exchange": 4, "edit": 4, "operations": 4, "fit": 4, "overlays": 4, "gallery": 4, "view": 4,
    "help": 4, "profiling": 4, "selection": 4, "clipboard": 4, "memory": 4, "transform": 4, "modelling": 4,
    "results": 4, "inquiry": 4, "rebuild": 4, "trim": 4,
    "console": 4,
    "main_window": 5,
    "main": 6, "cli": 6,
}


def _room(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "app" else None


def app_imports() -> list[tuple[str, str, str]]:
    """(file, its room, the room it imports) for every import between the app's rooms."""
    out = []
    for path in (ROOT / "app").rglob("*.py"):
        rel = path.relative_to(ROOT / "app")
        here = rel.parts[0].removesuffix(".py")
        if here == "__init__":
            continue
        for name in imported_modules(path):
            there = _room(name)
            if there is not None and there in APP_LAYERS and there != here:
                out.append((str(rel), here, there))
    return out


def test_every_app_room_has_a_layer() -> None:
    rooms = {p.name.removesuffix(".py") for p in (ROOT / "app").iterdir()
             if p.name != "__init__.py" and (p.suffix == ".py" or (p / "__init__.py").exists())}
    assert rooms == set(APP_LAYERS)


def test_nothing_in_app_imports_upward() -> None:
    upward = [(f, there) for f, here, there in app_imports() if APP_LAYERS[there] > APP_LAYERS[here]]
    assert upward == []


def test_panels_and_interaction_do_not_import_each_other() -> None:
    crossing = [(f, there) for f, here, there in app_imports() if {here, there} == {"panels", "interaction"}]
    assert crossing == []


def test_features_import_the_context_and_never_the_window() -> None:
    """Only the entry points build the window; a feature gets the editor context."""
    importers = {f for f, _here, there in app_imports() if there == "main_window"}
    assert importers <= {"main.py", "cli.py"}


def test_at_most_ten_files_at_the_top_of_app_and_fifteen_at_the_top_of_core() -> None:
    assert len(list((ROOT / "app").glob("*.py"))) <= 10
    assert len(list((ROOT / "core").glob("*.py"))) <= 15


def test_few_questions_about_the_kind_of_an_object() -> None:
    """"Curve or surface?" is answered by the shared object face (its directions, points,
    geometry); isinstance on a model type stays only where a feature exists for one kind."""
    pattern = re.compile(r"isinstance\([^)]*\b(CurveObject|SurfaceObject|BSplineCurve|BSplineSurface)\b")
    count = sum(len(pattern.findall(p.read_text())) for p in (ROOT / "app").rglob("*.py"))
    assert count <= 15


INTERACTION = ROOT / "app" / "interaction"
DISPATCHER = "ViewTools"


def _defines_a_tool(path: Path) -> bool:
    """A tool file: a class with a ``name = "..."`` of its own (the tools' lookup name)."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ClassDef):
            for item in node.body:
                named = isinstance(item, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "name"
                                                            for t in item.targets)
                if named and isinstance(item.value, ast.Constant) and isinstance(item.value.value, str):
                    return True
    return False


TOOL_FILES = sorted(p for p in INTERACTION.glob("*.py") if p.name != "tool.py" and _defines_a_tool(p))


def test_every_gesture_is_a_tool_file() -> None:
    names = {p.stem for p in TOOL_FILES}
    assert {"point_drag", "proportional_drag", "curve_drag", "surface_drag", "band_select", "add_point",
            "point_pick", "gumball", "edit_points"} <= names


def test_nothing_outside_the_interaction_room_names_the_dispatcher() -> None:
    word = re.compile(rf"\b{DISPATCHER}\b")
    for path in (ROOT / "app").rglob("*.py"):
        if INTERACTION in path.parents:
            continue
        assert not word.search(path.read_text()), f"{path.relative_to(ROOT)} names the view's dispatcher"


@pytest.mark.parametrize("path", TOOL_FILES, ids=lambda p: p.name)
def test_tool_files_import_the_tool_protocol_and_never_another_tool_or_the_dispatcher(path: Path) -> None:
    imported = {name for name in imported_modules(path) if name.startswith("app.interaction.")}
    modules = {name.split(".")[2] for name in imported}
    bases = {m for m in modules if (INTERACTION / f"{m}.py").exists()
             and "app.interaction.tool" in imported_modules(INTERACTION / f"{m}.py")}
    assert "tool" in modules or bases          # directly, or through a shared base (on_object)
    others = {p.stem for p in TOOL_FILES} - {path.stem}
    assert not modules & (others | {"view_tools", "tools_by_name"}), modules & (others | {"view_tools"})
    rooms = {_room(name) for name in imported_modules(path)} - {None}
    assert rooms <= {"interaction", "scene", "model"}, rooms


def test_the_dispatcher_names_no_gesture() -> None:
    imported = {name.split(".")[2] for name in imported_modules(INTERACTION / "view_tools.py")
                if name.startswith("app.interaction.") and name.count(".") >= 2}
    assert not imported & {p.stem for p in TOOL_FILES}
    assert len((INTERACTION / "view_tools.py").read_text().splitlines()) <= 160


def test_no_interaction_file_over_250_lines() -> None:
    for path in INTERACTION.glob("*.py"):
        assert len(path.read_text().splitlines()) <= 250, f"{path.name} has grown past 250 lines"
