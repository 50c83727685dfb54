"""A vase: a profile curve through a few points, revolved about the z axis, written as STEP
(run: knotwork run vase.py -o vase.json; it writes vase.step in the current folder).

The profile is interpolated (degree 3, chord length) in the xz plane; the revolution is exact
(rational quadratic arcs around, the profile's degree along); the STEP file holds the surface
as a B-spline face (OpenCASCADE, ``pip install 'knotwork[step]'``).
"""
import numpy as np

import knotwork

profile = [(1.0, 0.0, 0.0), (1.6, 0.0, 0.8), (1.1, 0.0, 2.0), (0.7, 0.0, 2.8), (0.9, 0.0, 3.4), (1.2, 0.0, 3.6)]
knotwork.interpolate(profile, 3, name="profile")
vase = knotwork.revolve("profile", (0, 0, 0), (0, 0, 1), 360.0, name="vase")
surface = knotwork.surface(vase)
print(f"{vase}: degree {surface.degree[0]} x {surface.degree[1]}, {surface.control_net.shape[0]} x "
      f"{surface.control_net.shape[1]} control points, rational: {surface.is_rational}")

# every point of the surface lies at the profile's distance from the axis (exact arcs: rounding only)
u = np.linspace(*surface.domain[0], 9)
v = np.linspace(*surface.domain[1], 13)
radius_of_profile = np.abs(knotwork.curve("profile").evaluate(u)[:, 0])
grid = surface.evaluate(u, v)
deviation = np.abs(np.hypot(grid[..., 0], grid[..., 1]) - radius_of_profile[:, None]).max()
print(f"largest |radius - profile radius| over a 9 x 13 grid: {deviation:.3g} (of radii up to "
      f"{radius_of_profile.max():.3g})")
for line in knotwork.export("vase.step"):
    print(line)
