#!/usr/bin/env python3
"""Generates scenes/spheres.json, thesis scene 1: many objects, one light.

1,000 spheres of varied sizes (log-uniform radii, the smallest a few pixels
across at 640x480, so a 20x15 grid misses them) resting on a floor plane,
placed by casting rays through random image points so that every one is in
view; the camera looks down at the floor, so every pixel hits something.
Deterministic: the same file on every run.  Usage: spheres.py > ../spheres.json
"""
import json
import math
import random

COUNT = 1000
EYE = (0.0, 11.0, 10.0)
TARGET = (0.0, 0.0, -4.0)
FOV = 55.0
ASPECT = 4 / 3


def sub(a, b): return tuple(x - y for x, y in zip(a, b))
def add(a, b): return tuple(x + y for x, y in zip(a, b))
def mul(a, s): return tuple(x * s for x in a)
def dot(a, b): return sum(x * y for x, y in zip(a, b))
def norm(a): return mul(a, 1 / math.sqrt(dot(a, a)))
def cross(a, b): return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def floor_point(sx, sy):
    """Where the ray through normalised image point (sx, sy) in [-1, 1] meets y = 0."""
    f = norm(sub(TARGET, EYE))
    r = norm(cross(f, (0, 1, 0)))
    u = cross(r, f)
    t = math.tan(math.radians(FOV) / 2)
    d = norm(add(f, add(mul(r, sx * t * ASPECT), mul(u, sy * t))))
    s = -EYE[1] / d[1]
    return add(EYE, mul(d, s))


def main():
    rng = random.Random(1)
    spheres = []
    while len(spheres) < COUNT:
        radius = math.exp(rng.uniform(math.log(0.04), math.log(0.9)))
        p = floor_point(rng.uniform(-1.05, 1.05), rng.uniform(-1.05, 1.05))
        c = (p[0], radius, p[2])
        if all(dot(sub(c, o), sub(c, o)) > (radius + r) ** 2 for o, r, _ in spheres):
            spheres.append((c, radius, rng.randrange(8)))

    palette = [(0.85, 0.2, 0.15), (0.2, 0.6, 0.85), (0.95, 0.75, 0.2), (0.3, 0.75, 0.35),
               (0.75, 0.35, 0.8), (0.95, 0.5, 0.15), (0.9, 0.9, 0.9), (0.25, 0.3, 0.8)]
    materials = {"floor": {"color": [0.55, 0.55, 0.5], "ambient": 1, "diffuse": 0.9}}
    for i, col in enumerate(palette):
        materials["ball%d" % i] = {"color": list(col), "ambient": 1, "diffuse": 0.85,
                                   "specular": 0.5, "shininess": 40}
    scene = {
        "name": "spheres",
        "description": "Thesis scene 1: 1,000 spheres of varied sizes over a floor, one light.",
        "camera": {"eye": list(EYE), "target": list(TARGET), "up": [0, 1, 0], "fov": FOV},
        "background": [0.05, 0.05, 0.08],
        "ambient": [0.12, 0.12, 0.12],
        "max_depth": 1,
        "materials": materials,
        "lights": [{"name": "sun", "position": [-8, 20, 6], "color": [1, 0.97, 0.9], "intensity": 1}],
        "objects": [{"type": "plane", "name": "floor", "point": [0, 0, 0], "normal": [0, 1, 0],
                     "material": "floor"}] +
                   [{"type": "sphere", "center": [round(c[0], 4), round(c[1], 4), round(c[2], 4)],
                     "radius": round(r, 4), "material": "ball%d" % m} for c, r, m in spheres],
    }
    print(json.dumps(scene, indent=1))


if __name__ == "__main__":
    main()
