"""Core at the edges, each a reproduction with an independent reference (scipy, exact arithmetic
or the unperturbed object)."""
from __future__ import annotations

import numpy as np

from core.geometry.surface import BSplineSurface


def _wavy_net() -> np.ndarray:
    net = np.zeros((6, 6, 3))
    g = np.linspace(0, 1, 6)
    net[..., 0], net[..., 1] = g[:, None], g[None, :]
    net[..., 2] = 0.1 * np.sin(5 * net[..., 0]) * np.cos(3 * net[..., 1])
    return net


def test_one_far_control_point_leaves_the_other_normals_as_they_were() -> None:
    """A coordinate of 1e16 (inside the file limit) once made every normal NaN: the test of a
    vanishing partial compared against the whole net's diameter. Away from that point's support
    the surface is unchanged, so its normals must be exactly the unperturbed ones."""
    net = _wavy_net()
    far = net.copy()
    far[5, 5, 2] = 1e16
    u = np.linspace(0, 1, 13)
    reference = BSplineSurface(net, (3, 3)).normals(u, u)
    normals = BSplineSurface(far, (3, 3)).normals(u, u)
    outside = (u[:, None] < 2 / 3) | (u[None, :] < 2 / 3)   # P[5][5] supports only the last span pair
    np.testing.assert_array_equal(normals[outside], reference[outside])
    inside = normals[~outside]
    known = np.isfinite(inside).all(axis=1)
    np.testing.assert_allclose(np.linalg.norm(inside[known], axis=1), 1.0, atol=1e-12)
