"""An approximation of noisy points, with its error printed (run: knotwork run noisy_fit.py).

200 points on a planar spiral arc, each moved by seeded Gaussian noise (sigma 0.01), are
approximated by a least-squares cubic of 12 control points (A9.6, ends fixed). The script
prints the fit's largest residual (data point to curve at its parameter) and how far the fit
stays from the noise-free arc: the fit averages the noise out, so the second is the smaller.
"""
import numpy as np

import knotwork

rng = np.random.default_rng(20240601)
t = np.linspace(0.0, 1.0, 200)
exact = np.column_stack([(1 + t) * np.cos(3 * t), (1 + t) * np.sin(3 * t), np.zeros_like(t)])
noisy = exact + rng.normal(0.0, 0.01, exact.shape) * [1, 1, 0]
name, residual = knotwork.approximate(noisy, 12, 3, name="fit")
fit = knotwork.curve(name)

samples = fit.evaluate(np.linspace(*fit.domain, 2001))
dense = np.linspace(0.0, 1.0, 4001)
truth = np.column_stack([(1 + dense) * np.cos(3 * dense), (1 + dense) * np.sin(3 * dense), np.zeros_like(dense)])
gap = max(np.min(np.linalg.norm(truth[:, :2] - p[:2], axis=1)) for p in samples[::10])
noise = np.linalg.norm(noisy - exact, axis=1).max()
print(f"{name}: {fit.control_points.shape[0]} control points, degree {fit.degree}")
print(f"largest residual to the noisy points: {residual:.4g}")
print(f"largest noise added: {noise:.4g}")
print(f"largest distance from the noise-free arc: {gap:.4g}")
