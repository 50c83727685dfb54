"""One parametric direction of a spline: degree, mode, knots and parameter handling.

A curve has one direction, a tensor-product surface two; both share this code for knot
generation, validation, closed wrapping and basis matrices.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .basis import LocalBasis, assemble_dense, check_params, local_basis, local_basis_derivatives
from .knots import check_degree, check_knots, check_mode, find_spans, generate_knots
from .validation import check_periodic

FloatArray = NDArray[np.float64]


class Direction:
    """Degree, mode and full knot vector of one direction with ``n_user`` control points."""

    __slots__ = ("degree", "mode", "knots", "n_user", "generated")

    def __init__(self, n_user: int, degree: object, mode: object, knots: ArrayLike | None,
                 name: str = "") -> None:
        suffix = f"[{name}]" if name else ""
        self.mode = check_mode(mode, "mode" + suffix)
        self.degree = check_degree(degree, "degree" + suffix)
        self.n_user = n_user
        self.generated = knots is None
        n = self.stored_count
        if knots is None:
            t = generate_knots(n, self.degree, self.mode)
        else:
            t = check_knots(knots, n, self.degree, "knots" + suffix)
            if self.mode == "closed":
                check_periodic(t, n_user, self.degree, "knots" + suffix)
        t.flags.writeable = False
        self.knots = t

    @property
    def stored_count(self) -> int:
        return self.n_user + self.degree if self.mode == "closed" else self.n_user

    @property
    def domain(self) -> tuple[float, float]:
        return float(self.knots[self.degree]), float(self.knots[self.stored_count])

    def parameters(self, params: ArrayLike, name: str = "params") -> FloatArray:
        """Validated parameters; a closed direction wraps values outside by its period."""
        low, high = self.domain
        if self.mode != "closed":
            return check_params(params, low, high, name)
        u = check_params(params, -np.inf, np.inf, name)
        outside = (u < low) | (u > high)
        if np.any(outside):
            u = u.copy()
            u[outside] = low + np.mod(u[outside] - low, high - low)
        return u

    def spans(self, params: FloatArray) -> NDArray[np.intp]:
        return find_spans(self.knots, self.degree, self.stored_count, params)

    def local(self, params: FloatArray) -> LocalBasis:
        """The basis at sorted or unsorted ``params`` in local form (spans, values, degree)."""
        spans = self.spans(params)
        return spans, local_basis(self.knots, self.degree, spans, params), self.degree

    def dense_basis(self, params: FloatArray, order: int = 0) -> FloatArray:
        """Dense matrices (order+1, m, n_stored) of the basis functions and their derivatives."""
        p, n = self.degree, self.stored_count
        spans = self.spans(params)
        if order == 0:
            local = local_basis(self.knots, p, spans, params)[None]
        else:
            local = local_basis_derivatives(self.knots, p, spans, params, order)
        out = np.zeros((order + 1, params.shape[0], n))
        for k in range(order + 1):
            assemble_dense(local[k], spans, p, n, out=out[k])
        return out

    @property
    def given_knots(self) -> FloatArray | None:
        """The knots as the user gave them, or None when they are generated for the mode (a
        rebuilt object then regenerates them for its new point count)."""
        return None if self.generated else self.knots

    def greville(self) -> FloatArray:
        """Greville abscissae t*_i = (t_{i+1} + ... + t_{i+p}) / p of the user's control points:
        the parameter each point pulls on most (the centre of its basis function)."""
        p, t = self.degree, self.knots
        sums = np.convolve(t[1:], np.ones(p), mode="valid")[: self.n_user]
        return np.asarray(sums / p, float)

    def same_as(self, other: "Direction") -> bool:
        return (self.degree == other.degree and self.mode == other.mode
                and np.array_equal(self.knots, other.knots))
