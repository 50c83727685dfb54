"""Uniform access to the control points of curves and surfaces for the interaction layer and
panels. A point key is an ``int`` for a curve and an ``(i, j)`` pair for a surface."""
from __future__ import annotations

from typing import Any

import numpy as np

from core.design import CurveObject, DesignObject
from core.editing import set_weight

from .scene.meshes import pad3

PointKey = Any


def points3d(obj: DesignObject) -> np.ndarray:
    if isinstance(obj, CurveObject):
        return pad3(obj.curve.control_points)
    return obj.surface.control_net.reshape(-1, 3)


def key_of(obj: DesignObject, flat: int) -> PointKey:
    if isinstance(obj, CurveObject):
        return int(flat)
    nv = obj.surface.control_net.shape[1]
    return tuple(int(k) for k in divmod(int(flat), nv))


def flat_of(obj: DesignObject, key: PointKey) -> int:
    if isinstance(obj, CurveObject):
        return int(key)
    return int(key[0]) * obj.surface.control_net.shape[1] + int(key[1])


def point_of(obj: DesignObject, key: PointKey) -> np.ndarray:
    return points3d(obj)[flat_of(obj, key)]


def with_point(obj: DesignObject, key: PointKey, xyz: np.ndarray) -> DesignObject:
    if isinstance(obj, CurveObject):
        c = obj.curve
        return obj.with_geometry(c.with_point(int(key), np.asarray(xyz, float)[: c.dimension]))
    return obj.with_geometry(obj.surface.with_point(tuple(key), xyz))


def weight_of(obj: DesignObject, key: PointKey) -> float:
    if isinstance(obj, CurveObject):
        return float(obj.curve.weights[int(key)])
    return float(obj.surface.weights[tuple(key)])


def with_weight(obj: DesignObject, key: PointKey, weight: float) -> DesignObject:
    if isinstance(obj, CurveObject):
        return obj.with_geometry(set_weight(obj.curve, int(key), weight))
    if not (np.isfinite(weight) and weight > 0):
        from core.errors import WeightError

        raise WeightError(f"weights[{key[0]}][{key[1]}]: must be finite and > 0, got {weight}")
    w = np.array(obj.surface.weights)
    w[tuple(key)] = weight
    return obj.with_geometry(obj.surface.with_weights(w))


def describe_key(obj: DesignObject, key: PointKey) -> str:
    return f"point {key}" if isinstance(obj, CurveObject) else f"point ({key[0]}, {key[1]})"
