"""Control points as 3-D rows: the common currency of the editor's views and gestures."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def pad3(points: ArrayLike) -> NDArray[np.float64]:
    """(..., 2) or (..., 3) points as (..., 3) floats (2-D geometry lies in z = 0)."""
    pts = np.asarray(points, dtype=float)
    if pts.shape[-1] == 3:
        return pts
    return np.concatenate([pts, np.zeros(pts.shape[:-1] + (1,))], axis=-1)
