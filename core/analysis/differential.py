"""Differential geometry of curves and surfaces: curvature, torsion, Frenet frames, arc length,
surface normals and Gaussian / mean curvature.

All functions are vectorised over parameters and use the exact (rational) derivatives of
:meth:`BSplineCurve.derivatives` and :meth:`BSplineSurface.derivatives`.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from core.geometry.curve import BSplineCurve
from core.geometry.surface import BSplineSurface

from .arclength import arc_length as arc_length  # re-exported: it lived here first
from .singular import blended_curvatures, row_scale

FloatArray = NDArray[np.float64]


def _as3d(v: FloatArray) -> FloatArray:
    if v.shape[-1] == 3:
        return v
    return np.concatenate([v, np.zeros(v.shape[:-1] + (1,))], axis=-1)


def _scaled(d: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Each derivative divided per point by its largest component, and those divisors: the
    formulas below then work on vectors near 1 and put the scale back as one ratio, so they
    neither overflow nor underflow at coordinates of 1e150 or 1e-150 (curvature is scale-free:
    ``kappa(sC) = kappa(C) / s``)."""
    scales = np.stack([row_scale(v) for v in d])
    return d / scales[..., None], scales


def curvature(curve: BSplineCurve, params: ArrayLike) -> FloatArray:
    """Curvature ``kappa = |C' x C''| / |C'|^3`` (m,); zero where the speed vanishes."""
    d, s = _scaled(_as3d(curve.derivatives(params, 2)))
    cross = np.linalg.norm(np.cross(d[1], d[2]), axis=1)
    speed = np.linalg.norm(d[1], axis=1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        return np.where(speed > 0, cross / speed**3 * (s[2] / s[1] / s[1]), 0.0)


def signed_curvature(curve: BSplineCurve, params: ArrayLike) -> FloatArray:
    """Signed curvature of a planar curve ``(x' y'' - y' x'') / |C'|^3`` (uses x and y)."""
    d, s = _scaled(curve.derivatives(params, 2))
    num = d[1][:, 0] * d[2][:, 1] - d[1][:, 1] * d[2][:, 0]
    speed = np.linalg.norm(d[1], axis=1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        return np.where(speed > 0, num / speed**3 * (s[2] / s[1] / s[1]), 0.0)


def torsion(curve: BSplineCurve, params: ArrayLike) -> FloatArray:
    """Torsion ``tau = (C' x C'') . C''' / |C' x C''|^2`` (m,); zero where it is undefined."""
    d, s = _scaled(_as3d(curve.derivatives(params, 3)))
    cross = np.cross(d[1], d[2])
    den = np.einsum("ij,ij->i", cross, cross)
    num = np.einsum("ij,ij->i", cross, d[3])
    size = np.einsum("ij,ij->i", d[1], d[1]) * np.einsum("ij,ij->i", d[2], d[2])
    # undefined where |C' x C''| is below 1e-12 of |C'| |C''| (per point: the osculating plane is lost)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        return np.where((den > 1e-24 * size) & (size > 0), num / den * (s[3] / s[1] / s[2]), 0.0)


def frenet_frame(curve: BSplineCurve, params: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Unit tangent, principal normal and binormal (each (m, 3)).

    Where the curvature vanishes the normal is undefined; there N and B are NaN.
    """
    d, _ = _scaled(_as3d(curve.derivatives(params, 2)))
    with np.errstate(divide="ignore", invalid="ignore"):
        tangent = d[1] / np.linalg.norm(d[1], axis=1, keepdims=True)
        b = np.cross(d[1], d[2])
        bn = np.linalg.norm(b, axis=1, keepdims=True)
        size = np.linalg.norm(d[1], axis=1, keepdims=True) * np.linalg.norm(d[2], axis=1, keepdims=True)
        binormal = np.where(bn > 1e-14 * size, b / bn, np.nan)
    normal = np.cross(binormal, tangent)
    return tangent, normal, binormal


def surface_curvatures(surface: BSplineSurface, u: ArrayLike, v: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Gaussian and mean curvature on the grid, from the fundamental forms.

    ``K = (LN - M^2) / (EG - F^2)``, ``H = (EN - 2FM + GL) / (2 (EG - F^2))``, with the normal
    of :meth:`BSplineSurface.normals` (so signs follow its orientation). At poles and collapsed
    rows both are limits (:func:`core.analysis.singular.blended_curvatures`).
    """
    uu = surface.directions[0].parameters(u, "u")
    vv = surface.directions[1].parameters(v, "v")
    return blended_curvatures(surface, uu, vv, surface.derivatives(uu, vv, 2))
