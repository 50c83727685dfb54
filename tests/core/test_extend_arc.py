"""extend(kind="arc") honours the length or refuses: the arc of the end's curvature is at most one
full circle (it used to stop there silently, 0.628 added for 1.0 asked on a circle of radius 0.1)."""
from __future__ import annotations

import numpy as np
import pytest

from core import extend
from core.analysis.arclength import arc_length
from core.construct.conics import circular_arc
from core.errors import SplineError


def test_an_arc_extension_adds_the_length_asked() -> None:
    arc = circular_arc(1.0, 0.0, np.pi / 2)
    longer = extend(arc, 1.0, "end", "arc")
    added = arc_length(longer) - arc_length(arc)
    assert abs(added - 1.0) <= 1e-9


def test_more_than_one_circle_is_refused() -> None:
    small = circular_arc(0.1, 0.0, np.pi / 2)
    with pytest.raises(SplineError, match="length: an arc extension"):
        extend(small, 1.0, "end", "arc")


def test_a_knot_that_is_not_a_number_is_a_spline_error() -> None:
    from core import BSplineCurve, BSplineSurface, insert_knot

    surface = BSplineSurface(np.zeros((4, 4, 3)) + np.arange(4)[:, None, None], 3)
    for geometry in (BSplineCurve([[0, 0], [1, 1], [2, 0]], 2), surface):
        with pytest.raises(SplineError, match="value"):
            insert_knot(geometry, "tree-fiddy")          # type: ignore[arg-type]
