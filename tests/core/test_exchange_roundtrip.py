"""Export -> import returns the same objects for generated designs (any degree, mode, weights,
2-D or 3-D, given or generated knots), through .3dm and DXF."""
from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from core.design.io import dumps
from core.design.model import PALETTE, CurveDisplay, CurveObject, Design, SurfaceObject
from core.exchange import export_design, import_design
from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

pytest.importorskip("rhino3dm")
pytest.importorskip("ezdxf")


@st.composite
def curves(draw: st.DrawFn) -> BSplineCurve:
    p = draw(st.integers(1, 10))
    mode = draw(st.sampled_from(["clamped", "open", "closed"]))
    n = draw(st.integers(p + 1 if mode != "closed" else max(p + 1, 3), p + 6))
    rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
    dim = draw(st.sampled_from([2, 3]))
    weights = rng.uniform(0.2, 5.0, n) if draw(st.booleans()) else None
    knots = None
    if mode == "clamped" and draw(st.booleans()):         # given knots, interior values random
        inner = np.sort(rng.uniform(0.0, 1.0, n - p - 1))
        knots = np.concatenate([[-0.5] * (p + 1), inner * 3 - 0.5, [2.5] * (p + 1)])
    return BSplineCurve(rng.normal(size=(n, dim)) * 10, p, knots, weights, mode)


@st.composite
def designs(draw: st.DrawFn) -> Design:
    objects = []
    for i, curve in enumerate(draw(st.lists(curves(), min_size=1, max_size=3))):
        display = CurveDisplay(color=PALETTE[i % len(PALETTE)], show_hull=draw(st.booleans()),
                               tube_radius=draw(st.sampled_from([0.0, 0.25])))
        objects.append(CurveObject(draw(st.sampled_from(["a", "é/ü: x=1", "name, with; odd|chars"])) + str(i),
                                   curve, display))
    if draw(st.booleans()):
        rng = np.random.default_rng(draw(st.integers(0, 2**32 - 1)))
        mode = (draw(st.sampled_from(["clamped", "open", "closed"])), draw(st.sampled_from(["clamped", "closed"])))
        surface = BSplineSurface(rng.normal(size=(6, 5, 3)), (draw(st.integers(1, 3)), 2),
                                 weights=rng.uniform(0.5, 2, (6, 5)) if draw(st.booleans()) else None, mode=mode)
        objects.append(SurfaceObject("patch", surface))
    return Design(tuple(objects))


@settings(max_examples=40)
@given(designs())
@pytest.mark.slow
def test_rhino_round_trip_of_generated_designs(design: Design) -> None:
    with tempfile.TemporaryDirectory() as folder:
        export_design(design, Path(folder) / "d.3dm")
        back, skipped = import_design(Path(folder) / "d.3dm")
    assert skipped == ()
    assert dumps(back) == dumps(design)


@settings(max_examples=40)
@given(designs())
def test_dxf_round_trip_of_generated_curves(design: Design) -> None:
    with tempfile.TemporaryDirectory() as folder:
        report = export_design(design, Path(folder) / "d.dxf")
        back, skipped = import_design(Path(folder) / "d.dxf")
    curves_only = Design(tuple(o for o in design.objects if isinstance(o, CurveObject)))
    assert skipped == () and report.exported == tuple(curves_only.names())
    assert dumps(back) == dumps(curves_only)
