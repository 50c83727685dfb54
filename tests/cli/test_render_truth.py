"""``knotwork render`` never writes a blank image and says it wrote the design: a design it
cannot show (every object narrower than a pixel of the framed image, or an image equal to the
empty view) exits 1 with the reason in one line and writes nothing; an object too small beside
the others is named in a note."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from app.cli import main
from app.scene.drawn_check import NothingDrawn, scale_notes, too_small
from core.design.io import save_design
from core.design.model import CurveObject, Design, SurfaceDisplay, SurfaceObject
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

HOSTILE = Path(__file__).resolve().parents[1] / "data" / "hostile"
BLANK = HOSTILE / "design-1e16-surface-blank-render.json"


def patch(scale: float, offset: float = 0.0) -> BSplineSurface:
    i, j = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    return BSplineSurface(np.stack([i, j, 0.1 * i * j], axis=-1) * scale + offset, 3)


def test_the_blank_render_design_is_refused_in_one_line_and_writes_nothing(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "blank.png"
    assert main(["render", str(BLANK), "-o", str(out), "--size", "400x300"]) == 1
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and str(BLANK) in err and "nothing drawn" in err and "1e+16" in err
    assert "internal error" not in err and not out.exists()


def test_the_blank_design_is_refused_in_a_batch_and_the_others_drawn(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = tmp_path / "good.json"
    save_design(Design((SurfaceObject("patch", patch(1.0)),)), good)
    folder = tmp_path / "out"
    folder.mkdir()
    assert main(["render", str(BLANK), str(good), "--out", str(folder), "--size", "200x150"]) == 1
    err = capsys.readouterr().err
    assert "nothing drawn" in err and "internal error" not in err
    assert sorted(p.name for p in folder.iterdir()) == ["good.png"]


def test_a_tiny_object_beside_a_large_one_is_drawn_with_a_note(tmp_path: Path,
                                                              capsys: pytest.CaptureFixture[str]) -> None:
    design = Design((SurfaceObject("large", patch(1.0)), SurfaceObject("tiny", patch(1e-6, 1.0))))
    path = tmp_path / "two.json"
    save_design(design, path)
    out = tmp_path / "two.png"
    assert main(["render", str(path), "-o", str(out), "--size", "400x300"]) == 0
    err = capsys.readouterr().err
    assert "object 'tiny': narrower than a pixel" in err and "'large'" not in err
    assert out.exists()


def test_the_pixel_rule_follows_the_image_size() -> None:
    design = Design((SurfaceObject("large", patch(1.0)), SurfaceObject("tiny", patch(1e-3, 1.0))))
    whole = float(np.linalg.norm(np.ptp(np.concatenate([o.points3d() for o in design.objects]), axis=0)))
    tiny = float(np.sort(np.ptp(design.objects[1].points3d(), axis=0))[::-1][1])      # its second extent
    for pixels in (100, 1000, 4000):
        expected = ["tiny"] if tiny < whole / pixels else []
        assert [name for name, _, _ in too_small(design, (pixels, pixels // 2))] == expected
    assert [n for n, _, _ in too_small(design, (100, 50))] == ["tiny"]        # 3e-3 < 5.3 / 100
    assert too_small(design, (4000, 2000)) == []                              # 3e-3 > 5.3 / 4000


def test_a_needle_surface_counts_by_its_width_a_curve_by_its_length() -> None:
    needle = np.zeros((4, 4, 3))
    needle[..., 0], needle[..., 1] = np.meshgrid(np.arange(4.0), np.arange(4.0), indexing="ij")
    needle[3, 3, 2] = 1e16
    surface = SurfaceObject("needle", BSplineSurface(needle, 3))
    line = CurveObject("line", BSplineCurve(np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 1e16]]), 1))
    with pytest.raises(NothingDrawn):
        scale_notes(Design((surface,)), (1600, 1200))
    assert scale_notes(Design((surface, line)), (1600, 1200)) == [
        "object 'needle': narrower than a pixel in this image (3 across, the design 1e+16); it shows as a dot or "
        "a line"]


def test_hidden_objects_and_an_empty_design_draw_truthfully(tmp_path: Path) -> None:
    hidden = SurfaceObject("hidden", patch(1.0), SurfaceDisplay(visible=False))
    assert scale_notes(Design((hidden,)), (400, 300)) == []
    assert scale_notes(Design(()), (400, 300)) == []
    path = tmp_path / "hidden.json"
    save_design(Design((hidden,)), path)
    assert main(["render", str(path), "-o", str(tmp_path / "h.png"), "--size", "200x150"]) == 0


def test_an_image_equal_to_the_empty_view_is_refused() -> None:
    """The second check alone: actors the renderer draws nowhere (opacity 0 here; NaN normals
    did it before) leave the image equal to the empty view."""
    pv = pytest.importorskip("pyvista")
    from app.scene.drawn_check import drawn_image
    from app.scene.render import _prepare_headless

    _prepare_headless()
    design = Design((SurfaceObject("patch", patch(1.0)),))
    plotter = pv.Plotter(off_screen=True, window_size=[160, 120])
    try:
        plotter.add_mesh(pv.Sphere(), opacity=0.0)
        with pytest.raises(NothingDrawn):
            drawn_image(plotter, design, False, (160, 120))
        plotter.add_mesh(pv.Sphere(center=(0.2, 0, 0)), color="red")
        image = drawn_image(plotter, design, False, (160, 120))
        assert image.shape == (120, 160, 3)
        assert drawn_image(plotter, Design(()), False, (160, 120)).shape == (120, 160, 3)
    finally:
        plotter.close()
