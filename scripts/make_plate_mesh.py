#!/usr/bin/env python3
"""Writes assets/plate.obj: the steel plate of the paper (section 2.3).

A right prism with 20 edges around, "diameter 0.3 m": the polygon is circumscribed by the 0.3 m
circle (its vertices lie on the 0.15 m circle, the first on +x). Centred at the origin, axis z,
z in [-t/2, t/2]. The paper gives no thickness; we take t = 0.025 m, the thickness of the 300 mm
plate of the German plate load test (DIN 18134). The mass is prescribed to 10 kg in the scenario,
so the thickness only shapes the geometry (the inertia follows from the mass and the shape).

Same vertex and triangle layout as subgrade::makePrism (src/core/mesh.cpp): vertex 1 bottom
centre, 2 top centre, then the bottom ring, then the top ring (OBJ indices are 1-based); caps
fanned from the centre vertices; every triangle counter-clockwise seen from outside. Units: m.

Usage: python3 scripts/make_plate_mesh.py [--edges N] [--radius R] [--thickness T] [--out FILE]
Standard library only.
"""
import argparse
import math
import pathlib
import sys


def prism(edges, radius, thickness):
    half = 0.5 * thickness
    vertices = [(0.0, 0.0, -half), (0.0, 0.0, half)]
    for z in (-half, half):
        for k in range(edges):
            phi = 2.0 * math.pi * k / edges
            vertices.append((radius * math.cos(phi), radius * math.sin(phi), z))

    def bottom(k):
        return 2 + k % edges

    def top(k):
        return 2 + edges + k % edges

    triangles = []
    for k in range(edges):
        triangles.append((1, top(k), top(k + 1)))
        triangles.append((0, bottom(k + 1), bottom(k)))
        triangles.append((bottom(k), bottom(k + 1), top(k + 1)))
        triangles.append((bottom(k), top(k + 1), top(k)))
    return vertices, triangles


def main():
    root = pathlib.Path(__file__).resolve().parent.parent
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--edges", type=int, default=20, help="edges around (default 20)")
    ap.add_argument("--radius", type=float, default=0.15,
                    help="circumradius [m] (default 0.15: diameter 0.3 m)")
    ap.add_argument("--thickness", type=float, default=0.025, help="thickness [m] (default 0.025)")
    ap.add_argument("--out", type=pathlib.Path, default=root / "assets" / "plate.obj",
                    help="output OBJ file (default assets/plate.obj)")
    args = ap.parse_args()
    problems = []
    if args.edges < 3:
        problems.append(f"--edges = {args.edges}, must be >= 3")
    if not args.radius > 0.0 or math.isinf(args.radius):
        problems.append(f"--radius = {args.radius} m, must be finite and > 0")
    if not args.thickness > 0.0 or math.isinf(args.thickness):
        problems.append(f"--thickness = {args.thickness} m, must be finite and > 0")
    if problems:
        for p in problems:
            print(f"make_plate_mesh: {p}", file=sys.stderr)
        return 2

    vertices, triangles = prism(args.edges, args.radius, args.thickness)
    lines = [
        "# subgrade steel plate (paper section 2.3), written by scripts/make_plate_mesh.py",
        f"# right prism, {args.edges} edges around, circumradius {args.radius!r} m "
        f"(vertices on the circle), thickness {args.thickness!r} m, centred at the origin, axis z",
        f"# units: m; {len(vertices)} vertices, {len(triangles)} triangles, "
        "counter-clockwise seen from outside",
        "o plate",
    ]
    # repr(float) is the shortest string that reads back to the same double.
    lines += [f"v {x!r} {y!r} {z!r}" for x, y, z in vertices]
    lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in triangles]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text("\n".join(lines) + "\n", encoding="ascii")
    print(f"wrote {args.out}: {len(vertices)} vertices, {len(triangles)} triangles")
    return 0


if __name__ == "__main__":
    sys.exit(main())
