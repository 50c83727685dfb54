"""STEP and IGES files OCCT itself wrote are imported as what they hold; hostile files end in one
ExchangeError line (the reader runs in a worker process) and the caller's process stays up."""
from __future__ import annotations

import builtins
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from core.design.io import design_to_dict
from core.design.model import CurveObject, Design, SurfaceObject
from core.exchange import ExchangeError, MissingLibraryError, export_design, import_design
from core.exchange.occt_reader import import_occt
from core.exchange.occt_worker import run_in_worker
from core.geometry.curve import BSplineCurve

pytestmark = pytest.mark.slow          # over ~10 s each: left out of `make check`

pytest.importorskip("OCP")
DATA = Path(__file__).resolve().parents[1] / "data" / "occt"
METHODS = [m for m in ("fork", "forkserver", "spawn") if m in __import__("multiprocessing").get_all_start_methods()]


@pytest.mark.parametrize("suffix", [".step", ".igs"])
def test_files_written_by_occt_import_as_what_they_hold(suffix: str) -> None:
    line, skipped = import_design(DATA / f"line{suffix}")
    assert skipped == ()
    (obj,) = line.objects
    assert isinstance(obj, CurveObject) and obj.curve.degree == 1
    np.testing.assert_allclose(obj.curve.evaluate(np.array(obj.curve.domain)), [[0, 0, 0], [3, 4, 0]], atol=1e-12)

    circle, skipped = import_design(DATA / f"circle{suffix}")
    assert skipped == ()
    curve = circle.objects[0].curve
    assert curve.degree == 2 and curve.is_rational
    points = curve.evaluate(np.linspace(*curve.domain, 101))
    np.testing.assert_allclose(np.linalg.norm(points - [1, 2, 3], axis=1), 2.0, rtol=1e-12)   # exact conic
    np.testing.assert_allclose(points[:, 2], 3.0, atol=1e-12)

    cylinder, skipped = import_design(DATA / f"cylinder{suffix}")
    surface = cylinder.objects[0].surface
    # its one wire runs along the (seamed) domain's edges: a whole surface, nothing dropped
    assert skipped == () and type(cylinder.objects[0]).__name__ == "SurfaceObject"
    (u0, u1), (v0, v1) = surface.domain
    grid = surface.evaluate(np.linspace(u0, u1, 37), np.linspace(v0, v1, 5))
    np.testing.assert_allclose(np.hypot(grid[..., 0], grid[..., 1]), 1.5, rtol=1e-12)
    assert grid[..., 2].min() == pytest.approx(0.0, abs=1e-12) and grid[..., 2].max() == pytest.approx(2.0)

    patch, skipped = import_design(DATA / f"bspline{suffix}")
    assert skipped == ()
    net = patch.objects[0].surface.control_net
    i, j = np.meshgrid(np.arange(4), np.arange(4), indexing="ij")
    assert np.array_equal(net, np.stack([i, j, (i - 1.5) * (j - 1.5)], axis=-1).astype(float))


def one_line(exc: pytest.ExceptionInfo[ExchangeError]) -> str:
    text = str(exc.value)
    assert "\n" not in text
    return text


def exported_step(tmp_path: Path) -> Path:
    curve = BSplineCurve(np.random.default_rng(0).normal(size=(6, 3)), 3)
    export_design(Design((CurveObject("c", curve),)), tmp_path / "c.step")
    return tmp_path / "c.step"


