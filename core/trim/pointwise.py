"""A surface and its first partial derivatives at scattered (u, v) pairs, not a tensor grid.

The basis functions of each direction are taken at each pair's own parameter (The NURBS Book
A2.2 / A2.3 through :meth:`Direction.dense_basis`) and contracted with the homogeneous net; a
rational surface's derivatives follow from the quotient rule (A4.4 to first order):
``S_u = (A_u - w_u S) / w``.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from core.geometry.surface import BSplineSurface

FloatArray = NDArray[np.float64]
CHUNK = 20_000


def point_derivatives(surface: BSplineSurface, u: FloatArray,
                      v: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``S``, ``S_u`` and ``S_v`` at the pairs ``(u[k], v[k])``, each (K, 3)."""
    u = np.asarray(u, float).ravel()
    v = np.asarray(v, float).ravel()
    du, dv = surface.directions
    (u0, u1), (v0, v1) = surface.domain
    net = surface.homogeneous_net()
    out = [np.empty((u.size, 3)) for _ in range(3)]
    for start in range(0, u.size, CHUNK):
        part = slice(start, start + CHUNK)
        bu = du.dense_basis(np.clip(u[part], u0, u1), 1)
        bv = dv.dense_basis(np.clip(v[part], v0, v1), 1)
        a = np.einsum("ka,abd,kb->kd", bu[0], net, bv[0], optimize=True)
        au = np.einsum("ka,abd,kb->kd", bu[1], net, bv[0], optimize=True)
        av = np.einsum("ka,abd,kb->kd", bu[0], net, bv[1], optimize=True)
        if surface.is_rational:
            w, wu, wv = a[:, 3:], au[:, 3:], av[:, 3:]
            s = a[:, :3] / w
            out[0][part], out[1][part], out[2][part] = s, (au[:, :3] - wu * s) / w, (av[:, :3] - wv * s) / w
        else:
            out[0][part], out[1][part], out[2][part] = a, au, av
    return out[0], out[1], out[2]


def area_element(surface: BSplineSurface, u: FloatArray, v: FloatArray) -> FloatArray:
    """``|S_u x S_v|`` at the pairs: the area of the surface per unit of (u, v)."""
    _, su, sv = point_derivatives(surface, u, v)
    return np.linalg.norm(np.cross(su, sv), axis=1)
