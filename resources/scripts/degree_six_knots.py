"""The seeds' degree-6 knot patterns, built and compared (run: knotwork run degree_six_knots.py).

Ten control points, degree 6, interior knots (0.25, 0.5, 0.75), (0.25, 0.25, 0.75) and
(0.25, 0.25, 0.25): a knot of multiplicity m leaves a degree-p curve C^(p - m) there. The script
builds the three curves with knotwork verbs, checks them against the shipped example
(resources/examples/degree-6-interior-knots.json) and measures, at u = 0.25, which derivatives
are continuous (left limit against right limit).
"""
import numpy as np

import knotwork
from core.design.io import load_design
from core.design.resources import resource

i = np.arange(10)
points = np.column_stack([i, np.where(i % 2 == 0, 0.0, 3.0) + 0.3 * i, np.zeros(10)])
patterns = ((0.25, 0.5, 0.75), (0.25, 0.25, 0.75), (0.25, 0.25, 0.25))
colours = ("#d62728", "#1f77b4", "#000000")
for inner, colour in zip(patterns, colours):
    knots = [0.0] * 7 + list(inner) + [1.0] * 7
    knotwork.add_curve(points, 6, knots=knots, name="interior " + ", ".join(map(str, inner)), color=colour)

shipped = load_design(resource("examples", "degree-6-interior-knots.json"))
for obj in shipped.objects:
    mine = knotwork.curve(obj.name)
    same = np.array_equal(mine.knots, obj.curve.knots) and np.array_equal(mine.control_points, obj.curve.control_points)
    print(f"{obj.name}: {'the same curve as' if same else 'DIFFERS from'} the shipped example")

u = 0.25
left = np.nextafter(u, 0.0)
for name in knotwork.names():
    c = knotwork.curve(name)
    m = int(np.count_nonzero(c.knots == u))
    right_d, left_d = c.derivatives([u], c.degree)[:, 0], c.derivatives([left], c.degree)[:, 0]
    jumps = np.linalg.norm(right_d - left_d, axis=1)
    scale = np.linalg.norm(right_d, axis=1) + np.linalg.norm(left_d, axis=1) + 1.0
    # a continuous derivative differs across the knot by its rounding: far below 1e-6 of its size
    continuous = next((k for k in range(c.degree + 1) if jumps[k] > 1e-6 * scale[k]), c.degree + 1) - 1
    print(f"{name}: multiplicity {m} at u = {u}: C{c.degree - m} expected, C{continuous} measured "
          f"(jump of derivative {continuous + 1}: {jumps[continuous + 1]:.4g})")

red, black = knotwork.curve(knotwork.names()[0]), knotwork.curve(knotwork.names()[2])
t = np.linspace(0.0, 1.0, 201)
apart = np.linalg.norm(red.evaluate(t) - black.evaluate(t), axis=1).max()
print(f"largest distance between the red and the black curve: {apart:.4g}")
