"""Interactive speed as a person feels it: real X events into the real editor.

For each design the editor is started as its own process (``python -m app.cli FILE``) with
``KNOTWORK_PROFILE`` set, so that it logs every frame, drag step and mouse move it receives
(``app/profiling.py``). xdotool then presses on a control point, moves in a circle at ~100 Hz,
releases, and does the same on empty space to rotate the camera. The figures come from the
editor's own log: frames per second, frame intervals, render and move-handler times, moves
handled / received / sent, start to first frame, and how soon full quality is back after the
release. Every design runs twice: with the level of detail (cheap frames while a button is
down) and with ``KNOTWORK_FULL_QUALITY=1``.

Run: ``.venv/bin/python benchmarks/bench_drag.py [--seconds 3]`` (``make bench``). It uses the
display in ``DISPLAY`` or starts Xvfb on :92, and installs xdotool with apt-get when missing
(as root). The numbers are only as quiet as the machine: the load average is printed with them.

Start-up is measured as a user meets it: with the editor's bytecode compiled, as ``pip install``
leaves a wheel and as Python leaves a checkout after its first run. Machines that set
``PYTHONDONTWRITEBYTECODE`` (these do) would otherwise compile every module of ``app/`` and
``core/`` on every start (about 170 ms here); ``--no-bytecode`` measures that case.
"""
from __future__ import annotations

import argparse
import compileall
import os
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
DISPLAY = ":92"
WINDOW_SIZE = (1400, 900)
RATE_HZ = 100
RADIUS = 40


@dataclass
class Case:
    name: str
    path: Path
    point: np.ndarray           # world position of the control point to drag
    on_object: np.ndarray       # a point of the curve or surface between control points
    centre: np.ndarray          # the centre of the control points' bounding box (the gumball's)


