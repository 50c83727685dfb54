"""core.construct.loft_tangent.surface_under: the surface a loft's section lies on (for a
"tangent" end), found by the feet of its points; a section on no surface is refused."""
from __future__ import annotations

import numpy as np
import pytest

from core import BSplineCurve, BSplineSurface
from core.construct.loft_ends import EndConditionError
from core.construct.loft_tangent import surface_under


def _plane(z: float) -> BSplineSurface:
    """The bilinear patch z = const over [0, 4] x [0, 4] (exact: every point of it has that z)."""
    net = np.array([[[0.0, 0.0, z], [0.0, 4.0, z]], [[4.0, 0.0, z], [4.0, 4.0, z]]])
    return BSplineSurface(net, (1, 1))


def _section(z: float) -> BSplineCurve:
    return BSplineCurve(np.array([[1.0, 1.0, z], [2.0, 3.0, z], [3.0, 1.0, z]]), 2)


def test_the_surface_the_section_lies_on_is_found_among_others() -> None:
    low, high = _plane(0.0), _plane(1.0)
    assert surface_under(_section(1.0), [low, high], "start") is high
    assert surface_under(_section(0.0), [high, low], "end") is low


def test_a_section_on_no_surface_is_refused_naming_the_end() -> None:
    with pytest.raises(EndConditionError, match="last section lies on; none of the 2 surfaces"):
        surface_under(_section(0.5), [_plane(0.0), _plane(1.0)], "end")
    with pytest.raises(EndConditionError, match="first section"):
        surface_under(_section(0.5), [], "start")