def test_truncated_step_and_binary_garbage(tmp_path: Path) -> None:
    text = exported_step(tmp_path).read_bytes()
    (tmp_path / "t.step").write_bytes(text[: len(text) // 2])
    result = None
    try:
        result = import_design(tmp_path / "t.step")
    except ExchangeError as exc:
        assert "\n" not in str(exc)
    if result is not None:                     # OCCT may recover the entities before the cut
        assert len(result.design.objects) <= 1
    (tmp_path / "g.step").write_bytes(np.random.default_rng(1).integers(0, 256, 200_000, dtype=np.uint8).tobytes())
    with pytest.raises(ExchangeError) as exc:
        import_design(tmp_path / "g.step")
    assert "g.step" in one_line(exc)
    (tmp_path / "g.igs").write_bytes(b"\x00\xff" * 50_000)
    with pytest.raises(ExchangeError) as exc:
        import_design(tmp_path / "g.igs")
    one_line(exc)


def test_nan_coordinates_are_skipped_and_listed(tmp_path: Path) -> None:
    text = exported_step(tmp_path).read_text()
    (tmp_path / "nan.step").write_text(text.replace("CARTESIAN_POINT('',(", "CARTESIAN_POINT('',(NAN,", 3))
    design, skipped = import_design(tmp_path / "nan.step")
    assert design.objects == ()
    assert skipped == (("c", "control_points[0]: coordinates must be finite, got [nan, nan, nan]"),)


def test_coordinates_past_the_design_limits_are_skipped_and_listed(tmp_path: Path) -> None:
    text = exported_step(tmp_path).read_text()
    (tmp_path / "huge.step").write_text(text.replace("CARTESIAN_POINT('',(", "CARTESIAN_POINT('',(1.E300,", 6))
    design, skipped = import_design(tmp_path / "huge.step")
    assert design.objects == () and len(skipped) == 1
    name, why = skipped[0]
    # refused by the engine's overflow rule (|x| w <= 1e300) or by the file limit (1e40), whichever comes first
    assert name == "c" and ("must be at most 1e+40" in why or "must be at most 1e+300" in why) and "\n" not in why


def test_a_decreasing_knot_vector_is_refused_naming_the_file(tmp_path: Path) -> None:
    text = exported_step(tmp_path).read_text()
    knots = text[text.index("B_SPLINE_CURVE_WITH_KNOTS"):]
    start = knots.index("),(", knots.index(".F.")) + 3
    values = knots[start:knots.index(")", start)]          # the distinct knots, 0 ... 1
    backwards = ",".join(reversed(values.split(",")))
    assert backwards != values
    (tmp_path / "dec.step").write_text(text.replace(values, backwards))
    with pytest.raises(ExchangeError) as exc:
        import_design(tmp_path / "dec.step")
    assert one_line(exc) == f"{tmp_path / 'dec.step'}: OpenCASCADE translated none of the STEP file's shapes"


def test_a_script_without_a_main_guard_can_import(tmp_path: Path) -> None:
    """The worker must not re-run the caller's script (multiprocessing would, for forkserver/spawn)."""
    path = exported_step(tmp_path)
    script = tmp_path / "script.py"
    script.write_text("from pathlib import Path\nfrom core.exchange import import_design\n"
                      f"design, skipped = import_design(Path({str(path)!r}))\n"
                      "print('objects', len(design.objects), 'runs', 1)\n")
    root = Path(__file__).resolve().parents[2]
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=300,
                          env=dict(os.environ, PYTHONPATH=str(root)))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("objects 1 runs 1") == 1 and "Traceback" not in proc.stderr


def test_hundred_thousand_entities(tmp_path: Path) -> None:
    text = exported_step(tmp_path).read_text()
    head, tail = text.split("ENDSEC;\nEND-ISO-10303-21;")[0], "ENDSEC;\nEND-ISO-10303-21;\n"
    extra = "".join(f"#{100000 + i} = CARTESIAN_POINT('',({i}.,0.,0.));\n" for i in range(100_000))
    (tmp_path / "many.step").write_text(head + extra + tail)
    try:
        design, _ = import_design(tmp_path / "many.step")
        assert len(design.objects) == 1
    except ExchangeError as exc:
        assert "\n" not in str(exc)


@pytest.mark.parametrize("method", METHODS)
def test_an_endless_read_is_stopped_at_the_time_limit(method: str) -> None:
    with pytest.raises(ExchangeError) as exc:
        run_in_worker(time.sleep, (60,), 0.5, 2**30, "STEP", method)
    assert "longer than 0.5 s" in one_line(exc)


@pytest.mark.parametrize("method", METHODS)
def test_a_crashing_reader_is_one_line_and_this_process_stays_up(method: str) -> None:
    with pytest.raises(ExchangeError) as exc:
        run_in_worker(os.abort, (), 60, 2**30, "STEP", method)
    assert "reader stopped (signal 6" in one_line(exc)
    with pytest.raises(ExchangeError) as exc:      # a Python error in the worker: its one line, no traceback
        run_in_worker(int, ("x",), 60, 2**30, "STEP", method)
    assert one_line(exc) == "the reader failed: ValueError: invalid literal for int() with base 10: 'x'"


def test_the_worker_runs_under_the_memory_limit() -> None:
    # 16 GiB of address space, never touched: refused under a 1 GiB limit (a forked worker runs the lambda)
    with pytest.raises(ExchangeError) as exc:
        run_in_worker(lambda: np.empty(2**31).size, (), 60, 2**30, "STEP", "fork")
    assert one_line(exc) == "out of memory"
    assert run_in_worker(lambda: np.empty(2**20).size, (), 60, 2**30, "STEP", "fork") == 2**20


def test_a_crash_inside_the_read_names_the_file(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import core.exchange.occt_reader as reader

    monkeypatch.setattr(reader, "read_file", lambda path, fmt: os.abort())      # a forked worker runs this
    path = exported_step(tmp_path)
    with pytest.raises(ExchangeError) as exc:
        import_occt(path, "step", method="fork")
    assert one_line(exc).startswith(f"{path}: the STEP reader stopped (signal 6")


@pytest.mark.parametrize("method", METHODS)
def test_every_start_method_reads_the_same(tmp_path: Path, method: str) -> None:
    path = exported_step(tmp_path)
    design, skipped = import_occt(path, "step", method=method)
    reference, _ = import_design(path)
    assert skipped == () and design_to_dict(design) == design_to_dict(reference)


@pytest.mark.parametrize("suffix", [".step", ".igs"])
def test_without_ocp_the_formats_name_the_package(tmp_path: Path, monkeypatch: pytest.MonkeyPatch, suffix: str) -> None:
    real = builtins.__import__

    def no_ocp(name: str, *args: object, **kwargs: object) -> object:
        if name == "OCP" or name.startswith("OCP."):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_ocp)
    design = Design((SurfaceObject("s", __import__("core.geometry.surface", fromlist=["x"]).BSplineSurface(
        np.random.default_rng(0).normal(size=(3, 3, 3)), 1)),))
    for call in (lambda: export_design(design, tmp_path / f"x{suffix}"), lambda: import_design(DATA / f"line{suffix}")):
        with pytest.raises(MissingLibraryError) as exc:
            call()
        assert "cadquery-ocp-novtk" in one_line(exc) and "knotwork[step]" in str(exc.value)