def make_designs(folder: Path, hide_points: bool = False) -> list[Case]:
    """The seven-point example plus large designs generated with core (10 samples per curve span,
    6 per surface span, as in bench_editor.py). ``hide_points``: the large designs hide their
    control points and polygon, as a user does to drag a dense curve by its shape (a press within
    the picker's reach of a shown control point drags that point)."""
    from core import BSplineCurve
    from core.construct.conics import flat_grid
    from core.design.io import load_design, save_design
    from core.design.model import CurveDisplay, CurveObject, Design, SurfaceDisplay, SurfaceObject

    seven = ROOT / "resources" / "examples" / "seven-point-cubic.json"
    seven_curve = load_design(seven).objects[0].curve           # type: ignore[union-attr]
    cases = [Case("seven-point cubic", seven, pad3(seven_curve.control_points[3]),
                  pad3(seven_curve.evaluate([0.43])[0]), centre_of(pad3(seven_curve.control_points)))]
    for n in (1000, 10_000):
        t = np.linspace(0, 20 * np.pi, n)
        points = np.column_stack([t, np.sin(t) * 3, np.zeros_like(t)])
        path = folder / f"curve-{n}.json"
        curve = BSplineCurve(points, 3)
        display = CurveDisplay(samples_per_span=10, show_points=not hide_points, show_polygon=not hide_points)
        save_design(Design((CurveObject(f"curve {n}", curve, display),)), path, backup=False)
        lo, hi = curve.domain
        cases.append(Case(f"{n}-point cubic", path, points[n // 2], curve.evaluate([lo + 0.5017 * (hi - lo)])[0],
                          centre_of(points)))
    for n in (40, 100):
        grid = flat_grid(n, n, (3, 3), float(n))
        net = grid.control_net.copy()
        net[..., 2] = np.sin(net[..., 0] / 4) * np.cos(net[..., 1] / 5) * 3
        path = folder / f"net-{n}.json"
        save_design(Design((SurfaceObject(f"net {n}x{n}", grid.with_control_net(net),
                                          SurfaceDisplay(samples_per_span=6, show_points=not hide_points,
                                                         show_net=not hide_points)),)), path, backup=False)
        surface = grid.with_control_net(net)
        (u0, u1), (v0, v1) = surface.domain
        on = surface.evaluate([u0 + 0.507 * (u1 - u0)], [v0 + 0.493 * (v1 - v0)])[0, 0]
        cases.append(Case(f"{n}x{n} bicubic net", path, net[n // 2, n // 2], on, centre_of(net.reshape(-1, 3))))
    return cases


def pad3(points: np.ndarray) -> np.ndarray:
    points = np.asarray(points, float)
    return np.concatenate([points, np.zeros(points.shape[:-1] + (3 - points.shape[-1],))], axis=-1)


def centre_of(points: np.ndarray) -> np.ndarray:
    return 0.5 * (points.min(axis=0) + points.max(axis=0))


# ---------------------------------------------------------------------------------- environment
def ensure_xdotool() -> None:
    if shutil.which("xdotool"):
        return
    if os.geteuid() != 0:
        raise SystemExit("bench_drag needs xdotool: sudo apt-get install -y xdotool")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    if subprocess.call(["apt-get", "install", "-y", "-q", "xdotool"], env=env) != 0:
        subprocess.check_call(["apt-get", "update", "-q"], env=env)
        subprocess.check_call(["apt-get", "install", "-y", "-q", "xdotool"], env=env)


def ensure_display() -> subprocess.Popen | None:
    """Use DISPLAY if set; else Xvfb on :92 (started here unless one already runs there)."""
    if os.environ.get("DISPLAY"):
        return None
    os.environ["DISPLAY"] = DISPLAY
    if Path(f"/tmp/.X11-unix/X{DISPLAY[1:]}").exists() and subprocess.run(
            ["pgrep", "-f", f"Xvfb {DISPLAY}( |$)"], stdout=subprocess.DEVNULL).returncode == 0:
        return None                                     # a live server (not a stale socket)
    server = subprocess.Popen(["Xvfb", DISPLAY, "-screen", "0", "1600x1200x24", "-nolisten", "tcp"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1.0)
    return server


def xdotool(*args: object) -> None:
    subprocess.run(["xdotool", *map(str, args)], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


# ---------------------------------------------------------------------------------- the editor log
def read_log(path: Path) -> list[list[str]]:
    return [line.split() for line in path.read_text().splitlines()] if path.exists() else []


def wait_for(path: Path, ready, timeout: float = 60.0, must: bool = True) -> list[list[str]]:  # type: ignore[no-untyped-def]
    """The log once ``ready(lines)`` holds; after ``timeout`` an error, or the log as it is."""
    deadline = time.time() + timeout
    while True:
        lines = read_log(path)
        if ready(lines) or (time.time() > deadline and not must):
            return lines
        if time.time() > deadline:
            raise SystemExit(f"the editor did not get ready in {timeout:.0f} s (log {path})")
        time.sleep(0.05)


def to_screen(view: list[str], world: np.ndarray) -> tuple[int, int]:
    """Screen pixel of a world point, from a ``view`` log line (see app/profiling.py)."""
    x, y, width, height, ratio = map(float, view[3:8])
    matrix = np.array(view[8:24], float).reshape(4, 4)
    h = matrix @ np.append(world, 1.0)
    ndc = h[:2] / h[3]
    dx, dy = (ndc[0] + 1) * 0.5 * width, (ndc[1] + 1) * 0.5 * height
    return int(round(x + dx / ratio)), int(round(y + (height - dy) / ratio))


def circle(centre: tuple[int, int], seconds: float) -> list[tuple[int, int]]:
    """Points of a circle through ``centre`` (it starts there), one turn per second."""
    k = np.arange(1, int(seconds * RATE_HZ) + 1)
    angle = 2 * np.pi * k / RATE_HZ
    x = centre[0] + RADIUS * (np.cos(angle) - 1)
    y = centre[1] + RADIUS * np.sin(angle)
    return list(zip(np.rint(x).astype(int), np.rint(y).astype(int)))


def gesture(start: tuple[int, int], seconds: float) -> tuple[float, float, int, float]:
    """Press at ``start``, circle at ~100 Hz (one xdotool process), release;
    (moves began, moves ended, moves sent, released)."""
    xdotool("mousemove", *start, "sleep", 0.15, "mousedown", 1)
    moves = circle(start, seconds)
    chain: list[object] = []
    for x, y in moves:
        chain += ["mousemove", x, y, "sleep", 1.0 / RATE_HZ]
    began = time.time()
    xdotool(*chain)
    ended = time.time()
    xdotool("mouseup", 1)
    return began, ended, len(moves), time.time()


# ---------------------------------------------------------------------------------- figures
def gesture_figures(lines: list[list[str]], began: float, ended: float, sent: int) -> dict[str, float]:
    def between(kind: str) -> np.ndarray:
        rows = [(float(r[1]), float(r[2])) for r in lines if r[0] == kind and began <= float(r[1]) <= ended]
        return np.array(rows).reshape(-1, 2)

    renders, moves = between("render"), between("move")
    intervals = np.diff(renders[:, 0]) * 1e3
    return {"fps": len(renders) / (ended - began),
            "interval": float(np.median(intervals)) if intervals.size else np.nan,
            "p95": float(np.percentile(intervals, 95)) if intervals.size else np.nan,
            "render": float(np.median(renders[:, 1])) * 1e3 if len(renders) else np.nan,
            "move": float(np.median(moves[:, 1])) * 1e3 if len(moves) else np.nan,
            "handled": len(moves), "received": len(between("mouse")), "sent": sent}


def restore_delay(lines: list[list[str]], released: float) -> float:
    """ms from the release to the first full-quality frame after it."""
    full = [float(r[1]) for r in lines if r[0] == "render" and r[3] == "1" and float(r[1]) > released]
    return (min(full) - released) * 1e3 if full else np.nan


def compile_bytecode() -> None:
    """Compile app/ and core/ as pip does when it installs the wheel."""
    for package in ("app", "core"):
        compileall.compile_dir(str(ROOT / package), quiet=1)


def remove_bytecode() -> None:
    """Remove the compiled bytecode of app/ and core/ (build output, ignored by git); the
    installed libraries keep theirs."""
    for package in ("app", "core"):
        for cache in (ROOT / package).rglob("__pycache__"):
            shutil.rmtree(cache)


def along_x(view: list[str], world: np.ndarray, pixels: float) -> tuple[int, int]:
    """The screen pixel ``pixels`` from ``world`` along the projected world X axis (on the
    gumball's X arrow, short of its scale box)."""
    a, b = np.array(to_screen(view, world), float), np.array(to_screen(view, world + np.array([1e-3, 0, 0])), float)
    step = (b - a) / max(float(np.linalg.norm(b - a)), 1e-9)
    p = a + pixels * step
    return int(round(p[0])), int(round(p[1]))


def prepare(gesture_kind: str, case: Case, view: list[str], window_id: str) -> tuple[int, int]:
    """Set the editor up for the gesture (keys as a user types them) and say where to press."""
    if gesture_kind == "point":
        return to_screen(view, case.point)
    if gesture_kind == "curve":
        if "net" in case.name:                              # Surface › Drag by a Point on It
            xdotool("mousemove", *to_screen(view, case.on_object), "click", 1)
            xdotool("key", "--window", window_id, "ctrl+shift+u")
            time.sleep(0.3)
        return to_screen(view, case.on_object)
    xdotool("mousemove", *to_screen(view, case.point), "click", 1)      # the object current, focus
    xdotool("key", "--window", window_id, "ctrl+a", "ctrl+shift+g")
    time.sleep(0.5)
    return along_x(view, case.centre, 18.0)


def measure(case: Case, full_quality: bool, seconds: float, scratch: Path,
            gesture_kind: str = "point") -> dict[str, float]:
    log = scratch / f"{case.path.stem}-{int(full_quality)}-{gesture_kind}.log"
    home = Path(tempfile.mkdtemp(dir=scratch))                 # own settings, no recovery prompt
    env = dict(os.environ, KNOTWORK_PROFILE=str(log), QT_QPA_PLATFORM="xcb", XDG_DATA_HOME=str(home),
               XDG_CONFIG_HOME=str(home), KNOTWORK_FULL_QUALITY="1" if full_quality else "0")
    launched = time.time()
    editor = subprocess.Popen([sys.executable, "-m", "app.cli", str(case.path)], cwd=ROOT, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        lines = wait_for(log, lambda ls: any(r[0] == "render" for r in ls))
        first_frame = min(float(r[1]) for r in lines if r[0] == "render") - launched
        window_at = next(float(r[1]) for r in lines if r[0] == "window") - launched
        window_id = subprocess.check_output(["xdotool", "search", "--sync", "--pid", str(editor.pid),
                                             "--name", "Knotwork"]).split()[0]
        xdotool("windowsize", window_id.decode(), *WINDOW_SIZE, "windowmove", window_id.decode(), 0, 0)
        time.sleep(0.8)                                         # the resize and its frame
        view = [r for r in read_log(log) if r[0] == "view"][-1]
        began, ended, sent, released = gesture(prepare(gesture_kind, case, view, window_id.decode()), seconds)
        lines = wait_for(log, lambda ls: not np.isnan(restore_delay(ls, released)),
                         timeout=5.0, must=False)
        out = gesture_figures(lines, began, ended, sent)
        out.update(first_frame=first_frame * 1e3, window=window_at * 1e3, restore=restore_delay(lines, released))
        corner = (int(float(view[3])) + 60, int(float(view[4])) + 60)   # empty space: the camera turns
        began, ended, sent, _ = gesture(corner, seconds * 2 / 3)
        time.sleep(0.3)
        camera = gesture_figures(read_log(log), began, ended, sent)
        out.update(camera_fps=camera["fps"], camera_render=camera["render"])
        return out
    finally:
        editor.kill()
        editor.wait()


def print_table(rows: list[tuple[str, str, dict[str, float]]]) -> None:
    head = (f"{'design':20} {'quality':8} {'window':>7} {'1st frame':>9} {'fps':>6} {'median':>7} {'p95':>7} "
            f"{'render':>7} {'move':>6} {'handled/recv/sent':>17} {'full back':>9} {'cam fps':>7} {'cam rnd':>7}")
    print(head)
    print("-" * len(head))
    for name, quality, f in rows:
        counts = f"{f['handled']}/{f['received']}/{f['sent']}"
        print(f"{name:20} {quality:8} {f['window']:5.0f}ms {f['first_frame']:7.0f}ms {f['fps']:6.1f} "
              f"{f['interval']:5.1f}ms {f['p95']:5.1f}ms {f['render']:5.1f}ms {f['move']:4.1f}ms {counts:>17} "
              f"{f['restore']:7.0f}ms "
              f"{f['camera_fps']:7.1f} {f['camera_render']:5.1f}ms")
    print("window / 1st frame: process start -> main window built (imports) / first frame drawn;\n"
          "median / p95: interval between frames during the drag; render: one frame; move: the drag handler;\n"
          "handled/recv/sent: drag steps handled / mouse moves Qt delivered / moves xdotool sent;\n"
          "full back: release -> first full-quality frame; cam: the same circle on empty space (rotation).")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="length of each drag (default 3)")
    parser.add_argument("--only", default="", help="run only designs whose name contains this")
    parser.add_argument("--gesture", default="point", choices=("point", "curve", "gumball"),
                        help="drag a control point (default), a point on the curve / surface, or the gumball")
    parser.add_argument("--no-bytecode", action="store_true",
                        help="start the editor without compiled bytecode (compiles every module each start)")
    args = parser.parse_args()
    if args.no_bytecode:
        os.environ["PYTHONDONTWRITEBYTECODE"] = "1"
        remove_bytecode()
    else:
        compile_bytecode()
    ensure_xdotool()
    server = ensure_display()
    print(f"bench_drag on {os.environ['DISPLAY']}, window {WINDOW_SIZE[0]}x{WINDOW_SIZE[1]}, "
          f"circle of {RADIUS} px at {RATE_HZ} Hz for {args.seconds:g} s; gesture {args.gesture}; "
          f"bytecode {'compiled at each start' if args.no_bytecode else 'compiled once'}; load: "
          + subprocess.check_output(["uptime"], text=True).strip())
    rows = []
    try:
        with tempfile.TemporaryDirectory() as folder:
            scratch = Path(folder)
            for case in make_designs(scratch, hide_points=args.gesture == "curve"):
                if args.only not in case.name:
                    continue
                for full in (False, True):
                    rows.append((case.name, "full" if full else "LOD", measure(case, full, args.seconds, scratch,
                                                                                 args.gesture)))
                    print(f"  {case.name}, {rows[-1][1]}: done", file=sys.stderr)
    finally:
        if server is not None:
            server.terminate()
    print_table(rows)


if __name__ == "__main__":
    main()
